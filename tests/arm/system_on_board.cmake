# One of fuzzylite's or Octave's examples on a board: runs ELF on QEMU's BOARD,
# REFERENCE (the same source built for the host), and COMPARE (example_points
# --compare) on the two outputs; then reports the evaluation's code (evaluate_one
# and EVALUATE, the header's function (its names prefixed PREFIX), where it was not inlined: bytes of .text
# and instructions, from NM and OBJDUMP) and their stack frames (SU, from
# -fstack-usage; the C library's calls not counted).
execute_process(COMMAND ${REFERENCE} OUTPUT_FILE ${WORK}.host.txt RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the host reference failed (${status})")
endif()
execute_process(COMMAND ${QEMU} -M ${BOARD} -nographic -semihosting-config enable=on,target=native -kernel ${ELF}
                OUTPUT_VARIABLE got ERROR_VARIABLE got RESULT_VARIABLE status TIMEOUT 300)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "qemu-system-arm -M ${BOARD} failed (${status}):\n${got}")
endif()
file(WRITE ${WORK}.board.txt "${got}")
execute_process(COMMAND ${COMPARE} --compare ${SYSTEM} ${HEADER} ${WORK}.host.txt ${WORK}.board.txt
                OUTPUT_VARIABLE report ERROR_VARIABLE report RESULT_VARIABLE status)
string(STRIP "${report}" report)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${BOARD}: ${report} (${WORK}.board.txt vs ${WORK}.host.txt)")
endif()
execute_process(COMMAND ${NM} -S ${ELF} OUTPUT_VARIABLE symbols)
execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn ${ELF} OUTPUT_VARIABLE asm)
file(READ ${SU} frames)
set(bytes 0)
set(count 0)
set(stack 0)
# EVALUATE where the compiler did not inline it into evaluate_one, and the header's helpers it kept apart.
foreach(function evaluate_one ${EVALUATE} ${PREFIX}_quotient_)
  set(clone "(\\.[a-z]+\\.[0-9]+)*")  # GCC's name for a specialised copy (.isra.0, .constprop.0)
  string(REGEX MATCH "[0-9a-f]+ ([0-9a-f]+) [tT] ${function}${clone}\n" found "${symbols}")
  if(NOT found)
    continue()
  endif()
  math(EXPR bytes "${bytes} + 0x${CMAKE_MATCH_1}")
  string(REGEX MATCH "<${function}${clone}>:\n([^\n]+\n)+" body "${asm}")
  string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+[a-z][^\n]*" instructions "${body}")
  list(FILTER instructions EXCLUDE REGEX "\\.(word|short|byte)|:[ \t]+nop")
  list(LENGTH instructions n)
  math(EXPR count "${count} + ${n}")
  string(REGEX MATCH ":${function}[.a-z0-9]*\t([0-9]+)" frame "${frames}")
  if(frame)
    math(EXPR stack "${stack} + ${CMAKE_MATCH_1}")
  endif()
endforeach()
# The header's constant tables (an output's terms at its samples, a Discrete's points), in flash.
string(REGEX MATCHALL "[0-9a-f]+ [0-9a-f]+ [tTrR] ${PREFIX}_(table[0-9_]+|x[0-9]+|discrete[0-9]+_[xy])\n" tables "${symbols}")
set(table_bytes 0)
foreach(table IN LISTS tables)
  string(REGEX MATCH "^[0-9a-f]+ ([0-9a-f]+)" found "${table}")
  math(EXPR table_bytes "${table_bytes} + 0x${CMAKE_MATCH_1}")
endforeach()
message(STATUS "${BOARD}: ${report}; the evaluation: ${bytes} bytes of .text, ${count} instructions, ${stack} bytes of stack frames, ${table_bytes} bytes of tables")
