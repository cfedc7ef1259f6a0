# aerie_fdm: the flight dynamics engine (JSBSim-format aircraft). Depends only on base, pugixml
# and nlohmann_json (INIT.json of `aerie fly`).
aerie_add_library(fdm
  SOURCES
    text_file.cpp xml.cpp property.cpp table.cpp function.cpp fcs.cpp fcs_load.cpp
    atmosphere.cpp earth.cpp eom.cpp propulsion.cpp ground.cpp
    aircraft_load.cpp aircraft_step.cpp trim.cpp flight.cpp
  DEPS aerie_base pugixml::pugixml nlohmann_json::nlohmann_json)

# XML, properties, tables, functions and flight control
aerie_add_test(aerie_fdm_fcs_tests
  SOURCES test/xml_test.cpp test/property_test.cpp test/table_test.cpp test/function_test.cpp
    test/fcs_test.cpp
  DEPS aerie_fdm PREFIX fdm)
# physics, the aircraft, and the replay of the real-JSBSim reference flights
aerie_add_test(aerie_fdm_physics_tests SOURCES test/physics_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_aircraft_tests SOURCES test/aircraft_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_validation_tests SOURCES test/validation_test.cpp DEPS aerie_fdm PREFIX fdm)

# `aerie fly` and `aerie trim` on bad input: exit code and message (test/expect_exit.sh).
if(AERIE_BUILD_TESTS)
  set(expect sh ${CMAKE_CURRENT_SOURCE_DIR}/test/expect_exit.sh)
  set(aerie_cli $<TARGET_FILE:aerie>)
  set(rascal ${CMAKE_SOURCE_DIR}/aircraft/rascal110)
  set(controls ${CMAKE_CURRENT_SOURCE_DIR}/test/data/jsbsim-rascal/b_controls.csv)
  set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli_test)  # paths go into sh -c strings: quoted there
  file(MAKE_DIRECTORY ${cli_out})
  add_test(NAME fdm.cli.aircraft_dev_zero_is_refused
           COMMAND ${expect} 2 "^/dev/zero: error: cannot read: not a regular file"
                   "'${aerie_cli}' trim --aircraft /dev/zero --vtrue-kts 45 --alt-msl-ft 14000")
  add_test(NAME fdm.cli.init_dev_zero_is_refused
           COMMAND ${expect} 2 "^aerie fly: /dev/zero: cannot read: not a regular file"
                   "'${aerie_cli}' fly --aircraft '${rascal}' --init /dev/zero --controls '${controls}' --out '${cli_out}/x.csv'")
endif()
