# The benchmarks: Google Benchmark, Release, side by side with fuzzylite 6.
find_package(benchmark REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h REQUIRED)
find_library(FUZZYLITE_LIBRARY fuzzylite REQUIRED)

add_executable(segway_bench segway_bench.cpp fuzzylite_engine.cpp)
target_include_directories(segway_bench PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_link_libraries(segway_bench PRIVATE benchmark::benchmark fuzzc::dsl fuzzc::engine fuzzc::codegen fuzzc::plant anexo_b_oracle
                                           ${FUZZYLITE_LIBRARY} fmt::fmt)
target_compile_definitions(segway_bench PRIVATE FUZZC_SEGWAY_RULES="${PROJECT_SOURCE_DIR}/rules/segway.fuzzy"
                                                 FUZZC_SEGWAY_TUNED_RULES="${PROJECT_SOURCE_DIR}/rules/segway_tuned.fuzzy")
fuzzc_describe_build(TARGET segway_bench)
fuzzc_generate(TARGET segway_bench RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)
fuzzc_generate(TARGET segway_bench RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_float SCALAR float)
fuzzc_generate(TARGET segway_bench RULES ${PROJECT_SOURCE_DIR}/rules/segway_tuned.fuzzy NAMESPACE segway_tuned)
# The C99 forms, double and fixed point, beside the C++ header.
fuzzc_generate(TARGET segway_bench RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy LANG c)
fuzzc_generate(TARGET segway_bench RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy NAMESPACE segway_q15 SCALAR q15 LANG c)

# Not a benchmark run: one iteration of each, to prove they run (and the cross-check passes).
if(FUZZC_BUILD_TESTS)
  add_test(NAME bench.smoke COMMAND segway_bench --benchmark_min_time=0 --benchmark_repetitions=1)
endif()

# The header's step alone, for bench/count_instructions.sh (callgrind).
add_executable(step_loop step_loop.cpp)
fuzzc_generate(TARGET step_loop RULES ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)

# fuzzylite's 18 shipped examples (not in a sanitized build: its 18 generated
# headers are checked there by tests/conformance): fuzzylite against fuzzc's interpreter, its
# in-process evaluator of the flat IR, and the header fuzzc_generate() writes
# for each (scalar and batch), one configured source per header.
if(NOT FUZZC_SANITIZE)
set(examples_dir /usr/share/doc/fuzzylite/examples)
file(GLOB_RECURSE example_flls ${examples_dir}/*.fll)
list(SORT example_flls)
set(header_benches "")
add_executable(examples_bench examples_bench.cpp)
foreach(fll IN LISTS example_flls)
  string(REGEX REPLACE "\\.fll$" ".fld" fld "${fll}")
  if(fll MATCHES "/original/" OR NOT EXISTS "${fld}")
    continue()
  endif()
  file(RELATIVE_PATH relative ${examples_dir} ${fll})
  string(REGEX REPLACE "\\.fll$" "" EXAMPLE "${relative}")
  string(REPLACE "/" "." EXAMPLE "${EXAMPLE}")
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" NAMESPACE "${EXAMPLE}")
  set(NAMESPACE bench_${NAMESPACE})
  get_filename_component(stem ${fll} NAME_WE)
  add_library(${NAMESPACE} INTERFACE)
  fuzzc_generate(TARGET ${NAMESPACE} RULES ${fll} NAMESPACE ${NAMESPACE})
  set(HEADER ${CMAKE_CURRENT_BINARY_DIR}/fuzzc_generated/${NAMESPACE}/${stem}.hpp)
  configure_file(header_bench.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/header_benches/${NAMESPACE}.cpp @ONLY)
  target_sources(examples_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/header_benches/${NAMESPACE}.cpp)
  target_link_libraries(examples_bench PRIVATE ${NAMESPACE})
endforeach()
target_include_directories(examples_bench PRIVATE ${FUZZYLITE_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/conformance)
target_link_libraries(examples_bench PRIVATE benchmark::benchmark fuzzc::dsl fuzzc::engine ${FUZZYLITE_LIBRARY})
target_compile_definitions(examples_bench PRIVATE FUZZYLITE_EXAMPLES_DIR="/usr/share/doc/fuzzylite/examples")
fuzzc_describe_build(TARGET examples_bench)
if(FUZZC_BUILD_TESTS)
  add_test(NAME bench.examples_smoke COMMAND examples_bench --benchmark_min_time=0 --benchmark_repetitions=1)
endif()
endif()
