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

# Scenario errors at their file:line:col, found by `check` (exit 2), and the thesis demos.
block()
  set(bad ${CMAKE_CURRENT_SOURCE_DIR}/test/bad)
  aerie_expect(hil.check_refuses_bad_link_urls 2
    "bad_link_url.edl:3:18: error: PixhawkAP: link \"tcpin://127.0.0.1\": missing port.*bad_link_url.edl:3:18: error: PixhawkAP: commandLink \"udpin://0.0.0.0:99999\": port 99999 out of range.*bad_link_url.edl:5:18: error: PixhawkAP: give the autopilot's `link`"
    $<TARGET_FILE:aerie> check ${bad}/bad_link_url.edl)
  aerie_expect(hil.check_refuses_a_link_two_uavs_share 2
    "shared_link.edl:5:18: error: PixhawkAP: link udpin://127.0.0.1:34590 is already used by p1"
    $<TARGET_FILE:aerie> check ${bad}/shared_link.edl)
  aerie_expect(hil.check_demo3 0 "demo3.epp: OK \\(4 players\\)"
    $<TARGET_FILE:aerie> check ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo3.epp)
  aerie_expect(hil.check_demo4 0 "demo4.epp: OK \\(71 players\\)"
    $<TARGET_FILE:aerie> check -D HIL_COUNT=64 -D SWARM_SIZE=4 ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo4.epp)
  # Without an autopilot the UAV stays on the internal SimAP and the run reports its link.
  aerie_expect(hil.demo3_runs_held_without_an_autopilot 0
    "p1: PixhawkAP tcpin://127.0.0.1:34591: holding, link waiting, 750 sensor messages, 30 GPS, 0 answers.*UAVs lost: 0"
    $<TARGET_FILE:aerie> run --fast --duration 3 -D LOCKSTEP=false
    -D HIL_LINK="tcpin://127.0.0.1:34591" -D HIL_COMMAND_LINK="udpin://127.0.0.1:34592"
    ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo3.epp)
  # --summary carries the same counters, in its "hil" section.
  set(summary ${CMAKE_CURRENT_BINARY_DIR}/demo3_summary.json)
  aerie_expect(hil.summary_has_a_hil_section 0
    "\"hil\": \\[.*\"commandLink\": \"udpin://127.0.0.1:34594\",.*\"gpsMessages\": 20,.*\"sensorMessages\": 500,.*\"uav\": \"p1\""
    sh -c "$<TARGET_FILE:aerie> run --fast --duration 2 --quiet -D LOCKSTEP=false -D HIL_LINK='\"tcpin://127.0.0.1:34593\"' -D HIL_COMMAND_LINK='\"udpin://127.0.0.1:34594\"' ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo3.epp --summary ${summary} && cat ${summary}")
endblock()
