# aerie_fdm: the flight dynamics engine (JSBSim-format aircraft). Depends only on base + pugixml.
aerie_add_library(fdm
  SOURCES
    xml.cpp property.cpp table.cpp function.cpp fcs.cpp fcs_load.cpp
    atmosphere.cpp earth.cpp eom.cpp propulsion.cpp ground.cpp
    aircraft_load.cpp aircraft_step.cpp trim.cpp flight.cpp
  DEPS aerie_base pugixml::pugixml)

# XML, properties, tables, functions and flight control
aerie_add_test(aerie_fdm_fcs_tests
  SOURCES test/xml_test.cpp test/property_test.cpp test/table_test.cpp test/function_test.cpp
    test/fcs_test.cpp
  DEPS aerie_fdm PREFIX fdm)
# physics, the aircraft, and the replay of the real-JSBSim reference flights
aerie_add_test(aerie_fdm_physics_tests SOURCES test/physics_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_aircraft_tests SOURCES test/aircraft_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_validation_tests SOURCES test/validation_test.cpp DEPS aerie_fdm PREFIX fdm)
