// fuzzc export FILE.fuzzy --to fll -o OUT: the rules in another tool's format.

#include <fmt/format.h>

#include "cli.hpp"
#include "fuzzy/engine/export.hpp"

namespace fuzzc {

const std::string_view export_help = R"(usage: fuzzc export FILE.fuzzy --to fll -o OUT

Writes the rules in fuzzylite 6's FLL, meaning what they mean in fuzzc: each
output term becomes one rule whose antecedent joins that term's rules with
'or' (Maximum), so fuzzylite's Takagi-Sugeno average over rules equals fuzzc's
average over terms (with aggregation sum, one rule per rule). fuzzylite treats
activations below its tolerance (1e-6 by default) as 0, so its outputs can
differ from fuzzc's by up to about 1e-5. '-o -' writes to standard output; OUT
is replaced only once complete.
)";
int run_export(Args args) {
  const CommandLine line("export", args, {"--to", "-o"});
  const std::string rules = line.file();
  const std::string format = line.value("--to");
  const std::string out_path = line.value("-o");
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
