# Runs a command as a user would and checks what they would see.
#   cmake -DEXIT=N [-DSTDERR=regex] [-DSTDOUT=regex] [-DSTDOUT_FILE=golden] [-DREFRESH="how"] -P run_cli.cmake -- CMD ARGS...
# Fails when the exit status differs, when stderr or stdout do not match their
# regex, or when stdout differs from the golden file (naming the refresh command).
set(command "")
set(after_dashes FALSE)
foreach(i RANGE 1 ${CMAKE_ARGC})
  if(after_dashes AND DEFINED CMAKE_ARGV${i})
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(after_dashes TRUE)
  endif()
endforeach()

execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE ";" " " shown "${command}")
if(NOT "${status}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "'${shown}' exited ${status}, expected ${EXIT}\nstderr:\n${err}")
endif()
if(DEFINED STDERR AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr of '${shown}' does not match '${STDERR}':\n${err}")
endif()
if(DEFINED STDOUT AND NOT out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout of '${shown}' does not match '${STDOUT}':\n${out}")
endif()
if(DEFINED STDOUT_FILE)
  file(READ "${STDOUT_FILE}" golden)
  if(NOT out STREQUAL golden)
    message(FATAL_ERROR "stdout of '${shown}' differs from ${STDOUT_FILE}.\n"
                        "If the change is intended, regenerate it, review the diff and commit it:\n  ${REFRESH}")
  endif()
endif()
