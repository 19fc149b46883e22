# Installs frate into a fresh prefix, builds examples/embed against it with
# find_package(frate), runs it on the FRATX1 example and checks its line.
# cmake -DBUILD=... -DSOURCE=... -DWORK=... -DCXX=... -P tests/install_embed.cmake
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f include/frate/version.hpp include/frate/run.hpp lib/cmake/frate/frateConfig.cmake
          lib/cmake/frate/frateConfigVersion.cmake bin/frate)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE}/examples/embed -B ${WORK}/build
  -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/embed against the install failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/embed failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/build/embed_frate ${SOURCE}/examples/fradx1.nml
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "embed_frate: ${out}${err}")
# the documented model's peak carbody roll on the FRATX1 example is 1.430 deg (README)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^frate [0-9.]+: peak carbody roll 1\\.43[0-9]* deg at t = ")
  message(FATAL_ERROR "embed_frate printed an unexpected line (rc ${rc})")
endif()
