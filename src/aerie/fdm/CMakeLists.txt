# aerie_fdm: the flight dynamics engine (JSBSim-format aircraft). Depends only on base + pugixml.
# fdm-fcs: xml, property, function, fcs. fdm-core: append your sources on your own lines below.
set(AERIE_FDM_SOURCES
  xml.cpp
  property.cpp
  table.cpp
  function.cpp
  fcs.cpp
)
aerie_add_library(fdm SOURCES ${AERIE_FDM_SOURCES} DEPS aerie_base pugixml::pugixml)

# fdm-fcs tests
aerie_add_test(aerie_fdm_fcs_tests
  SOURCES test/xml_test.cpp test/property_test.cpp test/table_test.cpp test/function_test.cpp
    test/fcs_test.cpp
  DEPS aerie_fdm PREFIX fdm)

# fdm-core: physics, aircraft, trim, flight files
target_sources(aerie_fdm PRIVATE
  atmosphere.cpp earth.cpp eom.cpp propulsion.cpp ground.cpp
  aircraft_load.cpp aircraft_step.cpp trim.cpp flight.cpp)
aerie_add_test(aerie_fdm_physics_tests SOURCES test/physics_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_aircraft_tests SOURCES test/aircraft_test.cpp DEPS aerie_fdm PREFIX fdm)
aerie_add_test(aerie_fdm_validation_tests SOURCES test/validation_test.cpp DEPS aerie_fdm PREFIX fdm)
