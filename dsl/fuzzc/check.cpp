// fuzzc check FILE...: every error and warning, and a count.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {

const std::string_view check_help = R"(usage: fuzzc check FILE.fuzzy|FILE.fll|FILE.fis...

Reports every error and warning in each file, then a line with the counts:
syntax errors; unknown, duplicate or misplaced names; wrong or unordered
breakpoints; grids of the wrong size; a cell or rule given two values. Warnings:
terms no rule uses, rules repeated, input combinations that fire no rule,
terms that are 0 all over their range, memberships that do not add up to 1.
For a fuzzylite system (an .fll file, or 'semantics fuzzylite'): what fuzzylite
would only find when running (an output concluded without a defuzzifier,
integrated without aggregation or implication: errors), and warnings for an
integrated output whose term reaches past the output's range, or that its
resolution samples fewer than 4 times, and for a Tsukamoto output's term that
is not monotonic (fuzzylite reads it at the activation degree, as fuzzc does). For a MATLAB FIS (a .fis file, or 'semantics matlab'): what evalfis
would reject, and the same warnings for a Mamdani output's 101 points.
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
    std::string summary;
    std::size_t warnings = 0;
    const auto system = fuzzy::dsl::load_system(*source, diagnostics);
    report(*source, diagnostics);
    if (system) {
      std::size_t rules = 0;
      for (const auto& b : system->blocks) rules += b.rules.size();
      summary = fmt::format("; {} rules in {} block{}, {} inputs, {} outputs", rules, system->blocks.size(), system->blocks.size() == 1 ? "" : "s",
                            system->inputs.size(), system->outputs.size());
    }
    for (const auto& d : diagnostics.items()) warnings += d.severity == fuzzy::dsl::Severity::warning;
    const std::size_t errors = diagnostics.error_count();
    fmt::print("{}: {} error{}, {} warning{}{}\n", path, errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s", summary);
    if (errors > 0) status = exit_bad_input;
  }
  return status;
}

}  // namespace fuzzc
