# The mowersim command line as a user runs it: the example system end to end, and bad input
# giving one clear line, the documented exit code (1 a failed run, 2 a command-line error) and
# nothing done before the failure (expect.cmake). One test per row of issue 16's table.
set(example ${PROJECT_SOURCE_DIR}/vehicles/example/rigid_body_on_tires.ssd)
set(out ${CMAKE_BINARY_DIR}/test-out/cli)

# cli_expect(<name> <exit code> <regex> <mowersim arguments>...)
function(cli_expect name exit regex)
  add_test(NAME Cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:mowersim>;${ARGN}" -DEXIT=${exit}
            "-DEXPECT=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
endfunction()

# Systems whose joint ports are apart in the reference pose (offset_joint.ssd.in).
function(offset_system file type p1_x p1_z hub_z axis_attr)
  set(FMU_DIR ${MOWERSIM_FMU_DIR})
  set(TYPE ${type})
  set(P1_X ${p1_x})
  set(P1_Z ${p1_z})
  set(HUB_Z ${hub_z})
  set(AXIS_ATTR "${axis_attr}")
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/offset_joint.ssd.in ${CMAKE_CURRENT_BINARY_DIR}/${file} @ONLY)
endfunction()
offset_system(tire_0.8m_away.ssd fixed 0.8 0.3 0 "")
offset_system(pivot_2mm_away.ssd revolute 0 0.302 0.3 " axis=\"0 1 0\"")
set(far ${CMAKE_CURRENT_BINARY_DIR}/tire_0.8m_away.ssd)
set(pivot ${CMAKE_CURRENT_BINARY_DIR}/pivot_2mm_away.ssd)

# --- runs that succeed ---
add_test(NAME Cli.AnalyzeRunsTheExampleSystem
  COMMAND mowersim analyze ${example} --out ${out}/analyze --stop-time 0.3)
set_tests_properties(Cli.AnalyzeRunsTheExampleSystem PROPERTIES
  PASS_REGULAR_EXPRESSION "largest probe difference .* of the peak")
add_test(NAME Cli.SimulateWritesTheProbesCsv
  COMMAND mowersim simulate ${example} --stop-time 0.05 --coupling cosim --out ${out}/simulate)
set_tests_properties(Cli.SimulateWritesTheProbesCsv PROPERTIES
  PASS_REGULAR_EXPRESSION "cosim: 51 samples to .*cosim.csv")
add_test(NAME Cli.TheSameRunTwiceGivesIdenticalFiles
  COMMAND ${CMAKE_COMMAND} -DMOWERSIM=$<TARGET_FILE:mowersim> -DSYSTEM=${example}
          -DOUT=${out}/twice -P ${CMAKE_CURRENT_SOURCE_DIR}/identical_runs.cmake)
set_tests_properties(Cli.TheSameRunTwiceGivesIdenticalFiles PROPERTIES
  PASS_REGULAR_EXPRESSION "output files identical in two runs")

# Row 3: statics and modes as soon as they are known; skip, shorten or pick the transient.
add_test(NAME Cli.AnalyzePrintsStaticsAndModesBeforeTheTransientEnds
  COMMAND ${CMAKE_COMMAND} -DMOWERSIM=$<TARGET_FILE:mowersim> -DSYSTEM=${example}
          -DOUT=${out}/progress -P ${CMAKE_CURRENT_SOURCE_DIR}/analyze_progress.cmake)
set_tests_properties(Cli.AnalyzePrintsStaticsAndModesBeforeTheTransientEnds PROPERTIES
  PASS_REGULAR_EXPRESSION "statics and modes printed and in summary.txt while the transient ran")
cli_expect(AnalyzeWithoutTransientStopsAfterTheModes 0
  "Modes at the static equilibrium.*Transient: not run \\(--no-transient\\)"
  analyze ${example} --no-transient --out ${out}/no_transient)
cli_expect(AnalyzeRunsOneCouplingFromTheEquilibrium 0
  "from the static equilibrium.*strong coupling \\(IDA \\+ KLU\\): .*Files: [^\n]*transient_strong.csv, report.html, report.json\n"
  analyze ${example} --coupling strong --from-equilibrium --stop-time 0.05 --out ${out}/strong_only)

# Row 4: joint ports apart in the reference pose.
cli_expect(FixedJointPortsFarApartAreAnError 1
  "[^\n]*tire_0.8m_away.ssd:[0-9]+: fixed joint 'hub': ports body.p1 at \\(0.8, 0, 0.3\\) m and tire.hub at \\(0, 0, 0\\) m are 0.8544 m apart in the reference pose"
  simulate ${far} --stop-time 0.01 --out ${out}/far)
cli_expect(RevoluteJointPortsTwoMillimetresApartAreAnError 1
  "[^\n]*pivot_2mm_away.ssd:[0-9]+: revolute joint 'hub': .* are 0.002 m apart .*more than 0.001 m"
  linearize ${pivot} --out ${out}/pivot)
cli_expect(AcceptedOffsetIsAWarning 0
  "mowersim: warning: [^\n]*0.8544 m apart in the reference pose; accepted \\(--accept-offsets\\).*cosim: 3 samples"
  simulate ${far} --accept-offsets --stop-time 0.002 --coupling cosim --out ${out}/far_accepted)

# Row 5: options that do nothing in the chosen mode; a stop time between two steps.
cli_expect(InterfaceWithStrongCouplingIsRefused 2
  "--interface picks the co-simulation's reaction scheme and does nothing with --coupling strong"
  simulate ${example} --stop-time 0.01 --coupling strong --interface held --out ${out}/bad)
cli_expect(TolerancesWithCosimulationAreRefused 2
  "--rtol/--atol are the strong coupling's IDA tolerances and do nothing with --coupling cosim"
  analyze ${example} --coupling cosim --atol 1e-9 --out ${out}/bad)
cli_expect(StopTimeBetweenTwoStepsIsRefusedWithTheMultiples 2
  "--stop-time 0.01 s is not a multiple of --step 0.003 s \\(3.333 steps\\).*would end at 0.009 s: give --stop-time 0.009 or 0.012 s"
  simulate ${example} --stop-time 0.01 --step 0.003 --out ${out}/bad)
cli_expect(MaxMacroStepWithStrongCouplingIsRefused 2
  "--max-macro-step is the co-simulation's macro-step control with the ramp interface"
  simulate ${example} --stop-time 0.01 --coupling strong --max-macro-step 0.008 --out ${out}/bad)
cli_expect(MaxMacroStepNotAPowerOfTwoOfTheStepIsRefused 2
  "--max-macro-step 0.006 s must be --step 0.001 s times a power of two \\(or 0: fixed\\)"
  simulate ${example} --stop-time 0.01 --coupling cosim --max-macro-step 0.006 --out ${out}/bad)
cli_expect(MaxMacroStepWithVarColumnsIsRefused 2
  "--max-macro-step interpolates the probes between macro steps; --var columns cannot be"
  simulate ${example} --stop-time 0.01 --coupling cosim --max-macro-step 0.008 --var body.q.cog.uz --out ${out}/bad)
cli_expect(TransientOptionWithNoTransientIsRefused 2
  "--stop-time excludes --no-transient"
  analyze ${example} --no-transient --stop-time 2 --out ${out}/bad)

# Row 6: parse errors as docs/cli.md says.
cli_expect(NoCommandIsACommandLineError 2 "no command given; give one of demo, simulate, linearize, analyze, info")
cli_expect(UnknownCommandIsNamed 2 "unknown command 'analyse'" analyse ${example})
cli_expect(MisspelledOptionValueIsACommandLineError 2
  "--coupling: 'strnog' is not one of strong, cosim \\(mowersim simulate --help\\)"
  simulate ${example} --stop-time 0.01 --coupling strnog)
cli_expect(MisspelledOptionIsACommandLineError 2 "The following arguments? (was|were) not expected: [^\n]*--stop-tme"
  analyze ${example} --stop-tme 1)
cli_expect(MissingSystemArgumentIsACommandLineError 2 "SYSTEM.ssd is required \\(mowersim simulate --help\\)"
  simulate --stop-time 0.01)
cli_expect(MissingSystemFileIsNamedWithTheCause 1
  "cannot read system file [^\n]*no_such_system.ssd: No such file or directory"
  analyze ${CMAKE_CURRENT_SOURCE_DIR}/no_such_system.ssd --out ${out}/bad)
cli_expect(HelpShowsTheDefaults 0
  "--out TEXT=out/analysis.*--stop-time FLOAT=1 .*--step FLOAT=0.001 .*--coupling [^\n]*=both"
  analyze --help)

# Row 7: an output folder that cannot be written, before any work, with the real cause.
cli_expect(OutputFolderUnderAFileIsRefusedWithTheCause 1
  "output folder [^\n]*broken.ssd/results cannot be created: Not a directory"
  analyze ${example} --out ${CMAKE_CURRENT_SOURCE_DIR}/broken.ssd/results)

# Row 8: --var takes outputs and port quantities, units in the column names (var_columns_test).
cli_expect(UnknownVariableIsNamed 1 "--var body.nothing: no such state, output or port quantity"
  simulate ${example} --stop-time 0.01 --var body.nothing --out ${out}/bad)
add_executable(cli_tests var_columns_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE MOWERSIM_EXE="$<TARGET_FILE:mowersim>"
  MOWERSIM_EXAMPLE="${example}" MOWERSIM_TEST_OUT="${out}/var")
add_dependencies(cli_tests mowersim)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# mowersim info on a system and on an FMU.
cli_expect(InfoListsPortsParametersJointsAndProbesOfASystem 0
  "component body .*ports \\(reference position x y z, m\\):\n    p1 \\(1.25, 0.5, 0.203\\).*    mass +167 kg .*\\[set by the system, line [0-9]+\\].*joints:\n  hub_fl \\(line [0-9]+\\): fixed body.p1 - tire_fl.hub, ports 0 m apart.*probes.*P1 \\(line [0-9]+\\): body.p5 at \\(1.35, 0.3, 0.4\\) m, along \\(0, 0, 1\\)"
  info ${example})
cli_expect(InfoListsTheOutputsOfAnFmu 0
  "model Tire.*every port <p> has.*outputs: x y z \\(m\\); rx ry rz \\(rad\\).*inputs \\(the joint's wrench\\): fx fy fz \\(N\\); mx my mz \\(N.m\\).*contact_force +[-0-9.e]+ N +Vertical ground contact force"
  info ${MOWERSIM_FMU_DIR}/Tire.fmu)
cli_expect(MalformedSystemFileIsNamedWithItsLine 1 "[^\n]*broken.ssd:[0-9]+: "
  linearize ${CMAKE_CURRENT_SOURCE_DIR}/broken.ssd --out ${out}/broken)
cli_expect(NegativeStopTimeIsRefused 2 "--stop-time must be positive"
  simulate ${example} --stop-time -1)
cli_expect(ToleranceOutOfRangeIsRefused 2 "--rtol must be in \\(0, 1\\), got 2"
  simulate ${example} --stop-time 0.01 --rtol 2 --out ${out}/bad)
add_test(NAME Cli.CalibrationIsExactAndRepeatable
  COMMAND ${CMAKE_COMMAND} -DMOWERSIM=$<TARGET_FILE:mowersim> -DSYSTEM=${example}
          -DTARGETS=${CMAKE_CURRENT_SOURCE_DIR}/heave_pitch_targets.csv -DOUT=${out}/calibration
          -P ${CMAKE_CURRENT_SOURCE_DIR}/calibration_repeatable.cmake)
set_tests_properties(Cli.CalibrationIsExactAndRepeatable PROPERTIES
  PASS_REGULAR_EXPRESSION "calibration repeatable")
