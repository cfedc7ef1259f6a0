# aerie_fdm: the flight dynamics engine (JSBSim-format aircraft). Depends only on base, pugixml
# and nlohmann_json (INIT.json of `aerie fly`).
aerie_add_library(fdm
  SOURCES
    text_file.cpp xml.cpp property.cpp table.cpp function.cpp fcs.cpp fcs_load.cpp
    atmosphere.cpp earth.cpp eom.cpp propulsion.cpp ground.cpp
    aircraft_load.cpp aircraft_step.cpp aircraft_data.cpp trim.cpp flight.cpp
  DEPS aerie_base pugixml::pugixml nlohmann_json::nlohmann_json)
# -O3 for the flight model only (Release): 2.6 % fewer instructions a Rascal step under
# callgrind (docs/fdm.md), the same bits (no FMA on x86-64 baseline, no fast-math). Not for the
# whole tree: there -O3 raises false -Wrestrict/-Wstringop-overflow warnings in io/url.cpp.
# -fno-math-errno: nothing here reads errno after a math function, so a square root need not
# test its argument and call libm to set it (54 instructions fewer a Rascal step); every result
# is the same (sqrtsd either way, the same libm calls with the same arguments).
target_compile_options(aerie_fdm PRIVATE $<$<CONFIG:Release>:-O3> -fno-math-errno)

# XML, properties, tables, functions and flight control
aerie_add_test(aerie_fdm_fcs_tests
  SOURCES test/xml_test.cpp test/property_test.cpp test/table_test.cpp test/function_test.cpp
    test/fcs_test.cpp
  DEPS aerie_fdm PREFIX fdm)
# physics, the aircraft, and the replay of the real-JSBSim reference flights
aerie_add_test(aerie_fdm_physics_tests SOURCES test/physics_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_aircraft_tests SOURCES test/aircraft_test.cpp test/bit_exact_test.cpp
    test/vehicle_data_test.cpp
  DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_validation_tests SOURCES test/validation_test.cpp DEPS aerie_fdm PREFIX fdm)

# `aerie fly` and `aerie trim` on bad input: exit code and message (aerie_expect). Commands
# run through sh -c (so that a test may redirect), with their paths quoted there.
if(AERIE_BUILD_TESTS)
  function(fdm_cli_test name code regex command)
    aerie_expect(fdm.cli.${name} ${code} "${regex}" sh -c "${command}")
  endfunction()
  set(aerie_cli "'$<TARGET_FILE:aerie>'")
  set(rascal "'${CMAKE_SOURCE_DIR}/aircraft/rascal110'")
  set(data ${CMAKE_CURRENT_SOURCE_DIR}/test/data)
  set(controls "'${data}/jsbsim-rascal/b_controls.csv'")
  set(trim_init "'${data}/trim_45kt_14000ft.json'")
  set(scratch "'${CMAKE_CURRENT_BINARY_DIR}/cli_test.csv'")
  # Input files must be regular files under the size limit.
  fdm_cli_test(aircraft_dev_zero_is_refused 2 "/dev/zero: error: cannot read: not a regular file"
               "${aerie_cli} trim --aircraft /dev/zero --vtrue-kts 45 --alt-msl-ft 14000")
  fdm_cli_test(init_dev_zero_is_refused 2 "aerie fly: /dev/zero: cannot read: not a regular file"
               "${aerie_cli} fly --aircraft ${rascal} --init /dev/zero --controls ${controls} --out ${scratch}")
  # A write that fails is an error with the reason, exit code 1.
  fdm_cli_test(fly_out_to_a_full_disk_is_an_error 1
               "aerie fly: /dev/full: cannot write: No space left on device"
               "${aerie_cli} fly --aircraft ${rascal} --init ${trim_init} --controls ${controls} --out /dev/full")
  fdm_cli_test(trim_to_a_full_stdout_is_an_error 1
               "aerie trim: stdout: cannot write: No space left on device"
               "${aerie_cli} trim --aircraft ${rascal} --vtrue-kts 45 --alt-msl-ft 14000 > /dev/full")
endif()
