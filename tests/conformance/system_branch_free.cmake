# Compiles a header fuzzc generated for a System — C++17 (no exceptions or
# RTTI) or, with LANG=c, C99 — with every warning an error at -O2, its
# evaluate's address taken, and reads the disassembly of evaluate (and of the
# parts the compiler split off it, and of the header's own helpers it kept
# apart: a fixed-point header's quotient, held to the same test). Every
# conditional jump must be one of:
# - a loop's latch, a jump backwards (in C++ no more of them than the header
#   has fixed-trip loops over samples);
# - an unrolled fixed-trip loop's exit: a `cmp` with one of the header's trip
#   counts (an output's samples, a Discrete term's points; as a count or in
#   bytes), then a jump out;
# - the compiler's guard around a C library call (GCC and clang inline sqrt as
#   an instruction, or skip a call whose value cannot be an error, and call it
#   only to have errno set): a jump to that call over nothing but moves (spills)
#   and a second test of the argument that resumes right after the jump, a jump
#   to right after a call or to the few instructions before it, or a jump that
#   skips the call over nothing but moves.
# Every call must be to the C library (in C++, to a function the header's first
# comment names) or to the header's helpers. Anything else fails the test. A C
# header that ranks rules (Highest, Lowest) runs a heap, which jumps: it is not
# checked, and its first comment says so. (With -fno-math-errno the compilers
# need no guards.)
#
#   cmake -DCOMPILER=... [-DLANG=c] -DHEADER=path -DNS=namespace -DOBJECT=path.o -P system_branch_free.cmake
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
get_filename_component(directory ${OBJECT} DIRECTORY)
file(MAKE_DIRECTORY ${directory})
file(READ ${HEADER} text)
set(trip_counts "")
# A count of iterations as the compiler may compare with it: as is, and in bytes of doubles and floats.
macro(add_trip_count count)
  math(EXPR bytes "${count} * 8")
  math(EXPR float_bytes "${count} * 4")
  list(APPEND trip_counts ${count} ${bytes} ${float_bytes})
endmacro()

if(LANG STREQUAL "c")
  if(text MATCHES "_rank_\\(")
    message(STATUS "${NS} ranks rules: not held to the test")
    return()
  endif()
  string(TOUPPER ${NS} upper)
  set(source ${OBJECT}.c)
  file(WRITE ${source} "#include \"${HEADER}\"\n"
                       "#if ${upper}_HAS_STATE\n"
                       "typedef ${NS}_outputs (*evaluate_form)(const ${NS}_inputs*, ${NS}_state*);\n"
                       "#else\n"
                       "typedef ${NS}_outputs (*evaluate_form)(const ${NS}_inputs*);\n"
                       "#endif\n"
                       "evaluate_form probe(void);\n"
                       "evaluate_form probe(void) { return &${NS}_evaluate; }\n")
  set(strict -std=c99 -Wall -Wextra -Wpedantic -Werror)
  set(symbol "${NS}_evaluate")
  set(bodies_pattern "<${NS}_(evaluate|quotient_)(\\.[a-z]+\\.[0-9]+)*>:\n([^\n]+\n)+")
  set(helper_pattern "${NS}_quotient_[.a-z0-9]*")
  set(libm "acos|acosh|asin|asinh|atan|atan2|atanh|ceil|cos|cosh|exp|fabs|floor|fmod|log|log10|log1p|pow|sin|sinh|sqrt|tan|tanh")
  set(libm "(${libm})f?")
  set(loop_count "")
  # The loops over an output's samples and a Discrete term's points.
  string(REGEX MATCHALL "(for \\(i = 0; i < |mu\\[|, P_discrete[0-9]+_y, )[0-9]+" loops "${text}")
  string(REGEX MATCHALL "_discrete_\\([^;]*, ([0-9]+), " discretes "${text}")
  foreach(entry IN LISTS loops discretes)
    string(REGEX MATCH "([0-9]+)[^0-9]*$" found "${entry}")
    add_trip_count(${CMAKE_MATCH_1})
  endforeach()
else()
  set(state "")
  if(text MATCHES "constexpr bool has_state = true;")
    set(state ", ${NS}::State&")
  endif()
  set(source ${OBJECT}.cpp)
  file(WRITE ${source} "#include \"${HEADER}\"\n"
                       "using Evaluate = ${NS}::Outputs (*)(const ${NS}::Inputs&${state}) noexcept;\n"
                       "Evaluate probe() { return &${NS}::evaluate; }\n")
  set(strict -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti)
  set(symbol "${NS}::evaluate(${NS}::Inputs const&${state})")
  string(REGEX REPLACE "([][()*+.^$])" "\\\\\\1" escaped "${symbol}")
  set(bodies_pattern "<${escaped}>:\n([^\n]+\n)+")
  set(helper_pattern "")
  # What the header says it calls.
  set(libm "")
  if(text MATCHES "// It calls the C library for ([a-z0-9, ]+[a-z0-9]) \\(")
    string(REPLACE ", " "|" libm "${CMAKE_MATCH_1}")
  endif()
  # The sample counts, for a compiler that unrolls an odd count by two and leaves the loop from
  # its middle; also the samples in whole vectors of two and of four lanes (SSE2's doubles and
  # floats), as many as a scan's loop over vectors runs.
  string(REGEX MATCHALL "constexpr std::size_t samples = [0-9]+" counts "${text}")
  foreach(entry IN LISTS counts)
    string(REGEX MATCH "[0-9]+" n "${entry}")
    math(EXPR pairs "${n} / 2 * 2")
    math(EXPR quads "${n} / 4 * 4")
    foreach(count IN ITEMS ${n} ${pairs} ${quads})
      add_trip_count(${count})
    endforeach()
  endforeach()
  # The loops over an output's samples: the defuzzifier's (two outputs scanned side by side have
  # one more, for the batch; the batch's scan has one per run of samples that folds the same
  # terms), the one that fills the set a vector of samples at a time, and the scans' over whole
  # vectors of samples (one per run of blocks that folds the same terms).
  file(STRINGS ${HEADER} loops REGEX "^ +for \\(std::size_t [a-z] = 0; [a-z] < samples;|^ +for \\(std::size_t i = [0-9]+; i < [0-9]+; \\+\\+i\\)|^ +for \\(std::size_t i = [0-9]+; i < ([0-9]+|whole); i \\+= W::width\\)")
  list(LENGTH loops loop_count)
  # A run of blocks' loop over vectors, [begin, end) with end a multiple of 16, may leave from its
  # last vector: `cmp` with end less a vector's samples (2, 4, 8 or 16), or with end. All even,
  # where the all-lanes mask tests a data branch would make are odd (3, 0xf, 0xff).
  foreach(loop IN LISTS loops)
    if(loop MATCHES "i < ([0-9]+); i \\+= W::width")
      foreach(lanes IN ITEMS 0 2 4 8 16)
        math(EXPR count "${CMAKE_MATCH_1} - ${lanes}")
        if(count GREATER_EQUAL 16)
          add_trip_count(${count})
        endif()
      endforeach()
    endif()
  endforeach()
endif()

# The guard that an instruction sequence starting at index `at` is: moves and second tests of the
# argument (a conditional jump back to `resume`) up to a C library call. Sets `found` TRUE or FALSE.
function(leads_to_call at resume)
  set(found FALSE PARENT_SCOPE)
  if(libm STREQUAL "")
    return()
  endif()
  list(LENGTH instructions total)
  while(at GREATER_EQUAL 0 AND at LESS total)
    list(GET instructions ${at} target)
    if(target MATCHES ":[ \t]+(call|jmp)[ \t]+[0-9a-f]+ <[^>]*>\n[ \t]+[0-9a-f]+: R_X86_64_PLT32[ \t]+(${libm})-")
      set(found TRUE PARENT_SCOPE)
      return()
    elseif(target MATCHES ":[ \t]+j[a-z]+[ \t]+([0-9a-f]+) <")
      math(EXPR back "0x${CMAKE_MATCH_1}")
      if(NOT CMAKE_MATCH_0 MATCHES "jmp" AND back EQUAL resume)
        math(EXPR at "${at} + 1")
        continue()
      endif()
      return()
    elseif(NOT target MATCHES ":[ \t]+(mov[a-z]*|lea|pxor|xorps|xorpd|u?comis[sd])[ \t]")
      return()
    endif()
    math(EXPR at "${at} + 1")
  endwhile()
endfunction()

# One compile with `flags` and the checks on its disassembly.
function(check_evaluate flags)
  execute_process(COMMAND ${COMPILER} ${strict} -O2 ${flags} -c ${source} -o ${OBJECT} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "compiling ${HEADER} strictly failed:\n${err}")
  endif()
  execute_process(COMMAND objdump -dr --no-show-raw-insn -C ${OBJECT} OUTPUT_VARIABLE asm RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "objdump failed")
  endif()
  string(REGEX MATCHALL "${bodies_pattern}" bodies "${asm}")
  if(NOT bodies)
    message(FATAL_ERROR "no ${symbol} in the object file")
  endif()
  set(count 0)
  set(latches 0)
  set(exits 0)
  set(guards 0)
  set(calls 0)
  foreach(body IN LISTS bodies)
    string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+[a-z][^\n]*(\n[ \t]+[0-9a-f]+: R_[^\n]*)?" instructions "${body}")
    list(LENGTH instructions total)
    math(EXPR count "${count} + ${total}")
    # Each instruction's address; those right after a C library call and up to four before one.
    set(addresses "")
    set(call_neighbours "")
    set(index -1)
    foreach(instruction IN LISTS instructions)
      math(EXPR index "${index} + 1")
      string(REGEX MATCH "^\n[ \t]*([0-9a-f]+):" found "${instruction}")
      math(EXPR address "0x${CMAKE_MATCH_1}")
      list(APPEND addresses ${address})
      if(instruction MATCHES ":[ \t]+(call|jmp)[ \t]+[0-9a-f]+ <[^>]*>\n[ \t]+[0-9a-f]+: R_X86_64_PLT32[ \t]+([A-Za-z0-9_]+)")
        set(callee ${CMAKE_MATCH_2})
        if(libm STREQUAL "" OR NOT callee MATCHES "^(${libm})$")
          message(FATAL_ERROR "${symbol} calls ${callee}, which is not a C library function the header names:${instruction}")
        endif()
        math(EXPR calls "${calls} + 1")
        math(EXPR first "${index} - 4")
        if(first LESS 0)
          set(first 0)
        endif()
        foreach(k RANGE ${first} ${index})
          list(GET addresses ${k} before)
          list(APPEND call_neighbours ${before})
        endforeach()
        math(EXPR next "${index} + 1")
        if(next LESS total)
          list(GET instructions ${next} after)
          string(REGEX MATCH "^\n[ \t]*([0-9a-f]+):" found "${after}")
          math(EXPR after "0x${CMAKE_MATCH_1}")
          list(APPEND call_neighbours ${after})
        endif()
      elseif(NOT helper_pattern STREQUAL "" AND instruction MATCHES ":[ \t]+call[ \t]+[0-9a-f]+ <${helper_pattern}>")
        # the header's own helper, checked as a body of its own
      elseif(instruction MATCHES ":[ \t]+call")
        message(FATAL_ERROR "${symbol} calls out:${instruction}")
      endif()
    endforeach()
    set(backward_targets "")
    set(resumes "")
    set(index -1)
    foreach(instruction IN LISTS instructions)
      math(EXPR index "${index} + 1")
      if(NOT instruction MATCHES "^\n[ \t]*([0-9a-f]+):[ \t]+(j[a-z]+)[ \t]+([0-9a-f]+) <" OR CMAKE_MATCH_2 STREQUAL "jmp")
        continue()
      endif()
      math(EXPR from "0x${CMAKE_MATCH_1}")
      math(EXPR to "0x${CMAKE_MATCH_3}")
      if(to LESS from)
        list(APPEND backward_targets ${to})
        continue()
      endif()
      math(EXPR next "${index} + 1")
      set(resume -1)
      if(next LESS total)
        list(GET addresses ${next} resume)
      endif()
      # A guard: to a call's neighbourhood, or through moves and second tests to a call.
      list(FIND addresses ${to} at)
      leads_to_call(${at} ${resume})
      if(to IN_LIST call_neighbours OR found)
        list(APPEND resumes ${resume})
        math(EXPR guards "${guards} + 1")
        continue()
      endif()
      # Or the other way round: the jump skips the call over nothing but moves and the call itself.
      set(skipped_call FALSE)
      set(skip_ok TRUE)
      foreach(k RANGE ${next} ${total})
        if(k EQUAL total)
          break()
        endif()
        list(GET addresses ${k} address)
        if(NOT address LESS to)
          break()
        endif()
        list(GET instructions ${k} skipped)
        if(skipped MATCHES ":[ \t]+(call|jmp)[ \t]+[0-9a-f]+ <[^>]*>\n[ \t]+[0-9a-f]+: R_X86_64_PLT32[ \t]+(${libm})-")
          set(skipped_call TRUE)
        elseif(NOT skipped MATCHES ":[ \t]+(mov[a-z]*|xorps|xorpd|pxor)[ \t]")
          set(skip_ok FALSE)
        endif()
      endforeach()
      if(skipped_call AND skip_ok AND NOT libm STREQUAL "")
        math(EXPR guards "${guards} + 1")
        continue()
      endif()
      # An unrolled loop's exit.
      math(EXPR previous "${index} - 1")
      list(GET instructions ${previous} before)
      if(before MATCHES ":[ \t]+cmp[ \t]+\\$0x([0-9a-f]+),%")
        math(EXPR immediate "0x${CMAKE_MATCH_1}")
        if(immediate IN_LIST trip_counts)
          math(EXPR exits "${exits} + 1")
          continue()
        endif()
      endif()
      message(FATAL_ERROR "${symbol} has a conditional jump that is neither a loop's nor a C library call's guard "
                          "(${COMPILER} -O2 ${flags}):${before}${instruction}")
    endforeach()
    # A backward jump is a loop latch unless it is a guard's way back to where it left.
    foreach(target IN LISTS backward_targets)
      if(NOT target IN_LIST resumes)
        math(EXPR latches "${latches} + 1")
      endif()
    endforeach()
  endforeach()
  if(count LESS 30)
    message(FATAL_ERROR "${symbol} has only ${count} instructions: the work is elsewhere, so this test would prove nothing")
  endif()
  if(NOT loop_count STREQUAL "" AND latches GREATER loop_count)
    message(FATAL_ERROR "${symbol} has ${latches} backward jumps, more than its ${loop_count} sample loops (${COMPILER} -O2 ${flags})")
  endif()
  message(STATUS "${symbol}: ${count} instructions; ${latches} loop latches, ${exits} exits of unrolled ones, ${calls} C library calls, "
                 "${guards} jumps guarding them; no other conditional jump (${COMPILER} -O2 ${flags})")
endfunction()

check_evaluate("")
if(LANG STREQUAL "c")
  return()
endif()
# One evaluation scans for a maximum on thresholds where the vectors have four lanes or
# more (AVX): that code is compiled, and checked, only with them.
if(text MATCHES "vector_ops<wide>::width >= 4")
  check_evaluate("-mavx2")
endif()

# The batch form inlined with a constant count, as a user's loop over a fixed buffer calls it,
# at -O3 with AVX-512's eight lanes, where GCC once warned that its one-by-one tail overflows
# (-Waggressive-loop-optimizations): no warning either. (GCC's warning: clang is not asked.)
if(COMPILER MATCHES "clang")
  return()
endif()
set(batch_source ${OBJECT}.batch.cpp)
file(WRITE ${batch_source} "#include \"${HEADER}\"\n"
                           "void probe(const ${NS}::InputArrays& in, const ${NS}::OutputArrays& out, ${NS}::State* states) {\n"
                           "  ${NS}::evaluate(in, out, 1024, states);\n"
                           "}\n")
execute_process(COMMAND ${COMPILER} ${strict} -O3 -mavx512f -c ${batch_source} -o ${OBJECT}.batch.o RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "compiling ${HEADER}'s batch form at -O3 -mavx512f with a constant count failed:\n${err}")
endif()
