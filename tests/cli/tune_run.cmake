# A short fuzzc tune as a user would run it: the tuned file is FILE with only
# its numbers changed, in the canonical layout, the same on a second run with
# the same seed, and a file the user already has survives a run that fails.
#   cmake -DFUZZC=... -DSOURCE=rules/segway.fuzzy -DWORK=dir -P tune_run.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(args ${SOURCE} --vary phi3=1:4 --vary vel_right,vel_left --users 1 --hold-seconds 30 --step 1 --tolerance 0.1
    --global crs2 --global-evaluations 12 --local cobyla --local-evaluations 4 --seed 7)
foreach(run first second)
  execute_process(COMMAND ${FUZZC} tune ${args} -o ${WORK}/${run}.fuzzy --history ${WORK}/${run}.csv
                  RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "fuzzc tune exited ${status}:\n${err}")
  endif()
endforeach()
if(NOT report MATCHES "2 parameters; CRS2 with local mutation \\(12 evaluations\\) then COBYLA \\(4 evaluations\\), seed 7; 16 evaluations")
  message(FATAL_ERROR "the report does not say what was searched:\n${report}")
endif()
if(NOT report MATCHES "\\| phi3 \\| [0-9.]+ \\| -0.011 → ")
  message(FATAL_ERROR "the report does not show the parameters beside FILE's:\n${report}")
endif()
file(READ ${WORK}/first.fuzzy first)
file(READ ${WORK}/second.fuzzy second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs with seed 7 wrote different files")
endif()
file(STRINGS ${WORK}/first.csv history)
list(LENGTH history rows)
if(NOT rows EQUAL 17)
  message(FATAL_ERROR "the history has ${rows} lines, not a header and 16 evaluations")
endif()

execute_process(COMMAND ${FUZZC} fmt --check ${WORK}/first.fuzzy RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the tuned file is not in the canonical layout:\n${err}")
endif()
# Numbers masked, the tuned file is the original.
file(READ ${SOURCE} original)
set(number "-?[0-9]+(\\.[0-9]+)?(e-?[0-9]+)?")
string(REGEX REPLACE "${number}" "#" original_masked "${original}")
string(REGEX REPLACE "${number}" "#" tuned_masked "${first}")
if(NOT original_masked STREQUAL tuned_masked)
  message(FATAL_ERROR "the tuned file differs from ${SOURCE} in more than its numbers")
endif()

# A run that finds nothing (no candidate stands through the scenario) keeps the output.
file(WRITE ${WORK}/kept.fuzzy "# mine\n")
execute_process(COMMAND ${FUZZC} tune ${SOURCE} --vary phi3=30:30 --users 1 --global none --local cobyla --local-evaluations 1
                        -o ${WORK}/kept.fuzzy RESULT_VARIABLE status ERROR_VARIABLE err)
file(READ ${WORK}/kept.fuzzy kept)
if(NOT status EQUAL 1 OR NOT err MATCHES "no candidate met the constraints" OR NOT kept STREQUAL "# mine\n")
  message(FATAL_ERROR "a failed tune exited ${status} and left '${kept}':\n${err}")
endif()
