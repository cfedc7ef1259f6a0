cmake_minimum_required(VERSION 3.25)
project(aerie VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AERIE_WERROR "Treat warnings as errors" ON)
option(AERIE_BUILD_TESTS "Build unit tests" ON)
option(AERIE_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(AERIE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(AERIE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/AerieOptions.cmake)
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
# Header-only parts of Boost (Asio, System) for the transports in src/aerie/io.
find_package(Boost 1.74 REQUIRED)
if(AERIE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(AERIE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Where tests find the shared reference data (CI always has it beside the clone).
set(AERIE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Read-only shared reference folder")

# Modules, bottom layer first; each folder is one library and dependencies only point down.
foreach(module base io edl fdm mavlink core flight record hil dis disnet view experiment)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/aerie/${module}/CMakeLists.txt)
    add_subdirectory(src/aerie/${module})
  endif()
endforeach()
add_subdirectory(apps/aerie)
add_subdirectory(apps/autopilot)
add_subdirectory(web)

# The module boundaries hold: each probe compiles one include with one module's paths.
aerie_boundary_test(fdm core component.hpp 1)
aerie_boundary_test(fdm flight uav.hpp 1)
aerie_boundary_test(core flight uav.hpp 1)
aerie_boundary_test(core fdm aircraft.hpp 1)
aerie_boundary_test(edl core component.hpp 1)
aerie_boundary_test(base edl source.hpp 1)
aerie_boundary_test(fdm base vec3.hpp 0)
aerie_boundary_test(flight core component.hpp 0)
if(EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt AND AERIE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt AND AERIE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Install: the aerie executable (apps/aerie), the headers, the data (aircraft, scenarios,
# tools) and a CMake package so plugins build with find_package(aerie) (examples/custom_agent).
# io's channel headers are its internals (they include Boost.Asio); no public header needs them.
install(DIRECTORY src/aerie DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "test" EXCLUDE
        PATTERN "channel.hpp" EXCLUDE PATTERN "stream_channel.hpp" EXCLUDE)
install(DIRECTORY aircraft scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/aerie)
install(PROGRAMS tools/plot_frames.py tools/plot_run.py tools/plot_experiment.py DESTINATION ${CMAKE_INSTALL_DATADIR}/aerie/tools)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/aerieConfig.cmake.in
  ${CMAKE_BINARY_DIR}/aerieConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerie
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/aerieConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/aerieConfig.cmake ${CMAKE_BINARY_DIR}/aerieConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerie)
