# fuzzc::dsl — the .fuzzy front end: PEGTL grammar, syntax tree, diagnostics and
# the semantic passes that lower a file into fuzzc::engine's System.
add_library(fuzzc_dsl
  src/diagnostics.cpp
  src/parse.cpp
  src/lower.cpp
  src/formatter.cpp
  src/parameters.cpp
  src/fll_reader.cpp
  src/fis_reader.cpp
  src/system_syntax.cpp
  src/lower_system.cpp
  src/matlab_checks.cpp
  src/import.cpp
)
add_library(fuzzc::dsl ALIAS fuzzc_dsl)
target_include_directories(fuzzc_dsl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                     PRIVATE src)
# PEGTL is header-only and stays behind the public headers, so an installed
# fuzzc::dsl does not ask its users for it.
target_link_libraries(fuzzc_dsl PUBLIC fuzzc::engine PRIVATE $<BUILD_INTERFACE:taocpp::pegtl> fmt::fmt)

set_target_properties(fuzzc_dsl PROPERTIES EXPORT_NAME dsl)
install(TARGETS fuzzc_dsl EXPORT fuzzcTargets ARCHIVE COMPONENT development)
install(DIRECTORY include/ TYPE INCLUDE COMPONENT development)

add_subdirectory(fuzzc)
