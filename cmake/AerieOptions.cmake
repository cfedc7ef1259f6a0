# Shared compile settings: every aerie target links aerie_options.
add_library(aerie_options INTERFACE)
add_library(aerie::options ALIAS aerie_options)
target_compile_options(aerie_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough)
if(AERIE_WERROR)
  target_compile_options(aerie_options INTERFACE -Werror)
endif()
if(AERIE_BUILD_FUZZERS)
  # libFuzzer's coverage instrumentation in the libraries (where libFuzzer steers), not in the
  # executables: tests and apps link the sanitizer runtime's no-op coverage callbacks, so one tree
  # serves both the sanitizer tests and the fuzzers (the asan-ubsan preset); each fuzz target
  # adds -fsanitize=fuzzer itself (fuzz/CMakeLists.txt).
  target_compile_options(aerie_options INTERFACE
    $<$<NOT:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>>:-fsanitize=fuzzer-no-link>)
  if(NOT AERIE_SANITIZE)
    target_compile_options(aerie_options INTERFACE -fsanitize=address,undefined)
  endif()
endif()
if(AERIE_SANITIZE)
  target_compile_options(aerie_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(aerie_options INTERFACE -fsanitize=address,undefined)
endif()

# Module boundaries, enforced by the compiler: a module's target sees only its own headers
# and those of the modules it links (its DEPS). Each module gets an include root of its own,
# build/modules/<name>/, holding one link aerie/<name> -> src/aerie/<name>; the roots of its
# DEPS come with them (PUBLIC), so `#include "aerie/core/..."` in fdm, or of flight in core,
# is "No such file or directory" (the tests boundary.* show it).
function(aerie_module_includes target name)
  set(root ${CMAKE_BINARY_DIR}/modules/${name})
  file(MAKE_DIRECTORY ${root}/aerie)
  if(NOT EXISTS ${root}/aerie/${name})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/aerie/${name} ${root}/aerie/${name} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

# aerie_add_library(name SOURCES ... DEPS ...): a module library (see aerie_module_includes).
function(aerie_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(aerie_${name} ${ARG_SOURCES})
  add_library(aerie::${name} ALIAS aerie_${name})
  aerie_module_includes(aerie_${name} ${name})
  target_link_libraries(aerie_${name} PUBLIC ${ARG_DEPS} PRIVATE aerie_options)
endfunction()

# aerie_boundary_test(FROM TO CODE): a ctest entry compiling `#include "aerie/TO/<header>"`
# with the include paths of module FROM; it must fail (CODE 1) when FROM may not use TO, and
# compile (CODE 0) when it may, so the failing probes cannot fail for another reason.
function(aerie_boundary_test from to header code)
  if(NOT AERIE_BUILD_TESTS)
    return()
  endif()
  set(src ${CMAKE_BINARY_DIR}/boundary/${from}_uses_${to}.cpp)
  file(WRITE ${src} "#include \"aerie/${to}/${header}\"\nint main() { return 0; }\n")
  set(target aerie_boundary_${from}_uses_${to})
  add_executable(${target} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${target} PRIVATE aerie_${from})
  if(code EQUAL 0)
    set(pattern "Linking|no work to do")
  else()
    # gcc's words, then clang's (the sanitizer tree).
    set(pattern "aerie/${to}/${header}(: No such file or directory|' file not found)")
  endif()
  aerie_expect(boundary.${from}_uses_${to} ${code} "${pattern}"
    ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${target})
  # One build tool at a time in a build folder.
  set_tests_properties(boundary.${from}_uses_${to} PROPERTIES RESOURCE_LOCK aerie_build_dir)
endfunction()

# aerie_add_test(name SOURCES ... DEPS ... [PREFIX p]): one GoogleTest binary, each test its own
# ctest entry, named p.Suite.Test when PREFIX is given (`ctest -R fdm` then selects a module).
function(aerie_add_test name)
  if(NOT AERIE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main aerie_options)
  target_compile_definitions(${name} PRIVATE
    AERIE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AERIE_SHARED_DIR="${AERIE_SHARED_DIR}")
  set(prefix "")
  if(ARG_PREFIX)
    set(prefix "${ARG_PREFIX}.")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${prefix}")
endfunction()

# aerie_expect(NAME CODE PATTERN COMMAND...): a ctest entry that passes when COMMAND's output
# matches PATTERN (a CMake regex, `.` matching newlines too) and it exits with CODE:
# cmake/exit_code.sh prints "exit code N" after the output, and both are matched at once.
function(aerie_expect name code pattern)
  if(NOT AERIE_BUILD_TESTS)
    return()
  endif()
  add_test(NAME ${name} COMMAND sh ${CMAKE_SOURCE_DIR}/cmake/exit_code.sh ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${pattern}.*exit code ${code}\n" TIMEOUT 300)
endfunction()

# aerie_node_test(NAME SCRIPT [ARGS...]): a ctest entry that runs a Node.js script against the
# test-only npm packages of interop/ (installed by scripts/install-deps.sh from the committed
# lock file). The script exits non-zero on any failed check; a missing package is a failure,
# never a skip. NODE_PATH serves require() only: write the scripts as CommonJS (.cjs), or use
# createRequire in an ES module. ARGS may name built programs with generator expressions ($<TARGET_FILE:x>).
find_program(AERIE_NODE node)
function(aerie_node_test name script)
  if(NOT AERIE_BUILD_TESTS)
    return()
  endif()
  if(NOT AERIE_NODE)
    message(FATAL_ERROR "aerie_node_test(${name}): node not found (scripts/install-deps.sh installs it)")
  endif()
  add_test(NAME ${name} COMMAND ${AERIE_NODE} ${script} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "NODE_PATH=${CMAKE_SOURCE_DIR}/interop/node_modules;AERIE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    TIMEOUT 300)
endfunction()
