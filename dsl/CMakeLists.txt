# fuzzy::dsl — the .fuzzy front end: PEGTL grammar, syntax tree, diagnostics and
# the semantic pass that lowers a file into fuzzy::engine's Model.
add_library(fuzzy_dsl
  src/diagnostics.cpp
  src/parse.cpp
  src/lower.cpp
  src/formatter.cpp
)
add_library(fuzzy::dsl ALIAS fuzzy_dsl)
target_include_directories(fuzzy_dsl PUBLIC include PRIVATE src)
target_link_libraries(fuzzy_dsl PUBLIC fuzzy::engine PRIVATE taocpp::pegtl fmt::fmt)

add_subdirectory(fuzzc)
