# A program outside the nidplan tree that plans with the installed library:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/nidplan/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.16)
project(plan_domain LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(nidplan 0.1 REQUIRED COMPONENTS planning)

add_executable(plan_domain main.cpp)
target_link_libraries(plan_domain PRIVATE nidplan::planning)
