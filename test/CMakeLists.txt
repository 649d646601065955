# rbcLbmFoam test suite (ctest). Configured and run by ./Alltest.
#
#   unit/        identities to rounding (lattice, collisions, forcing, walls)
#   validation/  analytic flows with stated tolerances, convergence order
#   tutorials    the OpenFOAM cases end to end (need the wmake build)
cmake_minimum_required(VERSION 3.16)
project(rbcLbmFoamTests CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
# The instruction set: the build machine's by default; e.g.
# -DRBC_ARCH_FLAGS=-march=x86-64 checks the portable paths (no AVX)
set(RBC_ARCH_FLAGS "-march=native" CACHE STRING "instruction-set flags of the tests")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 ${RBC_ARCH_FLAGS}")

find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED)

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/rbcCore.cmake)

enable_testing()

function(rbc_gtest name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} rbcLbmCore GTest::gtest GTest::gtest_main)
    add_test(NAME ${name} COMMAND ${name})
    # ctest -j runs tests side by side on the cores: one thread each (the
    # determinism test sets its own thread counts)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
        "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endfunction()

rbc_gtest(unitLattice unit/testLattice.C)
rbc_gtest(unitCollision unit/testCollision.C)
rbc_gtest(unitBoundary unit/testBoundary.C)
rbc_gtest(validationPoiseuille validation/testPoiseuille.C)
rbc_gtest(validationDuct validation/testDuct.C)
set_tests_properties(validationPoiseuille validationDuct PROPERTIES LABELS validation)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/testMeshes.C)
rbc_gtest(unitMeshes unit/testMeshes.C)
target_link_libraries(unitMeshes rbcMembraneCore)
endif()
rbc_gtest(unitMembraneForces unit/testMembraneForces.C)
target_link_libraries(unitMembraneForces rbcMembraneCore)
rbc_gtest(unitCoupling unit/testCoupling.C)
target_link_libraries(unitCoupling rbcCouplingCore)
rbc_gtest(unitContact unit/testContact.C)
target_link_libraries(unitContact rbcCouplingCore)

# End-to-end OpenFOAM tutorials (need the environment from etc/bashrc and
# a built solver); enabled by ./Alltest
option(RBC_TUTORIAL_TESTS "Run the tutorial cases" OFF)
if(RBC_TUTORIAL_TESTS)
    add_subdirectory(tutorials)
endif()
