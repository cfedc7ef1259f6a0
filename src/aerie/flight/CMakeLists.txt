# The swarm layer: neighbour index, Reynolds flocking, SimAP control laws (pure parts) and
# the UAV player with its systems (on top of core and fdm).
aerie_add_library(flight SOURCES neighbour_index.cpp reynolds.cpp simap_law.cpp swarm_summary.cpp
  DEPS aerie_base nlohmann_json::nlohmann_json)
aerie_add_test(aerie_flight_tests
  SOURCES test/neighbour_index_test.cpp test/reynolds_test.cpp test/swarm_summary_test.cpp
  DEPS aerie_flight)
