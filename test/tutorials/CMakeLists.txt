# End-to-end tests on the OpenFOAM cases; need etc/bashrc's environment
# (./Alltest sources it) and the wmake-built applications.
set(T ${CMAKE_CURRENT_SOURCE_DIR})
set(TUT ${CMAKE_CURRENT_SOURCE_DIR}/../../tutorials)
set(W ${CMAKE_CURRENT_BINARY_DIR})

# Tests run side by side (ctest -j): one OpenMP thread each, and threads
# that sleep instead of spinning when the cores are shared
set(RBC_TEST_ENV "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# rbc_case_test(name label timeout script args...): bash ${T}/script args,
# with the label, the timeout (s) and the environment above
function(rbc_case_test name label timeout script)
    add_test(NAME ${name} COMMAND bash ${T}/${script} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
        ENVIRONMENT "${RBC_TEST_ENV}")
endfunction()

# The channel tutorial: rbcLbmFoam against pimpleFoam on the same case
# (velocity L2 difference <= 2%, pressure drop within 3%), and the output
# readable by foamToVTK
rbc_case_test(tutorialChannel tutorial 900 runTutorial.sh
    ${TUT}/channel ${W}/channel)

# Bad input: each must stop with a clear fatal error (message checked)
foreach(kind tauTooSmall machTooHigh unsupportedPatch cyclicAMIPatch closedInflow nonUniformMesh
        missingEntry unknownCollision unknownStorage unknownScheme
        unknownArithmetic arithmeticNeedsSingleStorage diverging
        overflowing magicNegative reportIntervalNegative misspelledEntry
        bodyForceTooStrong parallelOption
        negativeDensity latticeVelocityLimit velocityDimensions
        pressureInPascal pressureValueInPascal writeIntervalZero viscosityDimensions tauTooLarge
        latticeSpacingTooFine latticeSpacingTooCoarse emptyPatch turbulenceModel laminarModel
        misspelledForcesEntry transportModel magicTooLarge minTauBelowHalf
        maxTauBelowMinTau totalPressureTooHigh missingFvSchemes rotationalCyclic
        partialCyclic)
    rbc_case_test(badInput_${kind} badInput 300 badInput.sh
        ${kind} ${TUT}/channel ${W}/bad_${kind})
endforeach()

# A gap of the mesh narrower than the lattice spacing (micropost case)
rbc_case_test(badInput_narrowGap badInput 300 badInput.sh
    narrowGap ${TUT}/micropost ${W}/bad_narrowGap)
rbc_case_test(badInput_narrowGapShallow badInput 300 badInput.sh
    narrowGapShallow ${TUT}/micropost ${W}/bad_narrowGapShallow)

# A function object acting between writes reads the fields of its own step
rbc_case_test(functionObjectsBetweenWrites tutorial 300 functionObjects.sh
    ${TUT}/channel ${W}/functionObjects)

# The lattice-velocity guard on the developing flow (a warning with the
# deltaT that keeps it), silent below it
rbc_case_test(flowAboveVelocityGuard badInput 300 velocityGuard.sh
    ${TUT}/channel ${W}/velocityGuard)

# A point kicked off through a wall: the fatal error names the wall
# contact and its floor, and the floor it advises lets the cell pass
rbc_case_test(wallContactShotOff badInput 300 wallShotOff.sh
    ${TUT}/rbcConstriction ${W}/wallShotOff)
# A membrane torn locally (a blister of a WBC squeezed between posts):
# named in the stop and in rbcGapStudy's reason, a fast divergence's
# stretch not; the library's WBC passes
rbc_case_test(membraneBlister badInput 300 membraneBlister.sh
    ${TUT}/rbcConstriction ${W}/membraneBlister)

# controlDict edited while the solver runs: a new deltaT refused, a new
# function object served with the fields of its steps
rbc_case_test(runTimeEdits tutorial 400 runTimeEdits.sh
    ${TUT}/channel ${W}/runTimeEdits)

# purgeWrite removes the membranes of purged times with them
rbc_case_test(purgeWriteMembranes tutorial 300 purgeWrite.sh
    ${TUT}/rbcConstriction ${W}/purgeWrite)

# wallShearStress on the channel against the square duct's friction factor,
# as a function object of the run and by rbcLbmFoam -postProcess
# (pimpleFoam's), the two the same
rbc_case_test(postProcessWallShear tutorial 300 postProcess.sh
    ${TUT}/channel ${W}/postProcess)

# The reason of an undecided passage: the cell as placed (no step made) or
# where the outlet removed it
rbc_case_test(passageReasons tutorial 300 passageReasons.sh
    ${TUT}/rbcConstriction ${W}/passageReasons)

# rbcLbmFoam -dry-run: the case's own mesh checked, no step
rbc_case_test(dryRun tutorial 300 dryRun.sh
    ${TUT}/rbcConstriction ${W}/dryRun)

# The threads' wait policy: a 300-round spin unless the user sets one (the log says
# which), the arguments kept through the program's second execution, the
# fields the same under each policy
rbc_case_test(threadsWaitPolicy tutorial 300 waitPolicy.sh
    ${TUT}/channel ${W}/waitPolicy)

# A graded mesh voxelised on latticeSpacing gives the uniform mesh's lattice
rbc_case_test(tutorialChannelVoxelised tutorial 300 voxelised.sh
    ${TUT}/channel ${W}/voxelised)

# rbcCompareCases, the comparison the pimpleFoam tests rest on: passes a case
# against itself, fails (status 1) against a 20% faster inlet
rbc_case_test(compareCases tutorial 300 compareCases.sh
    ${TUT}/channel ${W}/compareCases)

# The channel in single storage with single arithmetic (lbmProperties
# entries) against double: the same flow to 1e-4 (velocity L2, pressure drop)
rbc_case_test(storageVariants tutorial 300 storageVariants.sh
    ${TUT}/channel ${W}/storageVariants)

# The open-boundary types that read phi (inletOutlet,
# pressureInletOutletVelocity, totalPressure) at the channel's outlet: the
# reference run's interior U and p, evaluated outlet values
rbc_case_test(tutorialChannelOpenPatches tutorial 300 openPatches.sh
    ${TUT}/channel ${W}/openPatches)

# The calibration utilities on bad dictionary values: fatal errors naming
# the entry and its range
rbc_case_test(utilitiesBadInput badInput 300 utilitiesBadInput.sh
    ${TUT} ${W}/utilitiesBadInput)

# rbcGapStudy on bad input: a fatal error, no traceback, no runs
# A studied type with a second object inside (bead+core, as CTC+nucleus)
rbc_case_test(tutorialGapStudyNucleus tutorial 600 gapStudyNucleus.sh
    ${TUT}/rbcConstriction ${W}/gapStudyNucleus)
rbc_case_test(gapStudyBadInput badInput 120 gapStudyBadInput.sh
    ${TUT} ${W}/gapStudyBadInput)
# The tutorials' mesh and analysis scripts on bad arguments: status 1 and a
# message naming the argument, no traceback
rbc_case_test(meshScriptsBadInput badInput 120 meshScriptsBadInput.sh
    ${TUT} ${W}/meshScriptsBadInput)

# rbcGapStudy resumes only the runs made from the same inputs, and a
# stopped study stops its runs
rbc_case_test(gapStudyResume tutorial 300 gapStudyResume.sh
    ${TUT} ${W}/gapStudyResume)

# Immersed cells, Sect. 4.1 of the paper: the sphere run and the m_ib
# calibration (rbcDragCalibrate -check: one convex minimum per shape,
# residual <= 5%, m_ib linear in volume with R^2 >= 0.98), and the
# membranes written for ParaView
rbc_case_test(tutorialSphereDrag tutorial 1200 sphereDrag.sh
    ${TUT}/sphereDrag ${W}/sphereDrag)

foreach(kind unknownCellType cellOutside cellTooLarge openMesh inwardMesh nonManifold
        unknownForce unstableModuli unstableDrag badUnits overlap unstableContact
        nucleusOutside nucleusHostMissing nucleusWithoutContact nucleusReinsert
        passageUnknownCell cellTooFast outsidePeriodic emptyCellType
        emptyCellProperties duplicateName misspelledCellEntry misspelledTopEntry
        misspelledTypeEntry tooFewNodes misspelledContactEntry
        misspelledPassageEntry misspelledOutletEntry misspelledModulus
        outletUpstream outletOutside passageGapBehind passageGapOutside
        bothNodeCounts wallCutoffInMicrons pairCutoffInMetres
        scaleToVolumeNegative tooManyNodes pointForcesEmpty forceTooStrong
        rotationHuge contactStrengthNegative contactUnknownType pointForceTearsOff
        cellTooSmall contactExponentHuge)
    rbc_case_test(badCellInput_${kind} badInput 300 badCellInput.sh
        ${kind} ${TUT}/sphereDrag ${W}/badCell_${kind})
endforeach()

# Red-cell stretching, Sect. 4.2: the paper's moduli in fluid and
# membrane-only (equal within 1%), and the calibration against Table 2
# (rms diameter error <= 0.3 um, surface 2%, volume 1%, monotonic)
rbc_case_test(tutorialRbcStretching tutorial 1200 rbcStretching.sh
    ${TUT}/rbcStretching ${W}/rbcStretching)

# A red cell through a gap narrower than its diameter (the default Allrun)
rbc_case_test(tutorialRbcConstriction tutorial 900 rbcConstriction.sh
    ${TUT}/rbcConstriction ${W}/rbcConstriction)

# The same case in single storage and single arithmetic: the same passage,
# elongation and volume change within 1e-4 of double's
rbc_case_test(tutorialRbcConstrictionSingle tutorial 300 rbcConstrictionSingle.sh
    ${TUT}/rbcConstriction ${W}/rbcConstrictionSingle)

# A run restarted from a time directory continues with the cells where
# they were (centroid within 0.01 um after 1 ms), places none that left
# through the outlet, and refuses a state of another cell type
rbc_case_test(tutorialRestart tutorial 600 restart.sh
    ${TUT}/rbcConstriction ${W}/restart)

# A restart on a voxelised mesh (micropost's O-grid) continues the flow:
# from the written node state, and from U and p at every node
rbc_case_test(restartVoxelised tutorial 300 restartVoxelised.sh
    ${TUT}/micropost ${W}/restartVoxelised)

# Flow past a micropost and past a row of three posts: rbcLbmFoam against
# pimpleFoam on the same O-grid (velocity L2 difference <= 3% (micropost)
# and <= 4% (row), pressure drop within 3%, the force on every post and on
# the row within 5%: micropost/Allrun and compareForces)
rbc_case_test(tutorialMicropost tutorial 900 runTutorial.sh
    ${TUT}/micropost ${W}/micropost)
rbc_case_test(tutorialPostRow tutorial 900 postRow.sh ${TUT} ${W}/postRow)

# Contact in a case: a stiff bead larger than the 4 um gap stops in front
# of it with no point in a wall; two red cells pushed together by 300 pN
# stay apart (no point inside the other, checked every 50 steps) and
# separate when released
# The passage monitor where a cell is held by its wall contact at an
# obstacle's face, one cutoff short of the gap it guards: blocked (it had
# been inconclusive), the red cells beside it passed
rbc_case_test(passageAtObstacle tutorial 300 passageAtObstacle.sh
    ${TUT}/channel ${W}/passageAtObstacle)

rbc_case_test(tutorialBeadBlocked tutorial 600 beadBlocked.sh
    ${TUT}/rbcConstriction ${W}/beadBlocked)
# The forces on patches count the cells' own: a bead pushed onto a wall
# of a closed box, the walls taking its force through the fluid while it
# drifts and through its contact once it rests
rbc_case_test(tutorialCellForceOnWall tutorial 300 cellForceOnWall.sh
    ${TUT}/rbcConstriction ${W}/cellForceOnWall)
rbc_case_test(tutorialCellPair tutorial 600 cellPair.sh
    ${TUT}/rbcConstriction ${W}/cellPair)
# One gap of 8 um in a 20 x 20 um channel, cells of the library: the red
# cell passes, the 15 um tumour cell is blocked (passage monitor)
rbc_case_test(tutorialGapWindow tutorial 600 gapWindow.sh
    ${TUT}/rbcConstriction ${W}/gapWindow)
# rbcGapStudy: the rigid bead's critical gap is its diameter; resume and
# repeatability
rbc_case_test(tutorialGapStudyBead tutorial 600 gapStudyBead.sh
    ${TUT}/rbcConstriction ${W}/gapStudyBead)
# A post-spacing study: the gap study over the spacing of a row of posts
# (makeMesh -posts 2 -centre), the bead blocked at 4 and passed at 8 um
rbc_case_test(gapStudyPosts tutorial 300 gapStudyPosts.sh
    ${TUT}/rbcConstriction ${W}/gapStudyPosts)
# A window that must pass two types (pass (RBC WBC)) and block the CTC
rbc_case_test(gapStudyPass tutorial 300 gapStudyPass.sh
    ${TUT}/rbcConstriction ${W}/gapStudyPass)
# The ctcFilter tutorial's study: RBC and CTC, the design window
rbc_case_test(tutorialCtcFilter tutorial 600 ctcFilter.sh
    ${TUT} ${W}/ctcFilter)
# Its post-spacing study (./Allrun -postStudy): the window of the spacing
rbc_case_test(tutorialPostStudy tutorial 600 postStudy.sh
    ${TUT} ${W}/postStudy)

# The red cell through 2 and 4 um square pores on a 0.5 um lattice: two
# runs of 1 and 3 minutes side by side (longer while other tests share
# the cores)
rbc_case_test(tutorialRbcPore tutorial 1500 rbcPore.sh ${TUT} ${W}/rbcPore)
# The library's RBCskalak (a membrane that keeps its area) through 2.5 and
# 3 um pores at 600 Pa: two runs of about a minute side by side
rbc_case_test(tutorialRbcPoreSkalak tutorial 900 rbcPoreSkalak.sh ${TUT}
    ${W}/rbcPoreSkalak)
