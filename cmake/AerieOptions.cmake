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
  # Module libraries get coverage instrumentation so libFuzzer can steer into them.
  target_compile_options(aerie_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
endif()
if(AERIE_SANITIZE)
  target_compile_options(aerie_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(aerie_options INTERFACE -fsanitize=address,undefined)
endif()

# aerie_add_library(name SOURCES ... DEPS ...): a module library rooted at src/ for includes.
function(aerie_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(aerie_${name} ${ARG_SOURCES})
  add_library(aerie::${name} ALIAS aerie_${name})
  target_include_directories(aerie_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(aerie_${name} PUBLIC ${ARG_DEPS} PRIVATE aerie_options)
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
