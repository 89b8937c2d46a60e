find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main is compiled once; the test sources link against it.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

add_executable(fuzzc_tests
  engine/shapes_test.cpp
  engine/interpreter_test.cpp
  engine/csv_test.cpp
  dsl/cases_test.cpp
  dsl/diagnostics_test.cpp
  dsl/segway_test.cpp
  dsl/fll_interop_test.cpp
  dsl/fis_interop_test.cpp
  dsl/stress_test.cpp
  dsl/formatter_test.cpp

)
target_link_libraries(fuzzc_tests PRIVATE catch_main fuzzy::dsl fuzzy::engine fuzzy::codegen anexo_b_oracle fmt::fmt)
target_compile_definitions(fuzzc_tests PRIVATE
  FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FUZZC_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/dsl/cases")
catch_discover_tests(fuzzc_tests)


add_subdirectory(cli)
add_subdirectory(codegen)

# The plant, the LQR and the closed loops; the fuzzy loop uses the generated header.
add_executable(plant_tests plant/model_test.cpp plant/closed_loop_test.cpp)
target_link_libraries(plant_tests PRIVATE catch_main fuzzy::plant fuzzy::engine anexo_b_oracle)
target_compile_definitions(plant_tests PRIVATE FUZZC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fuzzc_generate(TARGET plant_tests RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)
catch_discover_tests(plant_tests)
