// fuzzc check FILE...: every error and warning, and a count.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {

const std::string_view check_help = R"(usage: fuzzc check FILE.fuzzy...

Reports every error and warning in each file, then a line with the counts:
syntax errors; unknown, duplicate or misplaced names; wrong or unordered
breakpoints; grids of the wrong size; a cell or rule given two values. Warnings:
terms no rule uses, rules repeated, input combinations that fire no rule,
terms that are 0 all over their range, memberships that do not add up to 1.
Exit status 1 when a file has an error, 0 otherwise (warnings included).
)";
int run_check(Args args) {
  const CommandLine line("check", args, {});
  if (line.positional().empty()) throw UsageError("check: which .fuzzy file?");
  int status = exit_ok;
  for (const auto& path : line.positional()) {
    const auto source = read_or_report(path);
    if (!source) {
      status = exit_bad_input;
      continue;
    }
    fuzzy::dsl::Diagnostics diagnostics;
    const auto model = fuzzy::dsl::load(*source, diagnostics);
    report(*source, diagnostics);
    std::size_t warnings = 0;
    for (const auto& d : diagnostics.items()) warnings += d.severity == fuzzy::dsl::Severity::warning;
    const std::size_t errors = diagnostics.error_count();
    fmt::print("{}: {} error{}, {} warning{}{}\n", path, errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s",
               model ? fmt::format("; {} rules, {} inputs, {} outputs", model->rules.size(), model->inputs.size(), model->outputs.size())
                     : "");
    if (errors > 0) status = exit_bad_input;
  }
  return status;
}

}  // namespace fuzzc
