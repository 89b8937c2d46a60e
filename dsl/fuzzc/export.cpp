// fuzzc export FILE --to fll|fis -o OUT: the rules in another tool's format.

#include <fmt/format.h>

#include "cli.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/output_file.hpp"

namespace fuzzc {

const std::string_view export_help = R"(usage: fuzzc export FILE.fuzzy|FILE.fll|FILE.fis --to fll|fis -o OUT

Writes the rules in another tool's format, meaning what they mean in fuzzc.
A .fll file or a .fuzzy file under 'semantics fuzzylite' goes to FLL key for
key, a .fis file or a .fuzzy file under 'semantics matlab' to FIS key for key,
every number as the shortest text that reads back to the same double; each
the other way is refused (fuzzylite and MATLAB compute different things from
the same constructs). For fuzzc's own semantics:
  --to fll  fuzzylite 6's FLL: each output term becomes one rule whose
            antecedent joins that term's rules with 'or' (Maximum), so
            fuzzylite's Takagi-Sugeno average over rules equals fuzzc's average
            over terms (with aggregation sum, one rule per rule). fuzzylite
            treats activations below its tolerance (1e-6 by default) as 0, so its
            outputs can differ from fuzzc's by up to about 1e-5.
  --to fis  MATLAB's FIS (Sugeno, constant outputs), as MATLAB and Octave's
            fuzzy-logic-toolkit read it: one rule per rule; AggMethod combines
            the rules that conclude one value, which is fuzzc's meaning when an
            output's values are distinct (fuzzc refuses otherwise, unless
            aggregation is sum). Each input's Range holds every breakpoint, and
            shoulders become trapezoids reaching past it; FIS tools take inputs
            only inside the Range (clip them: fuzzc's memberships are constant
            beyond it). FIS has no default value: where no rule fires,
            Octave's toolkit stops with an error. With several outputs MATLAB
            divides each output's average by every rule's firing strength, so
            its values differ from fuzzc's (Octave's do not): a warning, and
            a comment in the file, say so.
'-o -' writes to standard output; OUT is replaced only once complete.
)";


int run_export(Args args) {
  const CommandLine line("export", args, {"--to", "-o"});
  const std::string rules = line.file();
  const std::string name = line.value("--to");
  const std::string out_path = line.value("-o");
  if (name != "fll" && name != "fis")
    throw UsageError(name.empty() ? "export: give the format with --to fll or --to fis"
                                  : fmt::format("export: unknown format '{}'; fll and fis are supported", name));
  if (out_path.empty()) throw UsageError("export: name the output with -o OUT");
  try {
    const fuzzy::System system = load_system(rules);
    fuzzy::write_atomically(out_path, name == "fll" ? fuzzy::export_fll(system) : fuzzy::export_fis(system));
    if (name == "fis")
      for (const std::string& w : fuzzy::fis_export_warnings(system)) fmt::print(stderr, "{}: warning: {}\n", rules, w);
  } catch (const fuzzy::ExportError& e) {
    fmt::print(stderr, "{}: error: cannot export to {}: {}\n", rules, name, e.what());
    return exit_bad_input;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  }
  return exit_ok;
}

}  // namespace fuzzc
