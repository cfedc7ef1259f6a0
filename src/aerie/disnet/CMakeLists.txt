# DIS on the network: DisNetIO sends the players as Entity State PDUs and takes remote
# entities in as networked players (RemotePlayers slots). On core (the tree and I/O
# handlers), dis (the codec), io (the transports) and flight (its UAV tag, so agents see
# remote players as UAVs); the dead-reckoning, PDU-building and receiving parts are pure and
# tested alone.
set(AERIE_DISNET_SOURCES dead_reckoning.cpp entity_state.cpp dis_net_io.cpp remote_entities.cpp
    remote_player.cpp)
# An OBJECT library, as flight: DisNetIO registers itself with the Factory from a static
# initialiser that nothing references, which a static archive would drop at link time.
add_library(aerie_disnet OBJECT ${AERIE_DISNET_SOURCES})
add_library(aerie::disnet ALIAS aerie_disnet)
aerie_module_includes(aerie_disnet disnet)
target_link_libraries(aerie_disnet PUBLIC aerie_core aerie_dis aerie_io aerie_base aerie_flight
                      PRIVATE aerie_options nlohmann_json::nlohmann_json)

aerie_add_test(aerie_disnet_tests
  SOURCES test/dead_reckoning_test.cpp test/entity_state_test.cpp test/dis_net_io_test.cpp
          test/remote_entities_test.cpp test/remote_network_test.cpp
  DEPS aerie_disnet aerie_flight nlohmann_json::nlohmann_json PREFIX disnet)
# On a real swarm: the flight layer flies the UAVs (a test-only dependency).
aerie_add_test(aerie_disnet_swarm_tests SOURCES test/swarm_dis_test.cpp
  DEPS aerie_disnet aerie_flight PREFIX disnet)

# The independent check: open-dis (interop/) decodes what DisNetIO sends, field by field.
if(AERIE_BUILD_TESTS)
  add_executable(disnet_synthetic_sender test/synthetic_sender.cpp)
  target_link_libraries(disnet_synthetic_sender PRIVATE aerie_disnet aerie_options)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/test/open_dis_check.cjs)
  aerie_node_test(disnet.open_dis.attitudes ${check} synthetic
                  $<TARGET_FILE:disnet_synthetic_sender>)
  aerie_node_test(disnet.open_dis.aerie_run ${check} run $<TARGET_FILE:aerie>
                  ${CMAKE_CURRENT_SOURCE_DIR}/test/dis_players.edl)
  # open-dis as another simulator's entity: aerie's Reynolds UAVs flock toward it (two real-
  # time runs of 40 s, with and without it).
  aerie_node_test(disnet.open_dis.peer_entity_is_flocked_toward
                  ${CMAKE_CURRENT_SOURCE_DIR}/test/open_dis_peer.cjs $<TARGET_FILE:aerie>
                  ${CMAKE_CURRENT_SOURCE_DIR}/test/peer.epp 239.255.42.20 3020 40)
  set_tests_properties(disnet.open_dis.peer_entity_is_flocked_toward PROPERTIES LABELS realtime)
endif()

# The command line: a bad address is refused before anything runs, exit code 2.
aerie_expect(disnet.cli.check_refuses_a_bad_output 2
  "bad_output.edl:5:25: error: DIS output 'udp://127.0.0.1:99999': port 99999 out of range \\(1 to 65535\\)"
  $<TARGET_FILE:aerie> check ${CMAKE_CURRENT_SOURCE_DIR}/test/bad_output.edl)
aerie_expect(disnet.cli.run_refuses_a_bad_output 2
  "bad_output.edl:5:25: error: DIS output 'udp://127.0.0.1:99999'"
  $<TARGET_FILE:aerie> run --fast --duration 0.1 ${CMAKE_CURRENT_SOURCE_DIR}/test/bad_output.edl)
aerie_expect(disnet.cli.dis_refuses_a_stream_address 2
  "aerie: --dis: DIS output 'tcpout://127.0.0.1:3000': DIS goes out as UDP datagrams; give udp://HOST:PORT"
  $<TARGET_FILE:aerie> run --fast --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --dis tcpout://127.0.0.1:3000)
aerie_expect(disnet.cli.dis_refuses_a_port_out_of_range 2
  "aerie: --dis: DIS output '127.0.0.1:0': port 0 out of range for udpout"
  $<TARGET_FILE:aerie> run --fast --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --dis 127.0.0.1:0)

# A packed DIS output that can send nothing (loopback down in a namespace of its own): the drops
# are its 20 PDUs, not its 5 datagrams (DisNetIO::pdus_in_last_datagrams).
if(AERIE_BUILD_TESTS)
  add_test(NAME disnet.cli.unsent_datagrams_count_their_pdus_as_drops
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/unreachable.sh $<TARGET_FILE:aerie>
                   ${CMAKE_CURRENT_SOURCE_DIR}/test/packed_unreachable.edl 20 5)
  set_tests_properties(disnet.cli.unsent_datagrams_count_their_pdus_as_drops
                       PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()

# A federation of two aerie processes on loopback multicast, one node killed and restarted
# (real time, 36 s). The issue's 5-minute runs of 32 + 32 UAVs are below.
if(AERIE_BUILD_TESTS)
  # Node 1 killed at 6 s, restarted at 20 s; node 2 runs 36 s.
  add_test(NAME disnet.federation.a_killed_node_times_out_and_comes_back_when_restarted
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/two_nodes.sh $<TARGET_FILE:aerie>
                   ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp 239.255.42.12:3012 36 restart)
  set_tests_properties(disnet.federation.a_killed_node_times_out_and_comes_back_when_restarted
                       PROPERTIES TIMEOUT 150 LABELS realtime)
endif()

# Two nodes of 32 + 32 UAVs for 5 minutes (real time): on loopback multicast, and across two
# network namespaces joined by a veth pair through a relay that delays every datagram 20 ms and
# loses 2 % (skipped with the reason where namespaces cannot be made). The relay is test-only.
# Both are mostly idle waiting for the wall clock: COST makes ctest start them first.
if(AERIE_BUILD_TESTS)
  add_executable(disnet_delay_relay test/delay_relay.cpp)
  target_link_libraries(disnet_delay_relay PRIVATE aerie_options)
  # Both 5-minute federations (loopback multicast, and the namespaces through the relay) run
  # side by side in one test: they mostly wait for the wall clock, and so hold one ctest slot
  # for 5 minutes instead of two. Each one's own output is printed under its heading.
  add_test(NAME disnet.federation.two_nodes_hold_one_swarm_on_loopback_and_across_namespaces
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/both_federations.sh $<TARGET_FILE:aerie>
                   $<TARGET_FILE:disnet_delay_relay> ${CMAKE_SOURCE_DIR}/scenarios/thesis/demo2.epp)
  set_tests_properties(disnet.federation.two_nodes_hold_one_swarm_on_loopback_and_across_namespaces
                       PROPERTIES TIMEOUT 420 LABELS realtime SKIP_RETURN_CODE 77 COST 1000)
endif()

# --node: refused with the reason before anything runs.
aerie_expect(disnet.cli.node_must_be_within_the_federation 2
  "aerie: --node '3/2': K must be 1 to N"
  $<TARGET_FILE:aerie> run --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --node 3/2 --dis udp://239.255.42.30:3030)
aerie_expect(disnet.cli.node_refuses_fast 2
  "aerie: --node: a DIS federation runs in real time only \\(no --fast\\)"
  $<TARGET_FILE:aerie> run --fast --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --node 1/2 --dis udp://239.255.42.30:3030)
aerie_expect(disnet.cli.node_needs_a_dis_net_io 2
  "aerie: --node: needs a DisNetIO \\(--dis ADDR, or the scenario's networks\\)"
  $<TARGET_FILE:aerie> run --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --node 1/2)
aerie_expect(disnet.cli.node_takes_k_slash_n 2
  "aerie: --node 'two': give K/N, e.g. 1/2 \\(node 1 of 2\\)"
  $<TARGET_FILE:aerie> run --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --node two --dis udp://239.255.42.30:3030)
aerie_expect(disnet.cli.dis_input_refuses_a_stream_address 2
  "aerie: --dis-input: DIS input 'tcp://0.0.0.0:3000': DIS comes in as UDP datagrams"
  $<TARGET_FILE:aerie> run --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --dis 127.0.0.1:3999 --dis-input tcp://0.0.0.0:3000)
aerie_expect(disnet.cli.dis_timestamps_are_relative_or_absolute 2
  "--dis-timestamps: abs not in \\{relative,absolute\\}"
  $<TARGET_FILE:aerie> run --duration 0.1 ${CMAKE_SOURCE_DIR}/scenarios/demo/simple.edl
  --dis 127.0.0.1:3999 --dis-timestamps abs)
