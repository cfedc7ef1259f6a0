aerie_add_library(base SOURCES geodesy.cpp spelling.cpp)
aerie_add_test(aerie_base_tests SOURCES test/geodesy_test.cpp test/vec3_test.cpp test/random_test.cpp
               test/spelling_test.cpp
               DEPS aerie_base)
