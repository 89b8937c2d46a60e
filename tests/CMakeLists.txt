find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main is compiled once; the test sources link against it. It is the
# runner, not code under test: -O1 without debug information and, under the
# sanitizers (which are for fuzzc's code), not instrumented; at -O2 -g with them
# it was the slowest file of the build (over 3 minutes; a minute at -O1 -g0).
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)
target_compile_options(catch_main PRIVATE -O1 -g0 -fno-sanitize=all)

add_executable(fuzzc_tests
  engine/shapes_test.cpp
  engine/interpreter_test.cpp
  engine/inference_test.cpp
  engine/fuzzc_semantics_test.cpp
  engine/csv_test.cpp
  dsl/cases_test.cpp
  dsl/diagnostics_test.cpp
  dsl/segway_test.cpp
  dsl/fll_interop_test.cpp
  dsl/fis_interop_test.cpp
  dsl/octave_examples_test.cpp
  dsl/fis_semantics_test.cpp
  dsl/stress_test.cpp
  dsl/formatter_test.cpp
  dsl/parameters_test.cpp

)
target_link_libraries(fuzzc_tests PRIVATE catch_main fuzzc::dsl fuzzc::engine fuzzc::codegen anexo_b_oracle fmt::fmt)
target_compile_definitions(fuzzc_tests PRIVATE
  FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FUZZC_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/dsl/cases")
catch_discover_tests(fuzzc_tests)


# The examples fixed point computes (engine/src/codegen/c/system_c_fixed.hpp: input terms
# piecewise linear, Constant or Linear consequents or an integral output's set), for the
# conformance suite's error measurement and the M0+ runs. The other six are refused, at a
# term's line where a term is the reason (tests/cli: compile_system_c_fixed_refused_*):
# AllTerms, both investment_portfolio and tsukamoto (curved input terms), approximation (a
# Function consequent), and Octave's sugeno_tip_calculator.fis (its rule codes raise degrees
# to fractional powers).
set(FUZZC_FIXED_POINT_EXAMPLES hybrid/ObstacleAvoidance.fll hybrid/tipper.fll mamdani/Laundry.fll mamdani/ObstacleAvoidance.fll
    mamdani/SimpleDimmer.fll mamdani/SimpleDimmerChained.fll mamdani/SimpleDimmerInverse.fll mamdani/octave/mamdani_tip_calculator.fll
    takagi-sugeno/ObstacleAvoidance.fll takagi-sugeno/SimpleDimmer.fll takagi-sugeno/octave/cubic_approximator.fll
    takagi-sugeno/octave/heart_disease_risk.fll takagi-sugeno/octave/linear_tip_calculator.fll takagi-sugeno/octave/sugeno_tip_calculator.fll
    fis/cubic_approximator.fis fis/heart_disease_risk.fis fis/linear_tip_calculator.fis fis/mamdani_tip_calculator.fis)

add_subdirectory(cli)
add_subdirectory(codegen)
add_subdirectory(install)
add_subdirectory(plot)
add_subdirectory(arm)
add_subdirectory(conformance)

# The plant, the LQR and the closed loops; the fuzzy loops use the generated headers.
add_executable(plant_tests plant/model_test.cpp plant/closed_loop_test.cpp plant/nonlinear_test.cpp plant/nonlinear_loop_test.cpp plant/holding_test.cpp
                           plant/tuned_test.cpp)
target_link_libraries(plant_tests PRIVATE catch_main fuzzc::plant fuzzc::engine anexo_b_oracle)
target_compile_definitions(plant_tests PRIVATE FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fuzzc_generate(TARGET plant_tests RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)
fuzzc_generate(TARGET plant_tests RULES ${PROJECT_SOURCE_DIR}/rules/segway_tuned.fuzzy NAMESPACE segway_tuned)
catch_discover_tests(plant_tests)

if(FUZZC_SANITIZE)
  add_executable(sanitizer_canary sanitizer_canary.cpp)
  add_test(NAME sanitizers.address_is_on COMMAND sanitizer_canary heap)
  # Exiting, not aborting: ctest fails a test killed by a signal whatever it printed.
  set_tests_properties(sanitizers.address_is_on PROPERTIES PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-buffer-overflow"
                       ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0")
  add_test(NAME sanitizers.undefined_is_on COMMAND sanitizer_canary overflow)
  set_tests_properties(sanitizers.undefined_is_on PROPERTIES PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow")
endif()
if(FUZZC_SANITIZE AND NOT FUZZC_FUZZ)
  # Every fuzz target once over its seed corpus, under both sanitizers.
  add_subdirectory(fuzz)
endif()
