# The libFuzzer targets (clang only): tests/fuzz/README.md says how to build and run them.
add_executable(fuzz_fuzzy fuzz_fuzzy.cpp)
target_link_libraries(fuzz_fuzzy PRIVATE fuzzc::dsl fuzzc::engine fuzzc::codegen)
target_compile_options(fuzz_fuzzy PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_fuzzy PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_fll fuzz_fll.cpp)
target_link_libraries(fuzz_fll PRIVATE fuzzc::dsl fuzzc::engine fuzzc::codegen)
target_compile_options(fuzz_fll PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_fll PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_fis fuzz_fis.cpp)
target_link_libraries(fuzz_fis PRIVATE fuzzc::dsl fuzzc::engine fuzzc::codegen)
target_compile_options(fuzz_fis PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_fis PRIVATE -fsanitize=fuzzer)
