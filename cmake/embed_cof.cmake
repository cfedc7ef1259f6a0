# cmake -DINPUT=<file.COF> -DOUTPUT=<file.cpp> -DSYMBOL=<name> -P embed_cof.cmake
# Writes a .cpp defining `extern const char* const aerie::hil::<SYMBOL>` holding the text of
# INPUT, so the library carries its data and installed binaries need no data path.
file(READ ${INPUT} text)
if(text MATCHES "\\)cof\"")
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )cof\"")
endif()
file(WRITE ${OUTPUT}.tmp "// Generated from ${INPUT} by cmake/embed_cof.cmake: do not edit.\n"
  "namespace aerie::hil {\nextern const char* const ${SYMBOL};\n"
  "const char* const ${SYMBOL} = R\"cof(${text})cof\";\n}  // namespace aerie::hil\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
