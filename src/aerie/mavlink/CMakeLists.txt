# MAVLink v1/v2 codec for the common messages aerie speaks; no links (those are io
# transports), no simulation. Depends on base only.
aerie_add_library(mavlink SOURCES codec.cpp known_messages.cpp DEPS aerie_base)

aerie_add_test(aerie_mavlink_tests SOURCES test/codec_test.cpp
               DEPS aerie_mavlink nlohmann_json::nlohmann_json PREFIX mavlink)

if(AERIE_BUILD_TESTS)
  # Test-only: the codec's table as JSON, compared with mavlink-mappings.
  add_executable(mavlink_describe test/mavlink_describe.cpp)
  target_link_libraries(mavlink_describe PRIVATE aerie_mavlink nlohmann_json::nlohmann_json aerie_options)
  aerie_node_test(mavlink.interop.mappings ${CMAKE_CURRENT_SOURCE_DIR}/test/check_mappings.cjs
                  $<TARGET_FILE:mavlink_describe>)
endif()

if(AERIE_BUILD_TESTS)
  # Test-only: both directions of the round trip with node-mavlink.
  add_executable(mavlink_roundtrip test/mavlink_roundtrip.cpp)
  target_link_libraries(mavlink_roundtrip PRIVATE aerie_mavlink nlohmann_json::nlohmann_json aerie_options)
  aerie_node_test(mavlink.interop.roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/test/roundtrip.cjs
                  $<TARGET_FILE:mavlink_roundtrip> $<TARGET_FILE:mavlink_describe>)
endif()
