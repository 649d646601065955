# rbcLbmFoam benchmarks (never tests): bench/run builds and runs them and
# rewrites the tables in BENCHMARKS.md
cmake_minimum_required(VERSION 3.16)
project(rbcLbmFoamBench CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native")

find_package(OpenMP REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/rbcCore.cmake)

add_executable(rbcBenchLbm benchLbm.C)
target_link_libraries(rbcBenchLbm rbcLbmCore)

add_executable(rbcBenchMembrane benchMembrane.C)
target_link_libraries(rbcBenchMembrane rbcCouplingCore)
