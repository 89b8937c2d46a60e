add_executable(fuzzc main.cpp cli.cpp check.cpp eval.cpp explain.cpp table.cpp export.cpp fmt.cpp compile.cpp)
target_link_libraries(fuzzc PRIVATE fuzzy::dsl fuzzy::engine fuzzy::codegen fmt::fmt)
target_compile_definitions(fuzzc PRIVATE FUZZC_VERSION="${PROJECT_VERSION}")
