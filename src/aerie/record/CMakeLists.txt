# Recording and replay: the per-frame messages (CDR with ROS 2 .msg schemas), shared with the
# viewer's stream. On core and flight (the UAV detail record).
set(AERIE_RECORD_SOURCES frame_message.cpp)
# OBJECT, as flight is: the recorder handler registers with the Factory from a static
# initialiser that nothing references.
add_library(aerie_record OBJECT ${AERIE_RECORD_SOURCES})
add_library(aerie::record ALIAS aerie_record)
aerie_module_includes(aerie_record record)
target_link_libraries(aerie_record PUBLIC aerie_base aerie_core aerie_flight PRIVATE aerie_options)

aerie_add_test(aerie_record_tests SOURCES test/frame_message_test.cpp
  DEPS aerie_record aerie_flight PREFIX record)
