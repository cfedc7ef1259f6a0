aerie_add_library(core SOURCES
  component.cpp factory.cpp slot.cpp player.cpp simulation.cpp station.cpp system.cpp io_handler.cpp
  output_file.cpp output_handlers.cpp
  scheduler.cpp worker_pool.cpp clock.cpp frame_stats.cpp phase_timer.cpp scenario.cpp describe.cpp
  plugin.cpp
  DEPS aerie_edl aerie_base Threads::Threads nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

aerie_add_test(aerie_core_tests SOURCES
  test/component_test.cpp test/factory_test.cpp test/scheduler_test.cpp test/pacing_test.cpp
  test/frame_stats_test.cpp test/describe_test.cpp test/generator_test.cpp test/io_handler_test.cpp
  DEPS aerie_core)

# docs/reference/types.md is generated from the factory of the full `aerie` program; this test
# fails (and says how to regenerate) when the committed file differs from the output.
if(AERIE_BUILD_TESTS)
  add_test(NAME core.types_reference_is_current
           COMMAND $<TARGET_FILE:aerie> doc types --check ${CMAKE_SOURCE_DIR}/docs/reference/types.md)
endif()

# --plugin: a plugin library registers a type; without it the same scenario is rejected.
if(AERIE_BUILD_TESTS)
  add_library(aerie_core_test_plugin MODULE test/test_plugin.cpp)
  target_include_directories(aerie_core_test_plugin PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(aerie_core_test_plugin PRIVATE aerie_options)
  add_dependencies(aerie_core_tests aerie_core_test_plugin)
  set(plugin_scenario ${CMAKE_CURRENT_SOURCE_DIR}/test/plugin_scenario.edl)
  add_test(NAME core.plugin_registers_types
           COMMAND $<TARGET_FILE:aerie> dump --plugin $<TARGET_FILE:aerie_core_test_plugin>
                   ${plugin_scenario})
  set_tests_properties(core.plugin_registers_types PROPERTIES
                       PASS_REGULAR_EXPRESSION "b1: PluginBeacon.*blinkRate = 2 Hz")
  add_test(NAME core.unknown_type_without_plugin COMMAND $<TARGET_FILE:aerie> check ${plugin_scenario})
  set_tests_properties(core.unknown_type_without_plugin PROPERTIES
                       PASS_REGULAR_EXPRESSION "plugin_scenario.edl:4:9: error: unknown type 'PluginBeacon'")
  add_test(NAME core.bad_plugin_path_is_an_error
           COMMAND $<TARGET_FILE:aerie> check --plugin ${CMAKE_CURRENT_BINARY_DIR}/no-such-plugin.so
                   ${plugin_scenario})
  set_tests_properties(core.bad_plugin_path_is_an_error PROPERTIES
                       PASS_REGULAR_EXPRESSION "cannot load plugin .*no-such-plugin.so")

  # Refused plugins: a duplicate type name (both libraries named), another API version, none.
  foreach(kind 1 2 3)
    add_library(aerie_core_test_plugin_bad${kind} MODULE test/test_plugin_bad.cpp)
    target_include_directories(aerie_core_test_plugin_bad${kind} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_compile_definitions(aerie_core_test_plugin_bad${kind} PRIVATE AERIE_TEST_PLUGIN_KIND=${kind})
    target_link_libraries(aerie_core_test_plugin_bad${kind} PRIVATE aerie_options)
    add_dependencies(aerie_core_tests aerie_core_test_plugin_bad${kind})
  endforeach()
  aerie_expect(core.plugin_duplicate_type_names_both_libraries 2
    "cannot load plugin .*bad1.so: type 'Player' of /.*libaerie_core_test_plugin_bad1.so is already registered by aerie itself"
    $<TARGET_FILE:aerie> check --plugin $<TARGET_FILE:aerie_core_test_plugin_bad1> ${plugin_scenario})
  aerie_expect(core.plugin_of_another_api_version_is_refused 2
    "built for aerie plugin API 999, this aerie has [0-9]+: rebuild it against this aerie"
    $<TARGET_FILE:aerie> check --plugin $<TARGET_FILE:aerie_core_test_plugin_bad2> ${plugin_scenario})
  aerie_expect(core.plugin_without_an_api_version_is_refused 2
    "not an aerie plugin: it declares no plugin API version"
    $<TARGET_FILE:aerie> check --plugin $<TARGET_FILE:aerie_core_test_plugin_bad3> ${plugin_scenario})
  # --plugin NAME is looked up in AERIE_PLUGIN_PATH.
  aerie_expect(core.plugin_found_in_aerie_plugin_path 0 "b1: PluginBeacon"
    env AERIE_PLUGIN_PATH=/nonexistent:$<TARGET_FILE_DIR:aerie_core_test_plugin>
    $<TARGET_FILE:aerie> dump --plugin aerie_core_test_plugin ${plugin_scenario})
endif()
