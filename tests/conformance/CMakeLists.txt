# What an FLL file means is what fuzzylite 6 computes: the examples Debian
# ships with their .fld tables, and the library itself evaluating the same
# files live. Its own executable, since fuzzylite's tolerance is process-wide.
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h REQUIRED)
find_library(FUZZYLITE_LIBRARY fuzzylite REQUIRED)
set(FUZZYLITE_EXAMPLES_DIR /usr/share/doc/fuzzylite/examples CACHE PATH "fuzzylite's examples (Debian package fuzzylite)")

add_executable(conformance_tests fld_test.cpp fuzzylite_live_test.cpp compiled_test.cpp examples.cpp)
target_include_directories(conformance_tests PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_link_libraries(conformance_tests PRIVATE catch_main fuzzc::dsl fuzzc::engine fuzzc::codegen ${FUZZYLITE_LIBRARY} fmt::fmt)
target_compile_definitions(conformance_tests PRIVATE FUZZYLITE_EXAMPLES_DIR="${FUZZYLITE_EXAMPLES_DIR}"
                                                   FUZZC_FUZZYLITE_CASES_DIR="${PROJECT_SOURCE_DIR}/tests/dsl/cases/fuzzylite_good")
catch_discover_tests(conformance_tests TEST_PREFIX "conformance.")
