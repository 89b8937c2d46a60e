# fuzzc report, opened offline by headless Chromium: the screenshot must show a
# rendered page holding the rule maps' colours. Skips (77) without Chromium.
if(NOT CHROMIUM)
  message("chromium not found (package chromium): the report is not rendered in a browser")
  cmake_language(EXIT 77)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${FUZZC} report ${RULES} -o ${WORK}/report.html RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fuzzc report failed:\n${err}")
endif()
file(READ ${WORK}/report.html page)
# SVG's namespace URI is a name, not something fetched.
string(REPLACE "xmlns=\"http://www.w3.org/2000/svg\"" "" stripped "${page}")
foreach(forbidden "<script" "http://" "https://" "<link")
  string(FIND "${stripped}" "${forbidden}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the report is not self-contained: it has '${forbidden}'")
  endif()
endforeach()
# No network: the flags keep Chromium from reaching out; the page needs nothing.
execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
                        --disable-component-update --disable-sync --user-data-dir=${WORK}/profile --hide-scrollbars
                        --window-size=1600,6000 --screenshot=${WORK}/report.png file://${WORK}/report.html
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT status EQUAL 0 OR NOT EXISTS ${WORK}/report.png)
  message(FATAL_ERROR "chromium did not take the screenshot (${status}):\n${out}\n${err}")
endif()
# PB and NB cells, and Z's near-white
execute_process(COMMAND ${CHECK} ${WORK}/report.png "#b2182b" "#2166ac" "#f7f7f7" RESULT_VARIABLE status OUTPUT_VARIABLE out)
message("${out}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the screenshot ${WORK}/report.png does not show the report")
endif()
