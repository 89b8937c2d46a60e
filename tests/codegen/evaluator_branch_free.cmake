# The in-process evaluator's kernels (every operator triple) branch only on the
# program: loop counters and indices. A branch on the data would need the flags
# of a scalar floating-point compare, so none may appear in them.
execute_process(COMMAND objdump -d --no-show-raw-insn -C ${LIBRARY} OUTPUT_VARIABLE asm RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "objdump ${LIBRARY} failed")
endif()
string(REGEX MATCHALL "<void fuzzy::Evaluator::kernel<[^>]*>\\([^)]*\\)>:\n([^\n]+\n)+" kernels "${asm}")
list(LENGTH kernels count)
if(count EQUAL 0)
  message(FATAL_ERROR "no Evaluator::kernel in ${LIBRARY}")
endif()
string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+v?u?comis[sd][ \t][^\n]*" compares "${kernels}")
list(LENGTH compares found)
if(found GREATER 0)
  message(FATAL_ERROR "the evaluator's kernels compare floating-point values into flags ${found} times:${compares}")
endif()
message(STATUS "${count} kernels, no floating-point compare into flags")
