aerie_add_library(edl SOURCES source.cpp lexer.cpp preprocessor.cpp parser.cpp reader.cpp DEPS aerie_base)
aerie_add_test(aerie_edl_tests
  SOURCES test/source_test.cpp test/reader_test.cpp test/lexer_test.cpp test/preprocessor_test.cpp test/parser_test.cpp test/errors_test.cpp test/conformance_test.cpp
  DEPS aerie_edl)
