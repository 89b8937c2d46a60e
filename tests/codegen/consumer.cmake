# Configures, builds and runs tests/consumer as a separate project (the way a
# user's project would use fuzzc_generate), then compares its output, computed
# with the generated header, to the interpreter's golden map outputs byte for byte.
file(REMOVE_RECURSE ${BINARY_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${BINARY_DIR} -DFUZZC_EXECUTABLE=${FUZZC}
                        -DFUZZC_CMAKE_DIR=${SOURCE_DIR}/cmake -DRULES=${SOURCE_DIR}/rules/segway.fuzzy
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${BINARY_DIR}/consumer ${SOURCE_DIR}/tests/golden/segway_points.csv
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the consumer failed:\n${err}")
endif()
file(READ ${SOURCE_DIR}/tests/golden/segway_map.csv golden)
if(NOT out STREQUAL golden)
  file(WRITE ${BINARY_DIR}/consumer_output.csv "${out}")
  message(FATAL_ERROR "the generated header's outputs differ from the interpreter's (tests/golden/segway_map.csv); "
                      "see ${BINARY_DIR}/consumer_output.csv")
endif()
