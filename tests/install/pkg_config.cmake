# Builds tests/embedding/main.cpp with nothing but the compiler and
# `pkg-config --cflags --libs fuzzc` pointed at the installed PREFIX, runs it
# and requires GOLDEN byte for byte.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${PREFIX}/lib/pkgconfig ${PKG_CONFIG} --cflags --libs fuzzc
                RESULT_VARIABLE status OUTPUT_VARIABLE flags ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs fuzzc failed:\n${err}")
endif()
string(REGEX MATCH "-I([^ ]*)" include "${flags}")
file(REAL_PATH "${CMAKE_MATCH_1}" include)
if(NOT include STREQUAL "${PREFIX}/include")
  message(FATAL_ERROR "pkg-config does not point at the installed headers: ${flags}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags} ${FLAGS}")
execute_process(COMMAND ${CXX} -std=c++20 -O2 ${SOURCE} -o ${WORK}/embedding ${flags}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "compiling with pkg-config's flags failed (${flags}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/embedding ${RULES} ${POINTS} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${GOLDEN} golden)
if(NOT status EQUAL 0 OR NOT out STREQUAL golden)
  file(WRITE ${WORK}/output.csv "${out}")
  message(FATAL_ERROR "the program built through pkg-config failed or differs from ${GOLDEN} (see ${WORK}/output.csv):\n${err}")
endif()
