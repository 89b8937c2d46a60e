# cmake -DTOOL=... -DNAME=... -DSUMMARY=... -DVERSION=... -DSUBCOMMAND_HELP=ON|OFF -DOUTPUT=page.1 -P write_manual_page.cmake
#
# Writes a man(7) page from the tool's own --help: the usage line is the
# synopsis, the rest the description, and with SUBCOMMAND_HELP each command
# listed under "commands:" gets a section with its own --help, word for word.

include(${CMAKE_CURRENT_LIST_DIR}/HelpText.cmake)

# Text shown as it is (no filling, no hyphenation), roff's special characters escaped.
function(verbatim out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

# "usage: fuzzc COMMAND [ARGS...]\n\nrest" -> synopsis "fuzzc COMMAND [ARGS...]" and the rest.
function(split_usage text synopsis_out rest_out)
  string(REGEX MATCH "^usage: ([^\n]*)\n\n?(.*)$" matched "${text}")
  if(NOT matched)
    message(FATAL_ERROR "${TOOL} --help does not start with 'usage: '")
  endif()
  set(${synopsis_out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  set(${rest_out} "${CMAKE_MATCH_2}" PARENT_SCOPE)
endfunction()

string(TOUPPER "${NAME}" title)
help_text(help ${TOOL})
split_usage("${help}" synopsis description)
verbatim(synopsis "${synopsis}")
verbatim(description "${description}")
set(page ".TH ${title} 1 \"\" \"${NAME} ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\n${NAME} \\- ${SUMMARY}\n.SH SYNOPSIS\n${synopsis}.SH DESCRIPTION\n${description}")

if(SUBCOMMAND_HELP)
  help_commands(commands "${help}")
  string(APPEND page ".SH COMMANDS\n")
  foreach(command IN LISTS commands)
    help_text(command_help ${TOOL} ${command})
    split_usage("${command_help}" command_synopsis command_description)
    verbatim(command_synopsis "${command_synopsis}")
    verbatim(command_description "${command_description}")
    string(APPEND page ".SS ${NAME} ${command}\n${command_synopsis}.PP\n${command_description}")
  endforeach()
endif()

file(WRITE ${OUTPUT}.tmp "${page}")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
