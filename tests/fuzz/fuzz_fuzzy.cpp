// libFuzzer target: any bytes through the whole front end and every evaluator.
// Parsing and lowering must never crash, hang or leak; a file that parses must
// format into text that parses and formats to itself; for a file that loads,
// the compiled evaluator must equal the interpreter bit for bit, and the header
// generator must either write a header or refuse with CodegenError; a file
// under `semantics fuzzylite` or `matlab` goes through fuzz::exercise and its
// tool's format and back.
//
//   see tests/fuzz/README.md for the build and run commands

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "exercise.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void check_formatting(const fuzzy::dsl::ast::File& file, const fuzzy::dsl::Source& source) {
  const fuzzy::dsl::Source once{source.name, fuzzy::dsl::formatted(file, source)};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto reparsed = fuzzy::dsl::parse(once, diagnostics);
  if (!reparsed || fuzzy::dsl::formatted(*reparsed, once) != once.text || reparsed->comments.size() != file.comments.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzzy::dsl::Source source{"fuzz.fuzzy", std::string(reinterpret_cast<const char*>(data), size)};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto file = fuzzy::dsl::parse(source, diagnostics);
  if (file) check_formatting(*file, source);
  if (file && file->semantics) {
    // A fuzzylite or MATLAB system: it must lower or refuse, evaluate and import
    // without fault, and export to its tool's format and back to the same system.
    const auto system = fuzzy::dsl::lower_system(*file, source, diagnostics);
    (void)fuzzy::dsl::format(source, diagnostics);
    if (!system || !fuzz::exercise(*system)) return 0;
    fuzzy::dsl::Diagnostics again;
    const bool matlab = system->semantics == fuzzy::Semantics::matlab;
    std::string exported;
    try {
      exported = matlab ? fuzzy::export_fis(*system) : fuzzy::export_fll(*system);
    } catch (const fuzzy::ExportError&) {
      return 0;  // what the format cannot hold (a FIS samples 101 points), refused
    }
    const auto back = matlab ? fuzzy::dsl::read_fis({"fuzz.fis", exported}, again) : fuzzy::dsl::read_fll({"fuzz.fll", exported}, again);
    if (!back || !fuzzy::same_meaning(*back, *system)) std::abort();
    return 0;
  }
  const auto model = file ? fuzzy::dsl::lower(*file, source, diagnostics) : std::nullopt;
  (void)fuzzy::dsl::format(source, diagnostics);  // printing a diagnostic must not crash either
  if (!model || model->inputs.size() > 64 || model->blocks.at(0).rules.size() > 4096) return 0;

  const auto program = fuzzy::compile(*model);
  fuzzy::Evaluator evaluator(program);
  // The IR as lowered, before its passes, run instruction by instruction.
  const auto lowered = fuzzy::lower(*model);
  fuzzy::ProgramState lowered_state = fuzzy::initial_state(lowered);
  std::vector<double> slots;
  // Inputs from the file's own breakpoints, a little off them, and the special values.
  const double specials[] = {0.0, -0.0, 1e300, -1e300, INFINITY, -INFINITY, NAN};
  std::vector<double> x(model->inputs.size()), expected, got(model->outputs.size());
  const fuzzy::System system = *model;
  fuzzy::SystemState state = fuzzy::initial_state(system);
  fuzzy::SystemTrace trace;
  for (std::size_t round = 0; round < 12; ++round) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& terms = model->inputs[i].terms;
      const auto& bp = terms[(round + i) % terms.size()].parameters;
      x[i] = round < 5 ? (bp.empty() ? 0.0 : bp[round % bp.size()] * (1 + 1e-9 * static_cast<double>(round)))
                       : specials[(round + i) % 7];
    }
    fuzzy::evaluate(system, x, state, trace);
    evaluator.evaluate(x, got);
    fuzzy::evaluate(lowered, x, lowered_state, slots);
    for (std::size_t o = 0; o < got.size(); ++o)
      if (!same_bits(got[o], trace.outputs[o]) || !same_bits(lowered_state.values[o], trace.outputs[o])) std::abort();
  }
  try {
    (void)fuzzy::generate_header(program, fuzzy::CodegenOptions{"", "double", "fuzz"});
  } catch (const fuzzy::CodegenError&) {
  }
  return 0;
}
