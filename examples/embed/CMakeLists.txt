# A program that embeds frate, built against the installed package:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/where/frate/is/installed
cmake_minimum_required(VERSION 3.20)
project(embed_frate LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(frate 0.1 REQUIRED)
add_executable(embed_frate main.cpp)
target_link_libraries(embed_frate PRIVATE frate::frate)
