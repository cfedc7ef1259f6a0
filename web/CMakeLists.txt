# The web viewer (TypeScript + three.js, built with vite into web/dist, which the aerie binary
# serves). `npm ci` is scripts/install-deps.sh's job (from the committed package-lock.json);
# the build runs again only when a source of the app changed, so a rebuild is free otherwise.
option(AERIE_BUILD_WEB "Build the web viewer (needs npm and web/node_modules)" ON)
if(NOT AERIE_BUILD_WEB)
  return()
endif()
find_program(AERIE_NPM npm REQUIRED)
set(web ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT EXISTS ${web}/node_modules/vite/package.json)
  message(FATAL_ERROR "web/node_modules is missing: run scripts/install-deps.sh (or configure "
                      "with -DAERIE_BUILD_WEB=OFF to build without the viewer's app)")
endif()
file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS ${web}/src/*)
add_custom_command(
  OUTPUT ${web}/dist/index.html
  COMMAND ${AERIE_NPM} run --silent build -- --logLevel warn
  WORKING_DIRECTORY ${web}
  DEPENDS ${web_sources} ${web}/index.html ${web}/package.json ${web}/package-lock.json
          ${web}/tsconfig.json ${web}/vite.config.ts
  COMMENT "Building the web viewer (web/dist)"
  VERBATIM)
add_custom_target(aerie_web ALL DEPENDS ${web}/dist/index.html)
install(DIRECTORY ${web}/dist/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aerie/web OPTIONAL)

# The end-to-end test in a real browser (Debian's chromium, playwright-core from web/).
if(AERIE_BUILD_TESTS)
  find_program(AERIE_NODE_FOR_WEB node REQUIRED)
  add_test(NAME view.e2e.browser
           COMMAND ${AERIE_NODE_FOR_WEB} ${web}/test/e2e.mjs $<TARGET_FILE:aerie>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # One browser at a time: two software-WebGL chromiums on 2 cores slow each page enough to
  # fail the replay's 4x check (2.92x seen in CI when they overlapped).
  set_tests_properties(view.e2e.browser PROPERTIES TIMEOUT 300 LABELS realtime
                       RESOURCE_LOCK chromium
                       PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  # A recording in the viewer needs `aerie replay` (the record module's command).
  if(EXISTS ${CMAKE_SOURCE_DIR}/apps/aerie/cmd_replay.cpp)
    add_test(NAME view.e2e.replay
             COMMAND ${AERIE_NODE_FOR_WEB} ${web}/test/e2e-replay.mjs $<TARGET_FILE:aerie>
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(view.e2e.replay PROPERTIES TIMEOUT 300 LABELS realtime
                         RESOURCE_LOCK chromium
                         PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  endif()
endif()
