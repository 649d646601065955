# The plain C++ libraries of src/ (lattice-Boltzmann core, membranes,
# coupling) built straight from their wmake source lists, for the tests
# (test/) and the benchmarks (bench/): they have no OpenFOAM dependency.
# Needs OpenMP found; defines rbcLbmCore, rbcMembraneCore, rbcCouplingCore.
set(RBC_SRC ${CMAKE_CURRENT_LIST_DIR}/../src)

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
# as src/membrane/Make/options: square roots in the vectorised loops
target_compile_options(rbcMembraneCore PRIVATE -fno-math-errno)
rbc_core_library(rbcCouplingCore coupling ${RBC_SRC}/coupling)
target_link_libraries(rbcCouplingCore PUBLIC rbcLbmCore rbcMembraneCore)

