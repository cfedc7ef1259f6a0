aerie_add_library(core SOURCES
  component.cpp factory.cpp player.cpp simulation.cpp station.cpp system.cpp
  scheduler.cpp worker_pool.cpp clock.cpp frame_stats.cpp scenario.cpp describe.cpp plugin.cpp
  DEPS aerie_edl aerie_base Threads::Threads nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

aerie_add_test(aerie_core_tests SOURCES
  test/component_test.cpp test/factory_test.cpp test/scheduler_test.cpp test/pacing_test.cpp
  test/frame_stats_test.cpp test/describe_test.cpp
  DEPS aerie_core)

# docs/reference/types.md is generated from the factory of the full `aerie` program; this test
# fails (and says how to regenerate) when the committed file differs from the output.
if(AERIE_BUILD_TESTS)
  add_test(NAME core.types_reference_is_current
           COMMAND $<TARGET_FILE:aerie> doc types --check ${CMAKE_SOURCE_DIR}/docs/reference/types.md)
endif()
