# The aerie executable: main.cpp plus every cmd_*.cpp beside it (each registers one subcommand).
file(GLOB AERIE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(aerie main.cpp ${AERIE_COMMAND_SOURCES})
target_include_directories(aerie PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include)
target_link_libraries(aerie PRIVATE aerie_options)
# Link every module library that exists (apps sit on top of all layers).
foreach(module base io edl fdm mavlink core flight hil dis view)
  if(TARGET aerie_${module})
    target_link_libraries(aerie PRIVATE aerie_${module})
  endif()
endforeach()
# Plugins loaded with --plugin resolve aerie symbols from the executable.
set_target_properties(aerie PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(aerie PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS aerie RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
