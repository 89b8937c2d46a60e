add_executable(fuzzc main.cpp cli.cpp eval.cpp)
target_link_libraries(fuzzc PRIVATE fuzzy::dsl fuzzy::engine fmt::fmt)
target_compile_definitions(fuzzc PRIVATE FUZZC_VERSION="${PROJECT_VERSION}")
