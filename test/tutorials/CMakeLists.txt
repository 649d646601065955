# End-to-end tests on the OpenFOAM cases; need etc/bashrc's environment
# (./Alltest sources it) and the wmake-built applications.
set(T ${CMAKE_CURRENT_SOURCE_DIR})
set(TUT ${CMAKE_CURRENT_SOURCE_DIR}/../../tutorials)
set(W ${CMAKE_CURRENT_BINARY_DIR})

# Tests run side by side (ctest -j): one OpenMP thread each, and threads
# that sleep instead of spinning when the cores are shared
set(RBC_TEST_ENV "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The channel tutorial: rbcLbmFoam against pimpleFoam on the same case
# (velocity L2 difference <= 2%, pressure drop within 3%), and the output
# readable by foamToVTK
add_test(NAME tutorialChannel
    COMMAND bash ${T}/runTutorial.sh ${TUT}/channel ${W}/channel)
set_tests_properties(tutorialChannel PROPERTIES LABELS tutorial TIMEOUT 900
    ENVIRONMENT "${RBC_TEST_ENV}")

# Bad input: each must stop with a clear fatal error (message checked)
foreach(kind tauTooSmall machTooHigh unsupportedPatch nonUniformMesh
        missingEntry unknownCollision unknownStorage unknownScheme diverging
        negativeDensity latticeVelocityLimit velocityDimensions
        pressureInPascal writeIntervalZero viscosityDimensions)
    add_test(NAME badInput_${kind}
        COMMAND bash ${T}/badInput.sh ${kind} ${TUT}/channel ${W}/bad_${kind})
    set_tests_properties(badInput_${kind} PROPERTIES LABELS badInput TIMEOUT 300
        ENVIRONMENT "${RBC_TEST_ENV}")
endforeach()

# A gap of the mesh narrower than the lattice spacing (micropost case)
add_test(NAME badInput_narrowGap
    COMMAND bash ${T}/badInput.sh narrowGap ${TUT}/micropost ${W}/bad_narrowGap)
set_tests_properties(badInput_narrowGap PROPERTIES LABELS badInput TIMEOUT 300
    ENVIRONMENT "${RBC_TEST_ENV}")

# A graded mesh voxelised on latticeSpacing gives the uniform mesh's lattice
add_test(NAME tutorialChannelVoxelised
    COMMAND bash ${T}/voxelised.sh ${TUT}/channel ${W}/voxelised)
set_tests_properties(tutorialChannelVoxelised PROPERTIES LABELS tutorial TIMEOUT 300
    ENVIRONMENT "${RBC_TEST_ENV}")

# rbcCompareCases, the comparison the pimpleFoam tests rest on: passes a case
# against itself, fails (status 1) against a 20% faster inlet
add_test(NAME compareCases
    COMMAND bash ${T}/compareCases.sh ${TUT}/channel ${W}/compareCases)
set_tests_properties(compareCases PROPERTIES LABELS tutorial TIMEOUT 300
    ENVIRONMENT "${RBC_TEST_ENV}")

# The open-boundary types that read phi (inletOutlet,
# pressureInletOutletVelocity, totalPressure) at the channel's outlet: the
# reference run's interior U and p, evaluated outlet values
add_test(NAME tutorialChannelOpenPatches
    COMMAND bash ${T}/openPatches.sh ${TUT}/channel ${W}/openPatches)
set_tests_properties(tutorialChannelOpenPatches PROPERTIES LABELS tutorial TIMEOUT 300
    ENVIRONMENT "${RBC_TEST_ENV}")

# rbcGapStudy on bad input: a fatal error, no traceback, no runs
add_test(NAME gapStudyBadInput
    COMMAND bash ${T}/gapStudyBadInput.sh ${TUT} ${W}/gapStudyBadInput)
set_tests_properties(gapStudyBadInput PROPERTIES LABELS badInput TIMEOUT 120
    ENVIRONMENT "${RBC_TEST_ENV}")

# Immersed cells, Sect. 4.1 of the paper: the sphere run and the m_ib
# calibration (rbcDragCalibrate -check: one convex minimum per shape,
# residual <= 5%, m_ib linear in volume with R^2 >= 0.98), and the
# membranes written for ParaView
add_test(NAME tutorialSphereDrag
    COMMAND bash ${T}/sphereDrag.sh ${TUT}/sphereDrag ${W}/sphereDrag)
set_tests_properties(tutorialSphereDrag PROPERTIES LABELS tutorial TIMEOUT 1200
    ENVIRONMENT "${RBC_TEST_ENV}")

foreach(kind unknownCellType cellOutside openMesh inwardMesh nonManifold
        unknownForce unstableModuli badUnits overlap unstableContact
        nucleusOutside nucleusHostMissing nucleusWithoutContact nucleusReinsert
        passageUnknownCell cellTooFast outsidePeriodic emptyCellType
        emptyCellProperties duplicateName)
    add_test(NAME badCellInput_${kind}
        COMMAND bash ${T}/badCellInput.sh ${kind} ${TUT}/sphereDrag ${W}/badCell_${kind})
    set_tests_properties(badCellInput_${kind} PROPERTIES LABELS badInput TIMEOUT 300
        ENVIRONMENT "${RBC_TEST_ENV}")
endforeach()

# Red-cell stretching, Sect. 4.2: the paper's moduli in fluid and
# membrane-only (equal within 1%), and the calibration against Table 2
# (rms diameter error <= 0.3 um, surface 2%, volume 1%, monotonic)
add_test(NAME tutorialRbcStretching
    COMMAND bash ${T}/rbcStretching.sh ${TUT}/rbcStretching ${W}/rbcStretching)
set_tests_properties(tutorialRbcStretching PROPERTIES LABELS tutorial TIMEOUT 1200
    ENVIRONMENT "${RBC_TEST_ENV}")

# A red cell through a gap narrower than its diameter (the default Allrun)
add_test(NAME tutorialRbcConstriction
    COMMAND bash ${T}/rbcConstriction.sh ${TUT}/rbcConstriction ${W}/rbcConstriction)
set_tests_properties(tutorialRbcConstriction PROPERTIES LABELS tutorial TIMEOUT 900
    ENVIRONMENT "${RBC_TEST_ENV}")

# A run restarted from a time directory continues with the cells where
# they were (centroid within 0.01 um after 1 ms), places none that left
# through the outlet, and refuses a state of another cell type
add_test(NAME tutorialRestart
    COMMAND bash ${T}/restart.sh ${TUT}/rbcConstriction ${W}/restart)
set_tests_properties(tutorialRestart PROPERTIES LABELS tutorial TIMEOUT 600
    ENVIRONMENT "${RBC_TEST_ENV}")

# Flow past a micropost and past a row of three posts: rbcLbmFoam against
# pimpleFoam on the same O-grid (velocity L2 difference <= 3% (micropost)
# and <= 4% (row), pressure drop within 3%, the force on every post and on
# the row within 5%: micropost/Allrun and compareForces)
add_test(NAME tutorialMicropost
    COMMAND bash ${T}/runTutorial.sh ${TUT}/micropost ${W}/micropost)
add_test(NAME tutorialPostRow
    COMMAND bash ${T}/postRow.sh ${TUT} ${W}/postRow)
set_tests_properties(tutorialMicropost tutorialPostRow PROPERTIES LABELS tutorial
    TIMEOUT 900 ENVIRONMENT "${RBC_TEST_ENV}")

# Contact in a case: a stiff bead larger than the 4 um gap stops in front
# of it with no point in a wall; two red cells pushed together by 300 pN
# stay apart (no point inside the other, checked every 50 steps) and
# separate when released
add_test(NAME tutorialBeadBlocked
    COMMAND bash ${T}/beadBlocked.sh ${TUT}/rbcConstriction ${W}/beadBlocked)
add_test(NAME tutorialCellPair
    COMMAND bash ${T}/cellPair.sh ${TUT}/rbcConstriction ${W}/cellPair)
# One gap of 8 um in a 20 x 20 um channel, cells of the library: the red
# cell passes, the 15 um tumour cell is blocked (passage monitor)
add_test(NAME tutorialGapWindow
    COMMAND bash ${T}/gapWindow.sh ${TUT}/rbcConstriction ${W}/gapWindow)
# rbcGapStudy: the rigid bead's critical gap is its diameter; resume and
# repeatability
add_test(NAME tutorialGapStudyBead
    COMMAND bash ${T}/gapStudyBead.sh ${TUT}/rbcConstriction ${W}/gapStudyBead)
# The ctcFilter tutorial's study: RBC and CTC, the design window
add_test(NAME tutorialCtcFilter
    COMMAND bash ${T}/ctcFilter.sh ${TUT} ${W}/ctcFilter)

set_tests_properties(tutorialBeadBlocked tutorialCellPair tutorialGapWindow
    tutorialGapStudyBead tutorialCtcFilter PROPERTIES LABELS tutorial
    TIMEOUT 600 ENVIRONMENT "${RBC_TEST_ENV}")

# The red cell through 2 and 4 um square pores on a 0.5 um lattice: two
# runs of 1 and 3 minutes side by side (longer while other tests share
# the cores)
add_test(NAME tutorialRbcPore
    COMMAND bash ${T}/rbcPore.sh ${TUT} ${W}/rbcPore)
set_tests_properties(tutorialRbcPore PROPERTIES LABELS tutorial
    TIMEOUT 1500 ENVIRONMENT "${RBC_TEST_ENV}")
