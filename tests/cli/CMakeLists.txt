# The command line as a user meets it: exit codes, messages, golden outputs.
set(run_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(segway ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)

# fuzzc_cli_test(NAME EXIT code [STDERR regex] [STDOUT regex] [STDOUT_FILE file REFRESH text] COMMAND args...)
function(fuzzc_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "EXIT;STDERR;STDOUT;STDOUT_FILE;REFRESH" "COMMAND")
  set(defines -DEXIT=${T_EXIT})
  foreach(option STDERR STDOUT STDOUT_FILE REFRESH)
    if(DEFINED T_${option})
      list(APPEND defines "-D${option}=${T_${option}}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${run_cli} -- ${T_COMMAND}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

fuzzc_cli_test(golden_map EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway_map.csv
  REFRESH "build/dsl/fuzzc/fuzzc eval rules/segway.fuzzy --csv tests/golden/segway_points.csv > tests/golden/segway_map.csv"
  COMMAND $<TARGET_FILE:fuzzc> eval rules/segway.fuzzy --csv tests/golden/segway_points.csv)

fuzzc_cli_test(eval_any_column_order EXIT 0
  STDOUT "^phi3,phi3_dot,vel_right,vel_left,curv,e_right,e_left\n0.0055,0,0,0,0,6,6\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/reordered.csv)
fuzzc_cli_test(eval_missing_column EXIT 1
  STDERR "missing_column.csv:1: error: no column 'curv' in the header"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/missing_column.csv)
fuzzc_cli_test(eval_non_numeric EXIT 1
  STDERR "non_numeric.csv:3: error: column 'phi3_dot': 'fast' is not a number"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/non_numeric.csv)
fuzzc_cli_test(eval_ragged_row EXIT 1
  STDERR "ragged.csv:4: error: row has 4 fields but the header has 5"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/ragged.csv)
fuzzc_cli_test(eval_no_such_csv EXIT 1
  STDERR "nowhere.csv: error: cannot open file"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv nowhere.csv)
fuzzc_cli_test(eval_broken_rules EXIT 1
  STDERR "unknown_term.fuzzy:6:9: error: input 'a' has no term 'Z'; its terms are N and P\n    6 \\| if a is Z then y is lo\n      \\|         \\^"
  COMMAND $<TARGET_FILE:fuzzc> eval tests/dsl/cases/bad/unknown_term.fuzzy --csv ${data}/reordered.csv)

fuzzc_cli_test(help EXIT 0 STDOUT "usage: fuzzc COMMAND" COMMAND $<TARGET_FILE:fuzzc> --help)
fuzzc_cli_test(eval_help EXIT 0 STDOUT "usage: fuzzc eval FILE.fuzzy --csv IN.csv" COMMAND $<TARGET_FILE:fuzzc> eval --help)
fuzzc_cli_test(no_command EXIT 2 STDOUT "usage: fuzzc COMMAND" COMMAND $<TARGET_FILE:fuzzc>)
fuzzc_cli_test(unknown_command EXIT 2 STDERR "unknown command 'frobnicate'" COMMAND $<TARGET_FILE:fuzzc> frobnicate)
fuzzc_cli_test(eval_without_csv EXIT 2 STDERR "give the inputs with --csv" COMMAND $<TARGET_FILE:fuzzc> eval ${segway})
fuzzc_cli_test(eval_unknown_option EXIT 2 STDERR "unknown option '--fast'" COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --fast)
