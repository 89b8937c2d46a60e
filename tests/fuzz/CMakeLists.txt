# The libFuzzer target (clang only): tests/fuzz/README.md says how to build and run it.
add_executable(fuzz_fuzzy fuzz_fuzzy.cpp)
target_link_libraries(fuzz_fuzzy PRIVATE fuzzc::dsl fuzzc::engine fuzzc::codegen)
target_compile_options(fuzz_fuzzy PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_fuzzy PRIVATE -fsanitize=fuzzer)
