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
  lockstep_stage.cpp pixhawk_ap.cpp ${wmm_cpp})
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

# End to end with the stand-in autopilot (apps/autopilot), as separate processes on real
# sockets: demo 3's swarming UAV flown by aerie-autopilot to the dynamic waypoints of its
# Reynolds agent with each waypoint method (TCP sensor link, UDP command link), and over UDP
# alone, and over a socat pair of pseudo-terminals (a serial cable, test/e2e_pty.sh); in
# lockstep over one link the same run twice gives the same trajectory; the autopilot killed mid-flight
# and restarted: failsafe, the run goes on, the autopilot takes over again. Ports 35582-35589:
# demo 4's lockstep test.
if(AERIE_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/apps/autopilot/CMakeLists.txt)
  set(e2e sh ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_standin.sh $<TARGET_FILE:aerie>
      $<TARGET_FILE:aerie-autopilot>)
  set(demo3 ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo3.epp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/e2e)
  # Followed: flying at the end, one handover, course within 45 degrees of the waypoint on
  # average (it is a carrot ahead of the UAV, so never reached).
  set(followed "flying, link connected.*\"handovers\": 1,.*\"meanBearingErrorDeg\": ([0-9]|[1-3][0-9]|4[0-4])[.,]")
  set(port 35570)
  foreach(method reposition mission offboard)
    math(EXPR cmd_port "${port} + 100")
    set(acked "\"waypointsAcknowledged\": [1-9]")
    if(method STREQUAL offboard)
      set(acked "\"waypointsSent\": [1-9]")
    endif()
    aerie_expect(hil.e2e_standin_${method} 0 "${followed}.*${acked}"
      ${e2e} ${out}_${method}
      "--link tcpout://127.0.0.1:${port} --command-link udpout://127.0.0.1:${cmd_port}"
      --fast --duration 60 -D WAYPOINT_METHOD=${method}
      -D HIL_LINK="tcpin://127.0.0.1:${port}" -D HIL_COMMAND_LINK="udpin://127.0.0.1:${cmd_port}"
      ${demo3})
    math(EXPR port "${port} + 1")
  endforeach()
  # Both links over UDP (aerie sends the sensors: udpout to the autopilot's udpin).
  aerie_expect(hil.e2e_standin_udp 0
    "flying, link connected.*\"handovers\": 1,.*\"link\": \"udpout://127.0.0.1:35590\",.*\"meanBearingErrorDeg\": ([0-9]|[1-3][0-9]|4[0-4])[.,]"
    ${e2e} ${out}_udp "--link udpin://127.0.0.1:35590 --command-link udpout://127.0.0.1:35690"
    --fast --duration 60 -D HIL_LINK="udpout://127.0.0.1:35590"
    -D HIL_COMMAND_LINK="udpin://127.0.0.1:35690" ${demo3})
  aerie_expect(hil.e2e_standin_lockstep_repeats 0 "flying.*flying.*same trajectory"
    sh ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_lockstep_twice.sh $<TARGET_FILE:aerie>
    $<TARGET_FILE:aerie-autopilot> ${out}_lockstep 35580 ${demo3})
  # Over a serial cable: a socat pair of pseudo-terminals (test/e2e_pty.sh), everything on the
  # one link as over USB; each waypoint method, and lockstep twice, alone and with 4 UAVs.
  set(pty bash ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_pty.sh)
  foreach(method reposition mission offboard)
    set(acked "\"waypointsAcknowledged\": [1-9]")
    if(method STREQUAL offboard)
      set(acked "\"waypointsSent\": [1-9]")
    endif()
    aerie_expect(hil.e2e_standin_serial_${method} 0
      "flying, link connected.*\"handovers\": 1,.*\"link\": \"serial://[^\"]*/sim0:921600\",.*\"meanBearingErrorDeg\": ([0-9]|[1-3][0-9]|4[0-4])[.,].*${acked}"
      ${pty} 1 ${e2e} ${out}_serial_${method}
      "--link serial://@PTY@/ap0:921600 --command-link link"
      --fast --duration 60 -D WAYPOINT_METHOD=${method}
      -D HIL_LINK="serial://@PTY@/sim0:921600" -D HIL_COMMAND_LINK="" ${demo3})
  endforeach()
  aerie_expect(hil.e2e_standin_serial_lockstep_repeats 0 "flying.*flying.*same trajectory"
    env PTY_PAIRS=1 AP_LINK=serial://@PTY@/ap0:921600 SIM_LINK=serial://@PTY@/sim0:921600
    sh ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_lockstep_twice.sh $<TARGET_FILE:aerie>
    $<TARGET_FILE:aerie-autopilot> ${out}_serial_lockstep 0 ${demo3})
  aerie_expect(hil.e2e_standin_serial_lockstep_repeats_4_uavs 0
    "uav203: PixhawkAP serial.*flying.*same trajectory"
    env PTY_PAIRS=4 INSTANCES=4 DURATION=30 AP_LINK=serial://@PTY@/ap0:921600
    SIM_LINK=serial://@PTY@/sim0:921600
    sh ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_lockstep_twice.sh $<TARGET_FILE:aerie>
    $<TARGET_FILE:aerie-autopilot> ${out}_serial_lockstep4 0
    ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo4.epp -D HIL_COUNT=4)
  # Demo 4's eight HIL UAVs, stepped together by the LockstepStage: the same run twice.
  aerie_expect(hil.e2e_standin_lockstep_repeats_8_uavs 0
    "uav207: PixhawkAP.*flying.*same trajectory"
    env INSTANCES=8 DURATION=30 sh ${CMAKE_CURRENT_SOURCE_DIR}/test/e2e_lockstep_twice.sh
    $<TARGET_FILE:aerie> $<TARGET_FILE:aerie-autopilot> ${out}_lockstep8 35582
    ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo4.epp -D HIL_COUNT=8)
  aerie_expect(hil.e2e_standin_killed_and_restarted 0
    "link lost.*failsafe loiter.*link back.*flying, link connected.*1 link losses, 1 recoveries.*UAVs lost: 0.*\"hil_link_losses\": ?1(\\.0)?[,}\n ].*\"hil_recoveries\": ?1(\\.0)?[,}\n ].*\"hil_uavs\": ?1(\\.0)?[,}\n ]"
    env KILL_AFTER=5 RESTART_AFTER=1 METRICS=1 ${e2e} ${out}_killed
    "--link tcpout://127.0.0.1:35581 --command-link udpout://127.0.0.1:35681"
    --duration 14 -D HIL_LINK="tcpin://127.0.0.1:35581" -D HIL_COMMAND_LINK="udpin://127.0.0.1:35681"
    ${demo3})
  set_tests_properties(hil.e2e_standin_killed_and_restarted PROPERTIES TIMEOUT 120)
endif()
