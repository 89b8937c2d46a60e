# Compiles a header fuzzc generated for a System with every warning an error
# (C++17, no exceptions or RTTI) at -O2 and reads the disassembly of its
# evaluate(): every conditional jump in it must be the latch of one of the
# header's fixed-trip loops over samples (a jump backwards, no more of them
# than the header has such loops) or the compiler's guard around a C library
# function the header names (GCC and clang inline sqrt as an instruction, or
# skip a call whose value cannot be an error, and call it only to have errno
# set: a jump straight to that call, or one that skips it); every call must be to one
# of those functions. Anything else fails the test. (With -fno-math-errno
# the compilers need no guards.)
#
#   cmake -DCXX=... -DHEADER=path.hpp -DNS=namespace -DOBJECT=path.o -P header_branch_free.cmake
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
file(READ ${HEADER} text)
set(state "")
if(text MATCHES "constexpr bool has_state = true;")
  set(state ", ${NS}::State&")
endif()
set(source ${OBJECT}.cpp)
file(WRITE ${source} "#include \"${HEADER}\"\n"
                     "using Evaluate = ${NS}::Outputs (*)(const ${NS}::Inputs&${state}) noexcept;\n"
                     "Evaluate probe() { return &${NS}::evaluate; }\n")
# What the header says it calls, and how many sample loops it runs.
set(libm "")
if(text MATCHES "// It calls the C library for ([a-z0-9, ]+[a-z0-9]) \\(")
  string(REPLACE ", " ";" libm "${CMAKE_MATCH_1}")
endif()
# The sample counts, for a compiler that unrolls an odd count by two and leaves the loop
# from its middle (`cmp $count, %reg` then a jump forwards: the loop's own exit); also the
# samples in whole vectors of two and of four lanes (SSE2's doubles and floats), as many
# as a scan's loop over vectors runs.
string(REGEX MATCHALL "constexpr std::size_t samples = [0-9]+" counts "${text}")
set(trip_counts "")
foreach(entry IN LISTS counts)
  string(REGEX MATCH "[0-9]+" n "${entry}")
  math(EXPR pairs "${n} / 2 * 2")
  math(EXPR quads "${n} / 4 * 4")
  foreach(count IN ITEMS ${n} ${pairs} ${quads})
    math(EXPR bytes "${count} * 8")
    math(EXPR float_bytes "${count} * 4")
    list(APPEND trip_counts ${count} ${bytes} ${float_bytes})
  endforeach()
endforeach()
# The loops over an output's samples: the defuzzifier's (two outputs scanned side by side
# have one more, for the batch; the batch's scan has one per run of samples that folds the
# same terms), the one that fills the set a vector of samples at a time, and the scans' over
# whole vectors of samples (one per run of blocks that folds the same terms; each vector's
# lanes are stepped through unrolled).
file(STRINGS ${HEADER} loops REGEX "^ +for \\(std::size_t [a-z] = 0; [a-z] < samples;|^ +for \\(std::size_t i = [0-9]+; i < [0-9]+; \\+\\+i\\)|^ +for \\(std::size_t i = [0-9]+; i < ([0-9]+|whole); i \\+= W::width\\)")
list(LENGTH loops loop_count)
# A run of blocks' loop over vectors, [begin, end) with end a multiple of 16, may leave from its
# last vector: `cmp` with end less a vector's samples (2, 4, 8 or 16), or with end, as samples or
# bytes. All even, where the all-lanes mask tests a data branch would make are odd (3, 0xf, 0xff).
foreach(loop IN LISTS loops)
  if(loop MATCHES "i < ([0-9]+); i \\+= W::width")
    foreach(lanes IN ITEMS 0 2 4 8 16)
      math(EXPR count "${CMAKE_MATCH_1} - ${lanes}")
      if(count GREATER_EQUAL 16)
        math(EXPR bytes "${count} * 8")
        math(EXPR float_bytes "${count} * 4")
        list(APPEND trip_counts ${count} ${bytes} ${float_bytes})
      endif()
    endforeach()
  endif()
endforeach()

# Every compile here: C++17, every warning an error, no exceptions or RTTI.
set(strict -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti)

# One compile of evaluate() with `flags` and the checks on its disassembly.
function(check_evaluate flags)
  execute_process(COMMAND ${CXX} ${strict} -O2 ${flags}
                          -c ${source} -o ${OBJECT} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "compiling ${HEADER} strictly failed:\n${err}")
  endif()
  execute_process(COMMAND objdump -dr --no-show-raw-insn -C ${OBJECT} OUTPUT_VARIABLE asm RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "objdump failed")
  endif()
  string(REPLACE "${NS}::State&" "${NS}::State&" symbol "${NS}::evaluate(${NS}::Inputs const&${state})")
  string(REGEX REPLACE "([][()*+.^$])" "\\\\\\1" pattern "${symbol}")
  string(REGEX MATCH "<${pattern}>:\n([^\n]+\n)+" body "${asm}")
  if(body STREQUAL "")
    message(FATAL_ERROR "no ${symbol} in the object file")
  endif()

  string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+[a-z][^\n]*(\n[ \t]+[0-9a-f]+: R_[^\n]*)?" instructions "${body}")
  list(LENGTH instructions count)
  if(count LESS 30)
    message(FATAL_ERROR "${symbol} has only ${count} instructions: the work is elsewhere, so this test would prove nothing")
  endif()
  # Addresses of the calls to the named functions, to recognise their guards.
  set(libm_call_addresses "")
  set(calls 0)
  foreach(instruction IN LISTS instructions)
    if(instruction MATCHES "^\n[ \t]*([0-9a-f]+):[ \t]+(call|jmp)[ \t]+[0-9a-f]+ <[^>]*>\n[ \t]+[0-9a-f]+: R_X86_64_PLT32[ \t]+([A-Za-z0-9_]+)")
      set(address ${CMAKE_MATCH_1})
      set(callee ${CMAKE_MATCH_3})
      if(NOT callee IN_LIST libm)
        message(FATAL_ERROR "${symbol} calls ${callee}, which the header does not name (it names: ${libm})")
      endif()
      math(EXPR address "0x${address}")
      list(APPEND libm_call_addresses ${address})
      math(EXPR calls "${calls} + 1")
    elseif(instruction MATCHES "^\n[ \t]*[0-9a-f]+:[ \t]+call")
      message(FATAL_ERROR "${symbol} calls out:${instruction}")
    endif()
  endforeach()
  set(latches 0)
  set(guards 0)
  set(backward_targets "")
  set(resumes "")
  set(exits 0)
  set(index -1)
  foreach(instruction IN LISTS instructions)
    math(EXPR index "${index} + 1")
    if(NOT instruction MATCHES "^\n[ \t]*([0-9a-f]+):[ \t]+(j[a-z]+)[ \t]+([0-9a-f]+) <")
      continue()
    endif()
    set(mnemonic ${CMAKE_MATCH_2})
    if(mnemonic STREQUAL "jmp")
      continue()
    endif()
    math(EXPR from "0x${CMAKE_MATCH_1}")
    math(EXPR to "0x${CMAKE_MATCH_3}")
    if(to LESS from)
      list(APPEND backward_targets ${to})
      continue()
    endif()
    # An unrolled sample loop's exit.
    math(EXPR previous "${index} - 1")
    list(GET instructions ${previous} before)
    if(before MATCHES ":[ \t]+cmp[ \t]+\\$0x([0-9a-f]+),%r")
      math(EXPR immediate "0x${CMAKE_MATCH_1}")
      if(immediate IN_LIST trip_counts)
        math(EXPR exits "${exits} + 1")
        continue()
      endif()
    endif()
    # errno's guard: the compiler computes the function inline (sqrt) or not at all
    # where it cannot fail, and jumps to the call only to have errno set; the jump
    # goes to that call with nothing but moves (spills) before it, or to a second
    # test of the argument that either resumes right after the jump or calls.
    set(guard FALSE)
    set(at -1)
    set(resume -1)
    foreach(candidate IN LISTS instructions)
      if(candidate MATCHES "^\n[ \t]*([0-9a-f]+):[ \t]+([a-z]+)[ \t]*([0-9a-f]*)")
        math(EXPR address "0x${CMAKE_MATCH_1}")
        set(operation ${CMAKE_MATCH_2})
        set(operand "${CMAKE_MATCH_3}")
        if(resume EQUAL -1 AND address GREATER from)
          set(resume ${address})  # the instruction after the jump
        endif()
        if(address EQUAL to)
          set(at 0)
        endif()
        if(at GREATER_EQUAL 0)
          if(operation STREQUAL "call")
            list(FIND libm_call_addresses ${address} found)
            if(found GREATER_EQUAL 0)
              set(guard TRUE)
              list(APPEND resumes ${resume})
            endif()
            break()
          elseif(operation MATCHES "^j" AND NOT operation STREQUAL "jmp" AND NOT operand STREQUAL "")
            math(EXPR back "0x${operand}")
            if(NOT back EQUAL resume)
              break()
            endif()
          elseif(NOT operation MATCHES "^(mov|xorp[sd]$|pxor$|u?comisd$)")
            break()
          endif()
        endif()
      endif()
    endforeach()
    # Or the other way round: the jump skips the call where the value needs no errno, over
    # nothing but moves (the argument in, the result out) and the call itself.
    if(NOT guard)
      set(skipped_call FALSE)
      set(skip_ok TRUE)
      foreach(candidate IN LISTS instructions)
        if(candidate MATCHES "^\n[ \t]*([0-9a-f]+):[ \t]+([a-z]+)")
          math(EXPR address "0x${CMAKE_MATCH_1}")
          set(operation ${CMAKE_MATCH_2})
          if(address GREATER from AND address LESS to)
            if(skipped_call AND NOT operation MATCHES "^mov")
              set(skip_ok FALSE)
            elseif(operation STREQUAL "call")
              list(FIND libm_call_addresses ${address} found)
              if(found LESS 0)
                set(skip_ok FALSE)
              endif()
              set(skipped_call TRUE)
            elseif(NOT skipped_call AND NOT operation MATCHES "^(mov|xorp[sd]$|pxor$)")
              set(skip_ok FALSE)
            endif()
          endif()
        endif()
      endforeach()
      if(skipped_call AND skip_ok)
        set(guard TRUE)
      endif()
    endif()
    if(NOT guard)
      message(FATAL_ERROR "${symbol} has a conditional jump that is neither a loop latch nor a C library guard (${CXX} -O2 ${flags}):${instruction}")
    endif()
    math(EXPR guards "${guards} + 1")
  endforeach()
  # A backward jump is a loop latch unless it is a guard's way back to where it left.
  foreach(target IN LISTS backward_targets)
    if(NOT target IN_LIST resumes)
      math(EXPR latches "${latches} + 1")
    endif()
  endforeach()
  if(latches GREATER loop_count)
    message(FATAL_ERROR "${symbol} has ${latches} backward jumps, more than its ${loop_count} sample loops (${CXX} -O2 ${flags})")
  endif()
  message(STATUS "${symbol}: ${count} instructions; ${latches} loop latches (${loop_count} sample loops), ${exits} exits of unrolled ones, "
                 "${calls} calls to ${libm}, ${guards} jumps guarding them; no other conditional jump (${CXX} -O2 ${flags})")
endfunction()

check_evaluate("")
# One evaluation scans for a maximum on thresholds where the vectors have four lanes or
# more (AVX): that code is compiled, and checked, only with them.
if(text MATCHES "vector_ops<wide>::width >= 4")
  check_evaluate("-mavx2")
endif()

# The batch form inlined with a constant count, as a user's loop over a fixed buffer calls it,
# at -O3 with AVX-512's eight lanes, where GCC once warned that its one-by-one tail overflows
# (-Waggressive-loop-optimizations): no warning either. (GCC's warning: clang is not asked.)
if(CXX MATCHES "clang")
  return()
endif()
set(batch_source ${OBJECT}.batch.cpp)
file(WRITE ${batch_source} "#include \"${HEADER}\"\n"
                           "void probe(const ${NS}::InputArrays& in, const ${NS}::OutputArrays& out, ${NS}::State* states) {\n"
                           "  ${NS}::evaluate(in, out, 1024, states);\n"
                           "}\n")
execute_process(COMMAND ${CXX} ${strict} -O3 -mavx512f -c ${batch_source} -o ${OBJECT}.batch.o RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "compiling ${HEADER}'s batch form at -O3 -mavx512f with a constant count failed:\n${err}")
endif()
