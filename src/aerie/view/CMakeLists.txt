# The viewer's server: HTTP for the web app's files and a WebSocket stream of frame messages
# (Boost.Beast, header-only, on a thread of its own), and the I/O handler of `aerie run --view`.
aerie_add_library(view SOURCES
  static_files.cpp protocol.cpp server.cpp messages.cpp playback.cpp recording.cpp replay_view.cpp view_handler.cpp web_root.cpp
  DEPS aerie_core aerie_flight aerie_record Threads::Threads)
target_link_libraries(aerie_view PRIVATE Boost::headers nlohmann_json::nlohmann_json)
target_compile_definitions(aerie_view PRIVATE AERIE_WEB_DIST_DIR="${CMAKE_SOURCE_DIR}/web/dist")

aerie_add_test(aerie_view_tests SOURCES
  test/static_files_test.cpp test/protocol_test.cpp test/server_test.cpp test/playback_test.cpp test/replay_view_test.cpp
  DEPS aerie_view Boost::headers PREFIX view)
