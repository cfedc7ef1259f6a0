# IEEE 1278.1 DIS: the PDU codec and the geometry it needs; no networking (that comes with
# DisNetIO). Depends on base only.
aerie_add_library(dis SOURCES pdu.cpp orientation.cpp DEPS aerie_base)

aerie_add_test(aerie_dis_tests SOURCES test/pdu_test.cpp test/orientation_test.cpp
               DEPS aerie_dis PREFIX dis)
