cmake_minimum_required(VERSION 3.20)
project(frate VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRATE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRATE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FRATE_WERROR "Treat warnings as errors" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT IMPORTED_TARGET plplot-c++)
pkg_check_modules(TOMLPP IMPORTED_TARGET tomlplusplus)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # track spectra (src/track)

set(FRATE_WARNINGS -Wall -Wextra)
# GCC 12's -Wrestrict misfires inside std::string's operator+ at -O2 (GCC bug 105329)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND FRATE_WARNINGS -Wno-restrict)
endif()
if(FRATE_WERROR)
  list(APPEND FRATE_WARNINGS -Werror)
endif()

# the library: one folder per pipeline stage
file(GLOB_RECURSE FRATE_LIB_SOURCES CONFIGURE_DEPENDS
  src/namelist/*.cpp src/input/*.cpp src/model/*.cpp src/vehicles/*.cpp src/rail/*.cpp src/track/*.cpp
  src/elements/*.cpp src/engine/*.cpp src/output/*.cpp src/sweep/*.cpp src/core/*.cpp src/criteria/*.cpp)
add_library(frate_lib STATIC ${FRATE_LIB_SOURCES})
set_target_properties(frate_lib PROPERTIES OUTPUT_NAME frate)
target_include_directories(frate_lib PUBLIC include PRIVATE src)
target_compile_options(frate_lib PRIVATE ${FRATE_WARNINGS})
target_link_libraries(frate_lib PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(frate_lib PRIVATE PkgConfig::FFTW3)
target_compile_definitions(frate_lib PUBLIC FRATE_VERSION="${PROJECT_VERSION}")
if(PLPLOT_FOUND)
  target_link_libraries(frate_lib PRIVATE PkgConfig::PLPLOT)
  target_compile_definitions(frate_lib PRIVATE FRATE_HAVE_PLPLOT=1)
endif()
# safety criteria (issue 13): liquid-dsp designs the Butterworth filters; Debian's
# libliquid-dev ships no pkg-config file
find_path(LIQUID_INCLUDE_DIR liquid/liquid.h REQUIRED)
find_library(LIQUID_LIBRARY liquid REQUIRED)
target_include_directories(frate_lib PRIVATE ${LIQUID_INCLUDE_DIR})
target_link_libraries(frate_lib PRIVATE ${LIQUID_LIBRARY})
target_compile_definitions(frate_lib PRIVATE FRATE_CRITERIA_DIR="${CMAKE_SOURCE_DIR}/criteria")
if(TOMLPP_FOUND)
  target_link_libraries(frate_lib PRIVATE PkgConfig::TOMLPP)
  target_compile_definitions(frate_lib PUBLIC FRATE_HAVE_TOML=1)
endif()

# the command
file(GLOB FRATE_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(frate ${FRATE_APP_SOURCES})
target_compile_options(frate PRIVATE ${FRATE_WARNINGS})
target_link_libraries(frate PRIVATE frate_lib CLI11::CLI11)
set_target_properties(frate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(FRATE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE FRATE_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(frate_tests ${FRATE_TEST_SOURCES})
  target_include_directories(frate_tests PRIVATE src tests)
  target_compile_options(frate_tests PRIVATE ${FRATE_WARNINGS})
  target_link_libraries(frate_tests PRIVATE frate_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(frate_tests PRIVATE
    FRATE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FRATE_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    FRATE_BINARY="$<TARGET_FILE:frate>")
  include(GoogleTest)
  gtest_discover_tests(frate_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  # end-to-end: the manual's printed numbers, through the command and frate-compare
  find_program(PYTHON3 python3)
  if(PYTHON3 AND EXISTS ${CMAKE_SOURCE_DIR}/../shared/tools/frate-compare)
    add_test(NAME compare_fratx1_1981
      COMMAND ${CMAKE_COMMAND} -DFRATE=$<TARGET_FILE:frate> -DPROGRAM=FRATX1
        -DDECK=${CMAKE_SOURCE_DIR}/examples/fradx1.nml -DCOMPARE=${CMAKE_SOURCE_DIR}/../shared/tools/frate-compare
        -DMIN_AGREE=187 -DOUT=${CMAKE_BINARY_DIR}/compare_fratx1.txt
        -P ${CMAKE_SOURCE_DIR}/tests/compare.cmake)
    add_test(NAME compare_fratf1_1981
      COMMAND ${CMAKE_COMMAND} -DFRATE=$<TARGET_FILE:frate> -DPROGRAM=FRATF1
        -DDECK=${CMAKE_SOURCE_DIR}/examples/fradf1.nml -DCOMPARE=${CMAKE_SOURCE_DIR}/../shared/tools/frate-compare
        -DMIN_AGREE=363 -DOUT=${CMAKE_BINARY_DIR}/compare_fratf1.txt
        -P ${CMAKE_SOURCE_DIR}/tests/compare.cmake)
  endif()
endif()

if(FRATE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB FRATE_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  if(FRATE_BENCH_SOURCES)
    add_executable(frate_bench ${FRATE_BENCH_SOURCES})
    target_compile_options(frate_bench PRIVATE ${FRATE_WARNINGS})
    target_include_directories(frate_bench PRIVATE src)
    target_link_libraries(frate_bench PRIVATE frate_lib benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(frate_bench PRIVATE FRATE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# the reader fuzz target: clang's libFuzzer, outside make test
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/fuzz_namelist.cpp)
  # the reader's sources are compiled into the target itself, so that libFuzzer
  # sees their coverage and ASan checks them, while frate_lib stays uninstrumented
  file(GLOB FRATE_READER_SOURCES CONFIGURE_DEPENDS
    src/namelist/*.cpp src/input/*.cpp src/output/input_listing.cpp src/core/errors.cpp)
  add_executable(fuzz_namelist fuzz/fuzz_namelist.cpp ${FRATE_READER_SOURCES})
  target_include_directories(fuzz_namelist PRIVATE include src)
  target_compile_options(fuzz_namelist PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_namelist PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_namelist PRIVATE fmt::fmt)
endif()

# ---- sweeps over MPI ranks (issue 7; optional, on when MPI is found) ---------
find_package(MPI COMPONENTS CXX QUIET)
include(CMakeDependentOption)
cmake_dependent_option(FRATE_WITH_MPI "Spread frate sweep over MPI ranks (Open MPI)" ON "MPI_CXX_FOUND" OFF)
if(FRATE_WITH_MPI)
  target_link_libraries(frate_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(frate_lib PRIVATE FRATE_HAVE_MPI=1)
  if(FRATE_BUILD_TESTS AND MPIEXEC_EXECUTABLE)
    # a real study under 2 ranks gives the same study.csv as one process
    add_test(NAME sweep_mpi_2_ranks
      COMMAND sh ${CMAKE_SOURCE_DIR}/tests/sweep/mpi_compare.sh $<TARGET_FILE:frate> ${MPIEXEC_EXECUTABLE}
        ${CMAKE_SOURCE_DIR}/examples/fradx1.nml ${CMAKE_SOURCE_DIR}/tests/sweep/mpi_study.toml
        ${CMAKE_BINARY_DIR}/sweep_mpi)
    set_tests_properties(sweep_mpi_2_ranks PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()
# ---- end of the MPI block ----------------------------------------------------
