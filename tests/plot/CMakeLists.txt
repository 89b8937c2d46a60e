# The pictures: unit specifications, golden SVGs of rules/segway.fuzzy, every
# SVG parsed by xmllint, and the report rendered by a real browser.
find_package(ZLIB REQUIRED)
add_executable(plot_tests plot_test.cpp)
target_include_directories(plot_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/plot)
target_link_libraries(plot_tests PRIVATE catch_main fuzzc::plot fuzzc::dsl fuzzc::engine ZLIB::ZLIB)
target_compile_definitions(plot_tests PRIVATE FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(plot_tests)

set(golden ${PROJECT_SOURCE_DIR}/tests/golden/plots)
find_program(XMLLINT xmllint)
if(NOT XMLLINT)
  message(STATUS "xmllint not found (package libxml2-utils): the golden SVGs are not parsed")
endif()
# golden_plot(WHAT [options...]): `fuzzc plot rules/segway.fuzzy --what WHAT options`
# prints tests/golden/plots/segway_WHAT.svg byte for byte, and that file parses as XML.
function(golden_plot what)
  list(JOIN ARGN " " options)
  fuzzc_cli_test(golden_plot_${what} EXIT 0
    STDOUT_FILE ${golden}/segway_${what}.svg
    REFRESH "build/dsl/fuzzc/fuzzc plot rules/segway.fuzzy --what ${what} ${options} -o tests/golden/plots/segway_${what}.svg"
    COMMAND $<TARGET_FILE:fuzzc> plot rules/segway.fuzzy --what ${what} ${ARGN})
  if(XMLLINT)
    add_test(NAME plot.valid_svg_${what} COMMAND ${XMLLINT} --noout ${golden}/segway_${what}.svg)
  endif()
endfunction()
golden_plot(memberships)
golden_plot(surface --x phi3 --y phi3_dot)
golden_plot(map)
golden_plot(explain --set phi3=0.004 --set phi3_dot=0.02 --set vel_right=0.1 --set vel_left=0 --set curv=0)

fuzzc_cli_test(plot_unknown_kind EXIT 2 STDERR "--what is memberships, surface, map or explain, not 'pie'"
  COMMAND $<TARGET_FILE:fuzzc> plot ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy --what pie)
fuzzc_cli_test(plot_explain_missing_input EXIT 2 STDERR "plot: give every input; missing --set curv=..."
  COMMAND $<TARGET_FILE:fuzzc> plot ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy --what explain --set phi3=0 --set phi3_dot=0 --set vel_right=0 --set vel_left=0)
fuzzc_cli_test(plot_unknown_axis EXIT 2 STDERR "plot: 'speed' is not an input of segway"
  COMMAND $<TARGET_FILE:fuzzc> plot ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy --what surface --x speed)
fuzzc_cli_test(plot_no_maps EXIT 1 STDERR "error: no rule map to draw"
  COMMAND $<TARGET_FILE:fuzzc> plot ${PROJECT_SOURCE_DIR}/tests/dsl/cases/good/minimal.fuzzy --what map -o -)
fuzzc_cli_test(plot_broken_rules EXIT 1 STDERR "unknown_term.fuzzy:6:9: error: input 'a' has no term 'Z'"
  COMMAND $<TARGET_FILE:fuzzc> plot ${PROJECT_SOURCE_DIR}/tests/dsl/cases/bad/unknown_term.fuzzy -o -)
fuzzc_cli_test(report_without_output EXIT 2 STDERR "report: name the page with -o OUT.html"
  COMMAND $<TARGET_FILE:fuzzc> report ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)

# The report in headless Chromium: a screenshot that is a page, with the maps'
# strongest red (PB) and blue (NB) and a heatmap's colours in it.
add_executable(screenshot_check screenshot_check.cpp)
target_link_libraries(screenshot_check PRIVATE ZLIB::ZLIB)
find_program(CHROMIUM NAMES chromium chromium-browser)
add_test(NAME plot.report_in_browser
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DCHECK=$<TARGET_FILE:screenshot_check> -DCHROMIUM=${CHROMIUM}
                 -DRULES=${PROJECT_SOURCE_DIR}/rules/segway.fuzzy -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
set_tests_properties(plot.report_in_browser PROPERTIES SKIP_RETURN_CODE 77)
