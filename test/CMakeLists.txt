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
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native")

find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED)

set(RBC_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)

# The lattice-Boltzmann core, built straight from its sources: it has no
# OpenFOAM dependency. Shared, so that the self-registering models stay.
# The source list is wmake's src/lbm/Make/files: one list for both builds.
file(STRINGS ${RBC_SRC}/lbm/Make/files LBM_FILES REGEX "\\.C$")
set(LBM_SOURCES)
foreach(f ${LBM_FILES})
    list(APPEND LBM_SOURCES ${RBC_SRC}/lbm/${f})
endforeach()
add_library(rbcLbmCore SHARED ${LBM_SOURCES})
target_include_directories(rbcLbmCore PUBLIC
    ${RBC_SRC}/lbm/lattice ${RBC_SRC}/lbm/collision
    ${RBC_SRC}/lbm/boundary ${RBC_SRC}/lbm/solver)
target_link_libraries(rbcLbmCore PUBLIC OpenMP::OpenMP_CXX)

# The membrane mechanics (plain C++17 with Eigen) and the coupling that
# joins it to the lattice, from their wmake source lists as well
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
function(rbc_core_library target dir)
    file(STRINGS ${RBC_SRC}/${dir}/Make/files FILES REGEX "\\.C$")
    set(SOURCES)
    foreach(f ${FILES})
        list(APPEND SOURCES ${RBC_SRC}/${dir}/${f})
    endforeach()
    add_library(${target} SHARED ${SOURCES})
    target_include_directories(${target} PUBLIC ${EIGEN3_INCLUDE_DIR} ${ARGN})
endfunction()
rbc_core_library(rbcMembraneCore membrane
    ${RBC_SRC}/membrane/mesh ${RBC_SRC}/membrane/forces
    ${RBC_SRC}/membrane/cell)
target_link_libraries(rbcMembraneCore PUBLIC OpenMP::OpenMP_CXX)
rbc_core_library(rbcCouplingCore coupling ${RBC_SRC}/coupling)
target_link_libraries(rbcCouplingCore PUBLIC rbcLbmCore rbcMembraneCore)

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
