# What a command's --help says, for the manual page writer and its test.

# help_text(<out> <tool> [<command>]): what `tool [command] --help` prints.
function(help_text out tool)
  execute_process(COMMAND ${tool} ${ARGN} --help RESULT_VARIABLE status OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${tool} ${ARGN} --help failed (${status}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# help_commands(<out> <help>): the commands a --help lists under "commands:",
# one per line indented by two spaces (continuation lines are indented more).
function(help_commands out help)
  string(REGEX MATCH "\ncommands:\n(([ ][^\n]*\n)+)" listed "${help}")
  string(REGEX MATCHALL "(^|\n)  [a-z][a-z-]*" commands "${CMAKE_MATCH_1}")
  list(TRANSFORM commands STRIP)
  set(${out} "${commands}" PARENT_SCOPE)
endfunction()
