# Every fuzz_<module>_<name>.cpp here is one libFuzzer target, linked against aerie_<module>
# only. They build in the sanitizer tree (clang, build-asan: cmake --preset asan-ubsan, or its
# alias fuzz). Its seed corpus lives in fuzz/corpus/<module>_<name>/; scripts/run-fuzzers.sh
# runs each for a bounded time. `fuzzers` builds them all.
file(GLOB AERIE_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_custom_target(fuzzers)
foreach(src ${AERIE_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_([a-z]+)_.*$" "\\1" module ${name})
  if(NOT TARGET aerie_${module})
    message(FATAL_ERROR "${src}: no module library aerie_${module} (name fuzz targets fuzz_<module>_<what>.cpp)")
  endif()
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE aerie_options aerie_${module})
  add_dependencies(fuzzers ${name})
endforeach()
