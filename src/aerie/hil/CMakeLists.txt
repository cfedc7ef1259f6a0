# Hardware in the loop: the magnetic model, sensor synthesis from the vehicle state, and
# PixhawkAP (a SwarmAutopilot speaking MAVLink to a real or stand-in autopilot).
set(wmm_cpp ${CMAKE_CURRENT_BINARY_DIR}/wmm2025_cof.cpp)
add_custom_command(OUTPUT ${wmm_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/WMM2025.COF
          -DOUTPUT=${wmm_cpp} -DSYMBOL=kWmm2025Cof -P ${CMAKE_SOURCE_DIR}/cmake/embed_cof.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/WMM2025.COF ${CMAKE_SOURCE_DIR}/cmake/embed_cof.cmake
  COMMENT "Embedding WMM2025.COF")

# OBJECT, as flight is: PixhawkAP registers with the Factory from a static initialiser. An
# OBJECT library does not carry the objects of the OBJECT libraries it links (flight): a
# target using hil links aerie_flight too.
add_library(aerie_hil OBJECT magnetic_model.cpp sensors.cpp mavlink_link.cpp hil_service.cpp
  pixhawk_ap.cpp ${wmm_cpp})
add_library(aerie::hil ALIAS aerie_hil)
aerie_module_includes(aerie_hil hil)
target_link_libraries(aerie_hil PUBLIC aerie_base aerie_fdm aerie_io aerie_mavlink aerie_core aerie_flight
  PRIVATE aerie_options)

aerie_add_test(aerie_hil_tests SOURCES test/magnetic_model_test.cpp test/sensors_test.cpp
  test/pixhawk_ap_test.cpp
  DEPS aerie_hil aerie_flight PREFIX hil)
