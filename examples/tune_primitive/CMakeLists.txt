# A program outside the nidplan tree that tunes a primitive with the installed library:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/nidplan/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(tune_primitive LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(nidplan 0.1 REQUIRED COMPONENTS tuning)

add_executable(tune_primitive main.cpp)
target_link_libraries(tune_primitive PRIVATE nidplan::tuning)
