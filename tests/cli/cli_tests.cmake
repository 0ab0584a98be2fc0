# CLI error handling: each bad input must end with exit status 2 and one stderr line
# "replan: error: ..." that names the problem. Fixture worlds are in tests/data/.
set(REPLAN_TEST_DATA ${CMAKE_CURRENT_LIST_DIR}/../data)

# replan_cli_error(NAME REGEX ARGS...): `replan ARGS...` must fail with a message matching REGEX.
function(replan_cli_error name regex)
  # $<SEMICOLON> keeps the command one ;-list argument through add_test.
  list(JOIN ARGN "$<SEMICOLON>" args)
  add_test(NAME cli_error.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:replan_cli>$<SEMICOLON>${args}"
                   "-DREGEX=${regex}" -DEXPECT_RC=2 -P ${CMAKE_CURRENT_LIST_DIR}/../support/expect_error.cmake)
endfunction()

set(ok_run --planner rrt-connect --budget 0.001)
replan_cli_error(bad_syntax "^replan: error: world file '[^']*bad_syntax\\.toml': line 5: "
                 run --world ${REPLAN_TEST_DATA}/bad_syntax.toml ${ok_run})
replan_cli_error(start_in_obstacle
                 "^replan: error: world file '[^']*start_in_obstacle\\.toml': field 'start': inside rectangles\\[0\\]"
                 run --world ${REPLAN_TEST_DATA}/start_in_obstacle.toml ${ok_run})
replan_cli_error(unreachable_goal
                 "^replan: error: world file '[^']*unreachable_goal\\.toml': field 'goal': unreachable"
                 run --world ${REPLAN_TEST_DATA}/unreachable_goal.toml ${ok_run})
replan_cli_error(missing_field
                 "^replan: error: world file '[^']*missing_field\\.toml': field 'sensor_range': missing$"
                 run --world ${REPLAN_TEST_DATA}/missing_field.toml ${ok_run})
replan_cli_error(world_check_unreachable "field 'goal': unreachable"
                 world check ${REPLAN_TEST_DATA}/unreachable_goal.toml)
replan_cli_error(missing_world_file "^replan: error: .*no_such_world\\.toml"
                 run --world ${REPLAN_TEST_DATA}/no_such_world.toml ${ok_run})
replan_cli_error(negative_budget "^replan: error: option 'budget': must be a positive number"
                 run --world wall-gap --planner rrt-connect --budget -1)
replan_cli_error(unknown_planner
                 "^replan: error: unknown planner 'rrt-magic' \\(known: rrt-connect rrt-connect-smoothed rrt-star .*rrtx rrtx-initial oracle( ompl:[A-Za-z]+)*\\)$"
                 run --world wall-gap --planner rrt-magic)
replan_cli_error(asao_bad_parameter
                 "^replan: error: planner 'eit-star': parameter 'repair_factor' = 0.5 is out of range"
                 run --world wall-gap --planner eit-star --param repair_factor=0.5)
replan_cli_error(bench_unknown_planner "^replan: error: unknown planner 'nope'"
                 bench convergence --planners nope)
replan_cli_error(bench_unknown_benchmark "^replan: error: bench: unknown benchmark 'speed'"
                 bench speed)
replan_cli_error(unknown_option "^replan: error: run: unknown option '--bogus'"
                 run --world wall-gap --planner rrt-connect --bogus 1)
replan_cli_error(unknown_world "^replan: error: unknown world 'moon' "
                 run --world moon --planner rrt-connect)
replan_cli_error(unknown_param
                 "^replan: error: planner 'rrt-connect': unknown parameter 'speed' \\(known: "
                 run --world wall-gap --planner rrt-connect --param speed=2)
replan_cli_error(param_out_of_range
                 "^replan: error: planner 'rrt-connect': parameter 'range' = -1 is out of range"
                 run --world wall-gap --planner rrt-connect --param range=-1)
replan_cli_error(param_not_integer "parameter 'max_iterations' = 2\\.5 is out of range: must be an integer"
                 run --world wall-gap --planner rrt-connect --param max_iterations=2.5)
replan_cli_error(param_not_number "^replan: error: option '--param range': 'abc' is not a number$"
                 run --world wall-gap --planner rrt-connect --param range=abc)
replan_cli_error(missing_planner "^replan: error: run: option '--planner' is required$"
                 run --world wall-gap)
replan_cli_error(unknown_command "^replan: error: unknown command 'fly'" fly)
replan_cli_error(plot_missing_trace "^replan: error: cannot read '[^']*no_such_trace\\.json'"
                 plot ${REPLAN_TEST_DATA}/no_such_trace.json --out plot.svg)
replan_cli_error(param_of_other_variant "planner 'rrt-connect': unknown parameter 'smoothing_passes'"
                 run --world wall-gap --planner rrt-connect --param smoothing_passes=1)

# The oracle planner runs from the command line on a built-in world and reaches the goal.
add_test(NAME cli.oracle_run
         COMMAND replan_cli run --world wall-gap --planner oracle --runs 2 --quiet)
set_tests_properties(cli.oracle_run PROPERTIES PASS_REGULAR_EXPRESSION
                     "^wall-gap \\| Oracle \\(exact optimum\\) \\| .* \\| success 100% \\| median path length 0\\.37")
# Experiment files: every error names the file, the line and the key.
replan_cli_error(experiment_unknown_key
                 "^replan: error: experiment file '[^']*experiment_unknown_key\\.toml': line 3: key 'budget': unknown key \\(known: budgets, "
                 experiment run ${REPLAN_TEST_DATA}/experiment_unknown_key.toml --db unused.sqlite)
replan_cli_error(experiment_wrong_type
                 "^replan: error: experiment file '[^']*experiment_wrong_type\\.toml': line 3: key 'budgets': must be an array$"
                 experiment run ${REPLAN_TEST_DATA}/experiment_wrong_type.toml --db unused.sqlite)
replan_cli_error(experiment_unknown_world
                 "^replan: error: experiment file '[^']*experiment_unknown_world\\.toml': line 7: key 'worlds\\[1\\]\\.world': unknown world 'moon'"
                 experiment run ${REPLAN_TEST_DATA}/experiment_unknown_world.toml --db unused.sqlite)
replan_cli_error(experiment_unknown_planner
                 "^replan: error: experiment file '[^']*experiment_unknown_planner\\.toml': line 5: key 'planners\\[1\\]\\.name': unknown planner 'warp-drive' \\(available: RRT-Connect \\(rrt-connect\\)"
                 experiment run ${REPLAN_TEST_DATA}/experiment_unknown_planner.toml --db unused.sqlite)
replan_cli_error(experiment_bad_param
                 "^replan: error: experiment file '[^']*experiment_bad_param\\.toml': line 4: key 'planners\\[0\\]\\.params\\.range': must be a number$"
                 experiment run ${REPLAN_TEST_DATA}/experiment_bad_param.toml --db unused.sqlite)
replan_cli_error(experiment_missing_file "^replan: error: cannot read '[^']*no_such_experiment\\.toml'"
                 experiment run ${REPLAN_TEST_DATA}/no_such_experiment.toml --db unused.sqlite)
replan_cli_error(experiment_missing_db "^replan: error: experiment run: option '--db' is required$"
                 experiment run ${REPLAN_TEST_DATA}/experiment_unknown_key.toml)
replan_cli_error(experiment_bad_shard "^replan: error: option '--shard': '0/4' must be K/N"
                 experiment run ${PROJECT_SOURCE_DIR}/experiments/default.toml --db unused.sqlite --shard 0/4)
replan_cli_error(experiment_report_no_db "^replan: error: results database '[^']*no_such\\.sqlite': no such file$"
                 experiment report ${REPLAN_TEST_DATA}/no_such.sqlite --out unused)
replan_cli_error(experiment_unknown_subcommand "^replan: error: experiment: unknown subcommand 'fly'" experiment fly)
# RRT^X runs from the command line, full and initial, with a parameter; the trace records the
# uncounted change-detection time of every query.
foreach(planner rrtx rrtx-initial)
  set(trace ${CMAKE_CURRENT_BINARY_DIR}/cli_run_${planner}.trace.json)
  add_test(NAME cli.run_${planner}
           COMMAND ${CMAKE_COMMAND}
                   "-DCMD=$<TARGET_FILE:replan_cli>$<SEMICOLON>run$<SEMICOLON>--world$<SEMICOLON>wall-gap$<SEMICOLON>--planner$<SEMICOLON>${planner}$<SEMICOLON>--runs$<SEMICOLON>3$<SEMICOLON>--budget$<SEMICOLON>0.001$<SEMICOLON>--param$<SEMICOLON>epsilon=0.01$<SEMICOLON>--quiet$<SEMICOLON>--trace$<SEMICOLON>${trace}"
                   "-DREGEX=^wall-gap [|] RRT\\^X[^|]* [|] budget 0.001 s [|] 3 runs [|] success"
                   -DFILE=${trace} "-DFILE_REGEX=\"uncounted_time\":" -P ${CMAKE_CURRENT_LIST_DIR}/../support/expect_run.cmake)
endforeach()
# Arm planning on MotionBenchMaker-style problems (replan's FR3 and a test scene): a run that
# writes JSON, and malformed request and scene files.
set(fr3 --robot ${PROJECT_SOURCE_DIR}/robots/fr3/fr3.urdf --srdf ${PROJECT_SOURCE_DIR}/robots/fr3/fr3.srdf)
set(mbm_json ${CMAKE_CURRENT_BINARY_DIR}/cli_bench_mbm.json)
add_test(NAME cli.bench_mbm_fr3
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:replan_cli>$<SEMICOLON>bench$<SEMICOLON>mbm$<SEMICOLON>--robot$<SEMICOLON>${PROJECT_SOURCE_DIR}/robots/fr3/fr3.urdf$<SEMICOLON>--srdf$<SEMICOLON>${PROJECT_SOURCE_DIR}/robots/fr3/fr3.srdf$<SEMICOLON>--problems$<SEMICOLON>${REPLAN_TEST_DATA}/mbm_fr3$<SEMICOLON>--quiet$<SEMICOLON>--json$<SEMICOLON>${mbm_json}"
                 "-DREGEX=[|] all [|] 2 [|] 2 [|]"
                 -DFILE=${mbm_json} "-DFILE_REGEX=\"median_cost_simplified\":" -P ${CMAKE_CURRENT_LIST_DIR}/../support/expect_run.cmake)
replan_cli_error(mbm_bad_request
                 "^replan: error: request '[^']*mbm_bad_request/post/request0001\\.yaml': line 11: field 'goal_constraints\\[0\\]\\.joint_constraints\\[3\\]\\.position': 'bent' is not a number$"
                 bench mbm ${fr3} --problems ${REPLAN_TEST_DATA}/mbm_bad_request --quiet)
replan_cli_error(mbm_bad_scene
                 "^replan: error: scene '[^']*mbm_bad_scene/post/scene0001\\.yaml': line 13: field 'world\\.collision_objects\\[1\\] \\(id 'post'\\)\\.primitives\\[0\\]\\.type': unsupported primitive type 'cone'"
                 bench mbm ${fr3} --problems ${REPLAN_TEST_DATA}/mbm_bad_scene --quiet)
# Groups: the FR3's SRDF with a six-joint group (fr3_joint7 held at each request's start value),
# and an unknown group.
file(READ ${PROJECT_SOURCE_DIR}/robots/fr3/fr3.srdf fr3_srdf_text)
string(REPLACE "</robot>" "  <group name=\"six\"><joint name=\"fr3_joint1\"/><joint name=\"fr3_joint2\"/><joint name=\"fr3_joint3\"/><joint name=\"fr3_joint4\"/><joint name=\"fr3_joint5\"/><joint name=\"fr3_joint6\"/></group>\n</robot>" fr3_srdf_text "${fr3_srdf_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fr3_six.srdf "${fr3_srdf_text}")
set(mbm_six_json ${CMAKE_CURRENT_BINARY_DIR}/cli_bench_mbm_six.json)
add_test(NAME cli.bench_mbm_group
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:replan_cli>$<SEMICOLON>bench$<SEMICOLON>mbm$<SEMICOLON>--robot$<SEMICOLON>${PROJECT_SOURCE_DIR}/robots/fr3/fr3.urdf$<SEMICOLON>--srdf$<SEMICOLON>${CMAKE_CURRENT_BINARY_DIR}/fr3_six.srdf$<SEMICOLON>--group$<SEMICOLON>six$<SEMICOLON>--problems$<SEMICOLON>${REPLAN_TEST_DATA}/mbm_fr3$<SEMICOLON>--quiet$<SEMICOLON>--json$<SEMICOLON>${mbm_six_json}"
                 "-DREGEX=[|] all [|] 2 [|] 2 [|]"
                 -DFILE=${mbm_six_json} "-DFILE_REGEX=\"group\": *\"six\"" -P ${CMAKE_CURRENT_LIST_DIR}/../support/expect_run.cmake)
replan_cli_error(mbm_unknown_group "^replan: error: .*group 'nope'.*fr3_arm"
                 bench mbm ${fr3} --problems ${REPLAN_TEST_DATA}/mbm_fr3 --group nope)
replan_cli_error(mbm_unknown_planner "^replan: error: unknown arm planner 'prm'"
                 bench mbm ${fr3} --problems ${REPLAN_TEST_DATA}/mbm_fr3 --planner prm)
replan_cli_error(mbm_missing_problems "^replan: error: problems '[^']*no_such_dir': not a directory$"
                 bench mbm ${fr3} --problems ${REPLAN_TEST_DATA}/no_such_dir)

# Arm replanning.
replan_cli_error(arm_unknown_scenario "^replan: error: unknown arm scenario 'nope' \\(built-in: box-crossing"
                 arm demo --scenario nope)
replan_cli_error(arm_bad_scenario_field
                 "^replan: error: scenario '[^']*arm_bad_scenario\\.yaml': line 7: field 'obstacles\\[0\\]\\.radius': must be positive"
                 arm demo --scenario ${REPLAN_TEST_DATA}/arm_bad_scenario.yaml)
replan_cli_error(arm_unknown_replanning_param "^replan: error: --set: unknown replanning parameter 'period'"
                 arm demo --set period=0.01)
replan_cli_error(arm_param_not_assignment "^replan: error: arm demo: option '--param': 'range' is not NAME=VALUE$"
                 arm demo --param range)
replan_cli_error(arm_set_not_number "^replan: error: option '--set control_period': 'fast' is not a number$"
                 arm demo --set control_period=fast)
replan_cli_error(arm_param_not_integer "^replan: error: planner 'eit-star': parameter 'batch_size' = 2\\.5 is out of range: must be an integer"
                 arm demo --planner eit-star --param batch_size=2.5)
replan_cli_error(arm_unknown_planner "unknown arm planner|no-such-planner"
                 arm demo --planner no-such-planner)
replan_cli_error(arm_experiment_unknown_planner
                 "^replan: error: experiment file '[^']*arm_bad_experiment\\.toml': line [0-9]+: key 'planners\\[0\\]': .*no-such-planner"
                 arm experiment ${REPLAN_TEST_DATA}/arm_bad_experiment.toml)
replan_cli_error(arm_experiment_bad_key
                 "^replan: error: experiment file '[^']*arm_bad_replanning_key\\.toml': line [0-9]+: key 'replanning\\.period': .*unknown replanning parameter"
                 arm experiment ${REPLAN_TEST_DATA}/arm_bad_replanning_key.toml)
replan_cli_error(arm_unknown_command "^replan: error: unknown arm command 'fly'" arm fly)

# `replan --version` names the SIMD kernel that runs; a REPLAN_SIMD this CPU cannot run is a
# clear error.
add_test(NAME cli.version_names_simd_kernel COMMAND replan_cli --version)
set_tests_properties(cli.version_names_simd_kernel PROPERTIES
  PASS_REGULAR_EXPRESSION "simd kernel: [a-z0-9]+ \\([0-9]+ lanes; compiled: ")
add_test(NAME cli_error.unknown_simd_kernel
         COMMAND ${CMAKE_COMMAND} -E env REPLAN_SIMD=avx1024 ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:replan_cli>$<SEMICOLON>--version"
                 "-DREGEX=^replan: error: REPLAN_SIMD=avx1024: no such SIMD kernel on this CPU \\(available: "
                 -DEXPECT_RC=2 -P ${CMAKE_CURRENT_LIST_DIR}/../support/expect_error.cmake)

# `replan world check` accepts every shipped world file (worlds/ and the world suite in
# worlds/suite/): start and goal free, goal reachable. One test per file, named after its path.
file(GLOB_RECURSE _world_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.toml)
foreach(f IN LISTS _world_files)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/worlds ${f})
  string(REGEX REPLACE "\\.toml$" "" _rel ${_rel})
  string(REPLACE "/" "." _rel ${_rel})
  add_test(NAME cli.world_check.${_rel} COMMAND replan_cli world check ${f})
  set_tests_properties(cli.world_check.${_rel} PROPERTIES PASS_REGULAR_EXPRESSION ": ok \\([0-9]+ obstacles, goal reachable\\)")
endforeach()
