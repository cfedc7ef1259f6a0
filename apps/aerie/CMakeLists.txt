# The aerie executable: main.cpp plus every cmd_*.cpp beside it (each registers one subcommand).
file(GLOB AERIE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(aerie main.cpp ${AERIE_COMMAND_SOURCES})
target_include_directories(aerie PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include)
target_link_libraries(aerie PRIVATE aerie_options)
# Link every module library that exists (apps sit on top of all layers).
foreach(module base io edl fdm mavlink core flight record hil dis disnet view experiment)
  if(TARGET aerie_${module})
    target_link_libraries(aerie PRIVATE aerie_${module})
  endif()
endforeach()
# Plugins loaded with --plugin resolve aerie symbols from the executable.
set_target_properties(aerie PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(aerie PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS aerie RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Where the plot tools are when the executable is neither in its build tree nor installed
# (tool_path.hpp): the install prefix's data folder, then this source tree.
target_compile_definitions(aerie PRIVATE AERIE_APP_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aerie"
  AERIE_APP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The command line as a user types it: each test runs the real binary through exit_code.sh,
# which prints "exit code N" after the output, and matches the messages and the code.
if(AERIE_BUILD_TESTS)
  set(cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/test)
  set(cli_run sh ${CMAKE_SOURCE_DIR}/cmake/exit_code.sh $<TARGET_FILE:aerie>)
  set(demo ${CMAKE_SOURCE_DIR}/scenarios/demo)
  set(thesis ${CMAKE_SOURCE_DIR}/scenarios/thesis)
  function(aerie_cli_test name regex)
    add_test(NAME cli.${name} COMMAND ${cli_run} ${ARGN})
    set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" TIMEOUT 60)
  endfunction()

  # -D, -I and --plugin take one value each, before or after the file.
  aerie_cli_test(include_dir_before_file "running .*simple.edl: 5 players.*exit code 0"
                 run -I ${demo} ${demo}/simple.edl --duration 0.1 --fast)
  aerie_cli_test(defines_around_file "frameRate = 100 Hz.*exit code 0"
                 dump -D FRAME_RATE=100 ${demo}/simple.edl -I ${demo} -D UNUSED)
  aerie_cli_test(repeated_options_in_any_order "OK \\(5 players\\).*exit code 0"
                 check -I ${demo} -D A=1 ${demo}/simple.edl -I ${thesis} -D B --define C=2)
  aerie_cli_test(plugin_before_file "b1: PluginBeacon.*exit code 0"
                 dump --plugin $<TARGET_FILE:aerie_core_test_plugin> ${CMAKE_SOURCE_DIR}/src/aerie/core/test/plugin_scenario.edl)
  aerie_cli_test(plugin_before_doc_topic "## PluginBeacon.*exit code 0"
                 doc --plugin $<TARGET_FILE:aerie_core_test_plugin> types)
  aerie_cli_test(sweep_options_before_file "wrote .*sweep.csv.*exit code 0"
                 sweep -I ${thesis} -D AGENT_RATE=1 ${thesis}/demo2.epp --sizes 1 --duration 0.2
                 --fast --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_order)
  aerie_cli_test(one_value_per_option "The following argument was not expected: .*exit code 2"
                 check -I ${demo} ${thesis} ${demo}/simple.edl)
  set_tests_properties(cli.plugin_before_file cli.plugin_before_doc_topic PROPERTIES
                       DEPENDS aerie_core_test_plugin)

  # -D NAME= defines NAME as empty; -D NAME stays 1.
  aerie_cli_test(define_with_empty_value "define_empty.edl: OK \\(1 players\\).*exit code 0"
                 check -D MARK= ${cli_tests}/define_empty.edl)
  aerie_cli_test(define_without_value_is_1
                 "define_empty.edl:4:35: error: expected a Player form, got the integer 1.*exit code 2"
                 check ${cli_tests}/define_empty.edl -D MARK)

  # Numeric literals no double holds are errors at their place, in check and run alike.
  string(CONCAT overflow_regex
         "overflow.edl:3:14: error: number out of range: 1e309 \\(the largest magnitude.*"
         "overflow.edl:5:33: error: number out of range: 1e309 .*"
         "overflow.edl:6:46: error: number out of range: 1e999 .*"
         "overflow.edl:7:22: error: number out of range: 10+\\.\\.\\. .*"
         "overflow.edl: 4 error\\(s\\).*exit code 2")
  aerie_cli_test(number_out_of_range_check "${overflow_regex}" check ${cli_tests}/overflow.edl)
  aerie_cli_test(number_out_of_range_run "${overflow_regex}" run ${cli_tests}/overflow.edl --fast)

  # Floating options: nan, infinite, negative, too large are refused with the value as given.
  aerie_cli_test(run_duration_nan "--duration: expected a finite number >= 0, got 'nan'.*exit code 2"
                 run ${demo}/simple.edl --duration nan --fast)
  aerie_cli_test(run_duration_negative "--duration: expected a finite number >= 0, got '-1'\n.*exit code 2"
                 run ${demo}/simple.edl --duration -1 --fast)
  aerie_cli_test(run_duration_too_large "--duration: expected a finite number >= 0, got '1e400'.*exit code 2"
                 run ${demo}/simple.edl --duration 1e400 --fast)
  aerie_cli_test(run_trajectory_rate_nan "--trajectory-rate: expected a finite number > 0, got 'nan'.*exit code 2"
                 run ${demo}/simple.edl --trajectory-rate nan --fast)
  aerie_cli_test(run_seed_negative "--seed: expected a whole number from 0 to 18446744073709551615, got '-1'.*exit code 2"
                 run ${demo}/simple.edl --seed -1 --fast)
  # Where the time goes and how far --fast gets: the phases of each size, then the largest
  # size at 1x real time (one or two UAVs are far faster than that anywhere).
  aerie_cli_test(sweep_phases_and_real_time
                 "\n1 100.00%[^\n]*\n  phases ms \\(mean of 2 timed frames\\):[^\n]* dynamics [^\n]*\n.*largest size at least 1x real time \\(--fast\\): 2 .*exit code 0"
                 sweep ${thesis}/demo2.epp --sizes 1,2 --duration 0.4 --fast --no-plots
                 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_phases)
  # Demo 2 names no thread count: 67 players get one worker, --threads still decides.
  aerie_cli_test(run_threads_chosen_from_players
                 "67 players at 50 Hz, as fast as possible, 1 TC \\(chosen from the players\\) \\+ 0 BG.*exit code 0"
                 run ${thesis}/demo2.epp --duration 0.1 --fast)
  aerie_cli_test(run_threads_given
                 "67 players at 50 Hz, as fast as possible, 2 TC \\+ 0 BG.*exit code 0"
                 run ${thesis}/demo2.epp --duration 0.1 --fast --threads 2)
  aerie_cli_test(sweep_duration_nan "--duration: expected a finite number > 0, got 'nan'.*exit code 2"
                 sweep ${thesis}/demo2.epp --duration nan --fast)
  aerie_cli_test(sweep_duration_negative "--duration: expected a finite number > 0, got '-1'\n.*exit code 2"
                 sweep ${thesis}/demo2.epp --duration -1 --fast)
  aerie_cli_test(trim_latitude_nan "--lat-deg: expected a finite number in \\[-90, 90\\], got 'nan'.*exit code 2"
                 trim --aircraft ${CMAKE_SOURCE_DIR}/aircraft/rascal110 --vtrue-kts 45
                 --alt-msl-ft 14000 --lat-deg nan)
  aerie_cli_test(trim_speed_infinite "--vtrue-kts: expected a finite number > 0, got 'inf'.*exit code 2"
                 trim --aircraft ${CMAKE_SOURCE_DIR}/aircraft/rascal110 --vtrue-kts inf
                 --alt-msl-ft 14000)

  # sweep --size-macro must name a macro the scenario reads.
  aerie_cli_test(sweep_size_macro_unused
                 "simple.edl never uses the macro 'FRAME_RAT' that --size-macro names; did you mean 'FRAME_RATE'\\?.*exit code 2"
                 sweep ${demo}/simple.edl --size-macro FRAME_RAT --sizes 1 --duration 0.1 --fast
                 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_macro)

  # The factory stops at the error limit.
  string(REPEAT "  ( Player id: 1 tyep: 1 )\n" 500 bad_players)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_players.edl "( Simulation players: {\n${bad_players}} )\n")
  aerie_cli_test(factory_error_limit
                 "bad_players.edl:51:20: error: unknown slot 'tyep' in Player; did you mean 'type'\\?\n[^\n]*bad_players.edl:51:3: note: too many errors; stopping here\n[^\n]*bad_players.edl: 50 error\\(s\\)\nexit code 2"
                 check ${CMAKE_CURRENT_BINARY_DIR}/bad_players.edl)

  # A sweep's pictures (tools/plot_frames.py), the log-log growth of frame time among them.
  add_test(NAME cli.sweep_plots
           COMMAND sh ${cli_tests}/sweep_plots.sh $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_plots)
  set_tests_properties(cli.sweep_plots PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
    "largest size at least 1x real time \\(--fast\\): 16 .*growth.png\n.*png: sizes.png\npng: prt.png\npng: growth.png")
  # Pictures of a run (tools/plot_run.py) from its trajectories and summary.
  add_test(NAME cli.plot_run_pictures
           COMMAND sh ${cli_tests}/plot_run.sh $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_plot_run)
  set_tests_properties(cli.plot_run_pictures PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
    "run-tracks.png \\(3 navigator, 8 swarm. 26 route waypoints\\).*run-cohesion.png \\(31 samples\\).*png: run-tracks.png\npng: run-altitude.png\npng: run-cohesion.png")
  add_test(NAME cli.plot_run_refuses_other_csv
           COMMAND sh ${CMAKE_SOURCE_DIR}/cmake/exit_code.sh ${CMAKE_SOURCE_DIR}/tools/plot_run.py
                   ${cli_tests}/not_tracks.csv -o ${CMAKE_CURRENT_BINARY_DIR}/cli_plot_run_bad)
  set_tests_properties(cli.plot_run_refuses_other_csv PROPERTIES PASS_REGULAR_EXPRESSION
    "not_tracks.csv: not an aerie trajectory CSV \\(no column time_s, id, role, north_m, east_m, alt_m\\)\nexit code 1")

  # aerie experiment: built-in runner, resume after an interruption, a GNU parallel plan, and a
  # user metric from a plugin.
  add_library(aerie_metric_test_plugin MODULE test/metric_plugin.cpp)
  target_include_directories(aerie_metric_test_plugin PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(aerie_metric_test_plugin PRIVATE aerie_options)
  add_dependencies(aerie aerie_metric_test_plugin)
  add_test(NAME cli.experiment_grid_resume_plan_metric
           COMMAND sh ${cli_tests}/experiment.sh $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_experiment $<TARGET_FILE:aerie_metric_test_plugin>)
  set_tests_properties(cli.experiment_grid_resume_plan_metric PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "built-in runner: 4 rows\nuser metric column: max_altitude_m\nframes seen: 30001\n4 already finished\ninterrupted with some runs left\ninterrupted. [123] of 4 runs finished\n[123] already finished\nresumed: same CSVs\nwrote 4 runs\n4 runs collected, 0 not finished\nparallel plan: same CSVs")
  # With a DisNetIO each run also writes its summary (its "dis" section), as `aerie run` does.
  add_test(NAME cli.experiment_writes_the_dis_summary_of_each_run
           COMMAND sh ${cli_tests}/experiment_dis.sh $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_experiment_dis)
  set_tests_properties(cli.experiment_writes_the_dis_summary_of_each_run PROPERTIES TIMEOUT 60
    PASS_REGULAR_EXPRESSION "dis section: udp://239.255.42.74:3074\nfirst: 6 remove: 6\nno DisNetIO: no summary.json")
  aerie_cli_test(experiment_refuses_bad_vary "aerie experiment: --vary SIZE: expected NAME=V1,V2,...\nexit code 2"
                 experiment ${thesis}/demo2.epp --vary SIZE)
  aerie_cli_test(experiment_checks_the_scenario_first "navigators.epp:[0-9]+:1: error: #error NAVIGATORS must be from 0 to 3.*grid point runs/NAVIGATORS=7\nexit code 2"
                 experiment ${thesis}/demo2.epp --vary NAVIGATORS=2,7 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_exp_bad)

  # File names are bytes: outputs are written, as valid JSON, whatever bytes the name holds.
  add_test(NAME cli.non_utf8_file_name
           COMMAND sh ${cli_tests}/non_utf8_name.sh $<TARGET_FILE:aerie> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_non_utf8)
  set_tests_properties(cli.non_utf8_file_name PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "valid JSON: summary_2.json\nscenario: '.*swarm\\\\ufffd.epp'")
endif()
