add_executable(fuzzc main.cpp cli.cpp check.cpp eval.cpp explain.cpp table.cpp export.cpp fmt.cpp import.cpp compile.cpp maps.cpp plot.cpp report.cpp tune.cpp)
add_executable(fuzzc::fuzzc ALIAS fuzzc)
# tune drives the vehicle: the search is fuzzc::tune (tune/).
target_link_libraries(fuzzc PRIVATE fuzzc::dsl fuzzc::engine fuzzc::codegen fuzzc::plot fuzzc::tune fmt::fmt)
fuzzc_describe_build(TARGET fuzzc)
fuzzc_manual_page(TARGET fuzzc SUMMARY "fuzzy rule maps (.fuzzy files) to flat, branch-free evaluators" SUBCOMMAND_HELP)
install(TARGETS fuzzc EXPORT fuzzcTargets RUNTIME COMPONENT tools)
