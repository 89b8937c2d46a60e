# Runs ELF on QEMU's BOARD with semihosting and requires its output to equal
# REFERENCE's (the same source built for the host) byte for byte.
execute_process(COMMAND ${REFERENCE} OUTPUT_VARIABLE expected RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the host reference failed (${status})")
endif()
execute_process(COMMAND ${QEMU} -M ${BOARD} -nographic -semihosting-config enable=on,target=native -kernel ${ELF}
                OUTPUT_VARIABLE got ERROR_VARIABLE got RESULT_VARIABLE status TIMEOUT 300)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "qemu-system-arm -M ${BOARD} failed (${status}):\n${got}")
endif()
string(REGEX MATCHALL "\n" lines "${expected}")
list(LENGTH lines count)
if(NOT got STREQUAL expected)
  file(WRITE ${ELF}.board.txt "${got}")
  file(WRITE ${ELF}.host.txt "${expected}")
  message(FATAL_ERROR "the board's outputs differ from the host's: ${ELF}.board.txt vs ${ELF}.host.txt")
endif()
message(STATUS "${BOARD}: ${count} points, every output bit for bit the host's")
