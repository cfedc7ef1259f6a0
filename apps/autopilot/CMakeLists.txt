# aerie-autopilot: the stand-in autopilot (standin.hpp), not PX4. Its flight logic is a small
# library so tests drive it without sockets.
add_library(aerie_autopilot_standin STATIC estimator.cpp controller.cpp standin.cpp)
target_include_directories(aerie_autopilot_standin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerie_autopilot_standin PUBLIC aerie_mavlink aerie_base PRIVATE aerie_options)

add_executable(aerie-autopilot main.cpp)
target_include_directories(aerie-autopilot PRIVATE /usr/include)
target_link_libraries(aerie-autopilot PRIVATE aerie_autopilot_standin aerie_io aerie_options)
install(TARGETS aerie-autopilot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

aerie_add_test(aerie_autopilot_tests SOURCES test/estimator_test.cpp test/controller_test.cpp
               test/standin_test.cpp
               DEPS aerie_autopilot_standin PREFIX autopilot)

aerie_node_test(autopilot.e2e.node_peer ${CMAKE_CURRENT_SOURCE_DIR}/test/standin_e2e.cjs
                $<TARGET_FILE:aerie-autopilot>)

if(AERIE_BUILD_TESTS)
  # The real binary on a pseudo-terminal, the test as its simulator.
  aerie_add_test(aerie_autopilot_pty_tests SOURCES test/standin_pty_test.cpp
                 DEPS aerie_mavlink util PREFIX autopilot)
  target_include_directories(aerie_autopilot_pty_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_compile_definitions(aerie_autopilot_pty_tests PRIVATE
                             AERIE_AUTOPILOT_BIN="$<TARGET_FILE:aerie-autopilot>")
  add_dependencies(aerie_autopilot_pty_tests aerie-autopilot)
endif()

if(AERIE_BUILD_BENCHMARKS)
  add_executable(bench_autopilot bench_autopilot.cpp)
  target_link_libraries(bench_autopilot PRIVATE aerie_autopilot_standin benchmark::benchmark
                                                aerie_options)
endif()
