# fuzzc_manual_page(TARGET <executable> SUMMARY <one line> [SUBCOMMAND_HELP])
#
# Builds man/<executable>.1 from what the executable itself prints for --help
# (and, with SUBCOMMAND_HELP, for each command its --help lists), so the
# manual page and --help never disagree; installs it to share/man/man1.
set(FUZZC_MANUAL_PAGE_WRITER ${CMAKE_CURRENT_LIST_DIR}/write_manual_page.cmake)

function(fuzzc_manual_page)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "SUBCOMMAND_HELP" "TARGET;SUMMARY" "")
  set(page ${PROJECT_BINARY_DIR}/man/${ARG_TARGET}.1)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${ARG_TARGET}> -DNAME=${ARG_TARGET} "-DSUMMARY=${ARG_SUMMARY}"
            -DVERSION=${PROJECT_VERSION} -DSUBCOMMAND_HELP=${ARG_SUBCOMMAND_HELP} -DOUTPUT=${page}
            -P ${FUZZC_MANUAL_PAGE_WRITER}
    DEPENDS ${ARG_TARGET} ${FUZZC_MANUAL_PAGE_WRITER} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/HelpText.cmake
    COMMENT "Writing the manual page of ${ARG_TARGET}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_manual_page ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT tools)
endfunction()
