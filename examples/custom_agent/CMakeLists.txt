# A plugin for aerie, built against an installed aerie:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/aerie/is/installed
#   cmake --build build
#   aerie run scenario.epp --plugin build/libfollow_agent.so --duration 60
cmake_minimum_required(VERSION 3.25)
project(follow_agent LANGUAGES CXX)

find_package(aerie 0.1 REQUIRED)

# aerie_add_plugin: a MODULE library with aerie's headers; its symbols resolve from the
# aerie executable when it is loaded with --plugin.
aerie_add_plugin(follow_agent SOURCES follow_agent.cpp)
