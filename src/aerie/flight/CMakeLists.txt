# The swarm layer, on core (the tree) and fdm (the flight dynamics engine). The pure parts
# (neighbour index, Reynolds vectors, SimAP's control laws, the run summary) use no tree and
# are tested on their own; the UAV player and its systems are the tree's adapters.
set(AERIE_FLIGHT_SOURCES neighbour_index.cpp reynolds.cpp simap_law.cpp swarm_summary.cpp
  swarm_world.cpp flight_model.cpp swarm_autopilot.cpp simap.cpp waypoint.cpp navigation.cpp
  onboard_control_agent.cpp reynolds_agent.cpp uav.cpp random_swarm.cpp swarm_outputs.cpp)
set(AERIE_FLIGHT_DEPS aerie_base aerie_core aerie_fdm nlohmann_json::nlohmann_json)
# An OBJECT library rather than aerie_add_library's static one: the types register themselves
# with the Factory from static initialisers that nothing references, which a static archive
# would drop at link time. Otherwise the same settings as aerie_add_library.
add_library(aerie_flight OBJECT ${AERIE_FLIGHT_SOURCES})
add_library(aerie::flight ALIAS aerie_flight)
aerie_module_includes(aerie_flight flight)
target_link_libraries(aerie_flight PUBLIC ${AERIE_FLIGHT_DEPS} PRIVATE aerie_options)
# Where FlightModel looks for aircraft after the scenario's folder: the source tree, then
# the install prefix's data folder.
target_compile_definitions(aerie_flight PRIVATE AERIE_FLIGHT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}"
  AERIE_FLIGHT_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aerie")

set(AERIE_FLIGHT_TESTS test/neighbour_index_test.cpp test/reynolds_test.cpp
  test/swarm_summary_test.cpp test/simap_flight_test.cpp test/swarm_scenario_test.cpp
  test/swarm_io_test.cpp test/large_start_test.cpp test/step_phase_test.cpp
  test/publication_test.cpp)
aerie_add_test(aerie_flight_tests SOURCES ${AERIE_FLIGHT_TESTS} DEPS aerie_flight)

# The plugin example, as a user builds it: install into a fresh prefix, build
# examples/custom_agent with find_package(aerie), run it with --plugin.
if(AERIE_BUILD_TESTS)
  add_test(NAME flight.plugin_example
           COMMAND sh ${CMAKE_SOURCE_DIR}/examples/custom_agent/run_example.sh
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plugin_example)
  set_tests_properties(flight.plugin_example PROPERTIES TIMEOUT 600
    PASS_REGULAR_EXPRESSION "8 swarming UAVs, 3 navigators.*UAVs lost: 0")
endif()

# Scenario errors found by `check` (the same build step as `run`): file:line:col and exit 2.
block()
  set(bad ${CMAKE_CURRENT_SOURCE_DIR}/test/bad)
  aerie_expect(flight.check_refuses_a_missing_aircraft 2
    "no_such_aircraft.edl:5:26: error: aircraft 'aircraft/no_such_plane' not found"
    $<TARGET_FILE:aerie> check ${bad}/no_such_aircraft.edl)
  aerie_expect(flight.run_refuses_a_missing_aircraft 2
    "no_such_aircraft.edl:5:26: error: aircraft 'aircraft/no_such_plane' not found"
    $<TARGET_FILE:aerie> run --fast --duration 1 ${bad}/no_such_aircraft.edl)
  aerie_expect(flight.check_refuses_an_aircraft_that_is_no_file 2
    "dev_zero_aircraft.edl:5:26: error: cannot load aircraft /dev/zero.*not a regular file"
    $<TARGET_FILE:aerie> check ${bad}/dev_zero_aircraft.edl)
  aerie_expect(flight.check_refuses_an_agent_without_a_uav 2
    "agent_without_uav.edl:4:62: error: ReynoldsAgent is an onboard control agent: it needs a UAV owner"
    $<TARGET_FILE:aerie> check ${bad}/agent_without_uav.edl)
  aerie_expect(flight.check_refuses_untrimmable_initial_states 2
    "untrimmable.edl:5:13: error: cannot trim.*initAlt is 0.*untrimmable.edl:6:11: error: cannot trim.*98430 ft.*untrimmable.edl:7:11: error: cannot trim.*200.0 kt.*3 error"
    $<TARGET_FILE:aerie> check ${bad}/untrimmable.edl)
  aerie_expect(flight.check_refuses_overlapping_swarm_ids 2
    "overlapping_ids.edl:6:24: error: duplicate player id 102.*overlapping_ids.edl:4:9: note: first used by 'n1'"
    $<TARGET_FILE:aerie> check ${bad}/overlapping_ids.edl)
  aerie_expect(flight.check_refuses_bad_large_start_slots 2
    "bad_large_start.edl:5:78: error: value out of range for slot 'headingSpread'.*bad_large_start.edl:7:68: error: value out of range for slot 'firstDecisionWithin': -1 s.*bad_large_start.edl:8:78: error: wrong value type for slot 'headingSpread'.*3 error"
    $<TARGET_FILE:aerie> check ${bad}/bad_large_start.edl)
  aerie_expect(flight.check_refuses_a_swarm_that_does_not_fit 2
    "crowded_swarm.edl:4:12: error: cannot place 50 UAVs 100 m apart within a radius of 150 m between altitudes 4000 m and 4060 m: gave up after placing [0-9]+ \\(widen radius"
    $<TARGET_FILE:aerie> check ${bad}/crowded_swarm.edl)
  aerie_expect(flight.check_counts_players_after_expansion 0
    "demo2.epp: OK \\(67 players\\)"
    $<TARGET_FILE:aerie> check ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp)
  # Outputs: checked before the first frame (exit 2), a write that fails later exits 1.
  set(demo2 ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp)
  aerie_expect(flight.run_refuses_two_outputs_naming_one_file 2
    "two outputs name one file: .*same.json \\(--stats and --summary\\)"
    $<TARGET_FILE:aerie> run --fast --duration 1 ${demo2}
    --stats ${CMAKE_CURRENT_BINARY_DIR}/same.json --summary ${CMAKE_CURRENT_BINARY_DIR}/same.json)
  aerie_expect(flight.run_refuses_an_output_naming_the_scenario 2
    "--trajectories: output .*demo2.epp would overwrite the scenario file"
    $<TARGET_FILE:aerie> run --fast --duration 1 ${demo2} --trajectories ${demo2})
  aerie_expect(flight.run_refuses_an_unwritable_output_before_running 2
    "aerie: --summary: cannot write /nonexistent-dir/s.json: No such file or directory"
    $<TARGET_FILE:aerie> run --fast --duration 1 --quiet ${demo2} --summary /nonexistent-dir/s.json)
  foreach(flag --stats --frames-csv --summary --trajectories)
    string(REPLACE "-" "" what ${flag})
    aerie_expect(flight.run_reports_a_failed_write_${what} 1
      "aerie: cannot write /dev/full: No space left on device"
      $<TARGET_FILE:aerie> run --fast --duration 2 --quiet ${demo2} ${flag} /dev/full)
  endforeach()
endblock()
# dump shows where each generated UAV was placed (the build step of run, with its seed).
aerie_expect(flight.dump_shows_generated_placement 0
  "uav100: UAV.*id = 100.*initXPos = -?[0-9]+\\.[0-9]+ m\n *initYPos = -?[0-9]+\\.[0-9]+ m\n"
  $<TARGET_FILE:aerie> dump -D SWARM_SIZE=2 ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp)
