# Experiments: the grid of runs, their folders and command lines, and the aggregation of
# their metrics into CSVs. On base only; `aerie experiment` (apps/aerie) runs the processes.
aerie_add_library(experiment SOURCES grid.cpp aggregate.cpp experiment.cpp
  DEPS aerie_base nlohmann_json::nlohmann_json)

aerie_add_test(aerie_experiment_tests SOURCES test/grid_test.cpp test/aggregate_test.cpp
  test/collect_test.cpp DEPS aerie_experiment PREFIX experiment)
