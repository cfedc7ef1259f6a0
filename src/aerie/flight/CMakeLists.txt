# The swarm layer. The pure parts (neighbour index, Reynolds vectors, SimAP control laws, run
# summary) depend only on base; the UAV player and its systems sit on core and fdm.
set(AERIE_FLIGHT_SOURCES neighbour_index.cpp reynolds.cpp simap_law.cpp swarm_summary.cpp)
set(AERIE_FLIGHT_DEPS aerie_base nlohmann_json::nlohmann_json)
if(TARGET aerie_core AND TARGET aerie_fdm)
  list(APPEND AERIE_FLIGHT_SOURCES
    swarm_world.cpp flight_model.cpp swarm_autopilot.cpp simap.cpp waypoint.cpp navigation.cpp
    onboard_control_agent.cpp reynolds_agent.cpp uav.cpp random_swarm.cpp swarm_outputs.cpp)
  list(APPEND AERIE_FLIGHT_DEPS aerie_core aerie_fdm)
endif()
# An OBJECT library rather than aerie_add_library's static one: the types register themselves
# with the Factory from static initialisers that nothing references, which a static archive
# would drop at link time. Otherwise the same settings as aerie_add_library.
add_library(aerie_flight OBJECT ${AERIE_FLIGHT_SOURCES})
add_library(aerie::flight ALIAS aerie_flight)
target_include_directories(aerie_flight PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aerie_flight PUBLIC ${AERIE_FLIGHT_DEPS} PRIVATE aerie_options)
# Where FlightModel looks for aircraft after the scenario's folder: the source tree, then
# the install prefix's data folder.
target_compile_definitions(aerie_flight PRIVATE AERIE_FLIGHT_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}"
  AERIE_FLIGHT_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aerie")

set(AERIE_FLIGHT_TESTS test/neighbour_index_test.cpp test/reynolds_test.cpp
  test/swarm_summary_test.cpp)
if(TARGET aerie_core AND TARGET aerie_fdm)
  list(APPEND AERIE_FLIGHT_TESTS test/simap_flight_test.cpp test/swarm_scenario_test.cpp)
endif()
aerie_add_test(aerie_flight_tests SOURCES ${AERIE_FLIGHT_TESTS} DEPS aerie_flight)

# The plugin example, as a user builds it: install into a fresh prefix, build
# examples/custom_agent with find_package(aerie), run it with --plugin.
if(AERIE_BUILD_TESTS AND TARGET aerie_core AND TARGET aerie_fdm)
  add_test(NAME flight.plugin_example
           COMMAND sh ${CMAKE_SOURCE_DIR}/examples/custom_agent/run_example.sh
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plugin_example)
  set_tests_properties(flight.plugin_example PROPERTIES TIMEOUT 600
    PASS_REGULAR_EXPRESSION "8 swarming UAVs, 3 navigators.*UAVs lost: 0")
endif()
