# An internal error (a bug, injected here with FUZZC_INJECT_FAULT=write once the
# output is written to its temporary file) must end the command with exit 3 and
# one line on stderr naming the files to report with; nothing on stdout (no
# generated text dumped), the existing output byte for byte as it was, and no
# temporary file left beside it. Every command that writes a file is tried.
#   cmake -DFUZZC=... -DSIM=... -DRULES=file.fuzzy -DFLL=file.fll -DWORK=dir -P internal_error.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(kept "what the user already has\n")

# expect_internal_error(PROGRAM program OUTPUT file REPORTS regex ARGS ...)
function(expect_internal_error)
  cmake_parse_arguments(T "" "PROGRAM;OUTPUT;REPORTS" "ARGS" ${ARGN})
  file(WRITE ${T_OUTPUT} "${kept}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env FUZZC_INJECT_FAULT=write ${T_PROGRAM} ${T_ARGS}
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE ";" " " shown "${T_ARGS}")
  if(NOT status EQUAL 3)
    message(FATAL_ERROR "'${shown}' with an injected fault exited ${status}, expected 3\nstderr:\n${err}")
  endif()
  if(NOT err MATCHES "^[a-z-]+: internal error: fault injected before [^\n]+ was put in place \\(FUZZC_INJECT_FAULT=write\\) \\(please report, with ${T_REPORTS}\\)\n$")
    message(FATAL_ERROR "'${shown}': stderr is not the one-line internal error:\n${err}")
  endif()
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "'${shown}' printed on stdout:\n${out}")
  endif()
  file(READ ${T_OUTPUT} now)
  if(NOT now STREQUAL kept)
    message(FATAL_ERROR "'${shown}' changed its existing output:\n${now}")
  endif()
  file(GLOB left RELATIVE ${WORK} ${WORK}/* ${WORK}/.*)
  get_filename_component(name ${T_OUTPUT} NAME)
  if(NOT left STREQUAL name)
    message(FATAL_ERROR "'${shown}' left files beside its output: ${left}")
  endif()
  file(REMOVE ${T_OUTPUT})
endfunction()

set(out ${WORK}/out)
set(reports "the command line and ${RULES}")
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "${reports}" ARGS compile ${RULES} -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "${reports}" ARGS compile ${RULES} --lang c -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "${reports}" ARGS export ${RULES} --to fll -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "${reports}" ARGS plot ${RULES} -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "${reports}" ARGS report ${RULES} --resolution 5 -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "the command line and ${FLL}" ARGS import ${FLL} -o ${out})
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${out} REPORTS "the command line and ${FLL}" ARGS compile ${FLL} -o ${out})
# fmt -i rewrites the file itself: an unformatted copy must stay as it was.
set(unformatted ${WORK}/unformatted.fuzzy)
file(READ ${RULES} rules)
set(kept "${rules}\n\n\n")
expect_internal_error(PROGRAM ${FUZZC} OUTPUT ${unformatted} REPORTS "the command line and unformatted.fuzzy" ARGS fmt -i unformatted.fuzzy)
set(kept "what the user already has\n")
expect_internal_error(PROGRAM ${SIM} OUTPUT ${out} REPORTS "the command line" ARGS run --controller lqr --csv ${out})
