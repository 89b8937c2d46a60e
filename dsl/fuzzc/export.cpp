// fuzzc export FILE.fuzzy --to fll -o OUT: the rules in another tool's format.

#include <fmt/format.h>

#include "cli.hpp"
#include "fuzzy/engine/export.hpp"

namespace fuzzc {
namespace {

constexpr std::string_view export_help = R"(usage: fuzzc export FILE.fuzzy --to fll -o OUT

Writes the rules in fuzzylite 6's FLL, meaning what they mean in fuzzc: each
output term becomes one rule whose antecedent joins that term's rules with
'or' (Maximum), so fuzzylite's Takagi-Sugeno average over rules equals fuzzc's
average over terms (with aggregation sum, one rule per rule). fuzzylite treats
activations below its tolerance (1e-6 by default) as 0, so its outputs can
differ from fuzzc's by up to about 1e-5. '-o -' writes to standard output; OUT
is replaced only once complete.
)";

}  // namespace

int run_export(Args args) {
  if (wants_help(args)) {
    fmt::print("{}", export_help);
    return exit_ok;
  }
  std::string rules, format, out_path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto value = [&](std::string_view option) {
      if (i + 1 == args.size()) throw UsageError(fmt::format("export: {} needs a value", option));
      return std::string(args[++i]);
    };
    if (args[i] == "--to") format = value("--to");
    else if (args[i] == "-o") out_path = value("-o");
    else if (args[i].starts_with("-")) throw UsageError(fmt::format("export: unknown option '{}'", args[i]));
    else if (rules.empty()) rules = args[i];
    else throw UsageError(fmt::format("export: unexpected argument '{}'", args[i]));
  }
  if (rules.empty()) throw UsageError("export: which .fuzzy file?");
  if (format != "fll") throw UsageError(format.empty() ? "export: give the format with --to fll" : fmt::format("export: unknown format '{}'; fll is supported", format));
  if (out_path.empty()) throw UsageError("export: name the output with -o OUT");
  const std::string text = fuzzy::export_fll(load_model(rules));
  try {
    write_output(out_path, text);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  }
  return exit_ok;
}

}  // namespace fuzzc
