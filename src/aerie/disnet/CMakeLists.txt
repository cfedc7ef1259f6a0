# DIS on the network: DisNetIO sends the players as Entity State PDUs (and, with issue 9,
# will take remote entities in). On core (the tree and I/O handlers), dis (the codec) and io
# (the transports); the dead-reckoning and PDU-building parts are pure and tested alone.
set(AERIE_DISNET_SOURCES dead_reckoning.cpp entity_state.cpp dis_net_io.cpp)
# An OBJECT library, as flight: DisNetIO registers itself with the Factory from a static
# initialiser that nothing references, which a static archive would drop at link time.
add_library(aerie_disnet OBJECT ${AERIE_DISNET_SOURCES})
add_library(aerie::disnet ALIAS aerie_disnet)
aerie_module_includes(aerie_disnet disnet)
target_link_libraries(aerie_disnet PUBLIC aerie_core aerie_dis aerie_io aerie_base
                      PRIVATE aerie_options)

aerie_add_test(aerie_disnet_tests
  SOURCES test/dead_reckoning_test.cpp test/entity_state_test.cpp test/dis_net_io_test.cpp
  DEPS aerie_disnet PREFIX disnet)

# The independent check: open-dis (interop/) decodes what DisNetIO sends, field by field.
if(AERIE_BUILD_TESTS)
  add_executable(disnet_synthetic_sender test/synthetic_sender.cpp)
  target_link_libraries(disnet_synthetic_sender PRIVATE aerie_disnet aerie_options)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/test/open_dis_check.cjs)
  aerie_node_test(disnet.open_dis.attitudes ${check} synthetic
                  $<TARGET_FILE:disnet_synthetic_sender>)
  aerie_node_test(disnet.open_dis.aerie_run ${check} run $<TARGET_FILE:aerie>
                  ${CMAKE_CURRENT_SOURCE_DIR}/test/dis_players.edl)
endif()
