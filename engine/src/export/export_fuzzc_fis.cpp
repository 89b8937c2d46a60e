// A System in fuzzc's semantics as a MATLAB FIS (see export_fis in fuzzy/engine/export.hpp).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzc_fis.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

/// A Sugeno FIS combines singletons that stand at one value before it
/// averages; with sum that is still fuzzc's meaning, with max only when an
/// output's values are distinct.
void require_distinct_values(const System& system, const Operators& operators) {
  if (aggregation_specs[operators.aggregation].keyword == "sum") return;
  for (const auto& output : system.outputs)
    for (std::size_t a = 0; a < output.terms.size(); ++a)
      for (std::size_t b = a + 1; b < output.terms.size(); ++b)
        if (output.terms[a].parameters[0] == output.terms[b].parameters[0])
          throw ExportError(fmt::format(
              "output '{}': terms '{}' and '{}' are both {}, and a FIS merges them before averaging (with aggregation {}, fuzzc "
              "counts each); give them distinct values to export to FIS",
              output.name, output.terms[a].name, output.terms[b].name, shortest(output.terms[a].parameters[0]),
              aggregation_specs[operators.aggregation].keyword));
}

}  // namespace

std::vector<std::string> fis_export_warnings(const System& system) {
  if (system.semantics != Semantics::fuzzc || system.outputs.size() < 2) return {};
  // A fuzzc rule concludes one output; MATLAB's Sugeno average counts it in every output's divisor.
  return {"MATLAB divides each output's Sugeno average by the firing strength of every rule, also of the rules that conclude "
          "another output (MathWorks' fis.c; Octave's toolkit divides by the output's own rules): in MATLAB each output is fuzzc's "
          "value scaled by the share of the firing strength its own rules hold, in Octave it is fuzzc's value"};
}

std::string export_fuzzc_fis(const System& system) {
  const Operators operators = fuzzc_operators(system);
  require_distinct_values(system, operators);
  const std::vector<SystemRule>& rules = system.blocks.front().rules;
  std::string out = fmt::format(
      "% Exported by fuzzc from {}: a Sugeno FIS with one rule per fuzzc rule.\n"
      "% Each input's Range holds every breakpoint; fuzzc's memberships are constant beyond it,\n"
      "% so a tool that clips inputs to the Range computes fuzzc's memberships.\n",
      system.source);
  for (const std::string& w : fis_export_warnings(system)) out += "% Warning: " + w + "\n";
  for (const auto& output : system.outputs)
    if (!std::isnan(output.default_value))
      out += fmt::format("% '{}' is {} in fuzzc where no rule fires; FIS has no default value.\n", output.name,
                         shortest(output.default_value));
  out += fmt::format(
      "\n[System]\nName='{}'\nType='sugeno'\nVersion=2.0\nNumInputs={}\nNumOutputs={}\nNumRules={}\nAndMethod='{}'\n"
      "OrMethod='max'\nImpMethod='prod'\nAggMethod='{}'\nDefuzzMethod='{}'\n",
      system.name, system.inputs.size(), system.outputs.size(), rules.size(), conjunction_specs[operators.conjunction].fis,
      aggregation_specs[operators.aggregation].fis, defuzzifier_specs[operators.defuzzifier].fis);
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const auto& input = system.inputs[i];
    const Range range = fuzzc_extent(input);
    out += fmt::format("\n[Input{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", i + 1, input.name, shortest(range.low),
                       shortest(range.high), input.terms.size());
    for (std::size_t t = 0; t < input.terms.size(); ++t) {
      const FuzzcShape shape = fuzzc_shape(input.terms[t]);
      const FisShape mf = shape_specs[shape.shape].fis(shape.breakpoints, range.low, range.high);
      std::vector<std::string> parameters;
      for (std::size_t k = 0; k < mf.count; ++k) parameters.push_back(shortest(mf.parameters[k]));
      out += fmt::format("MF{}='{}':'{}',[{}]\n", t + 1, input.terms[t].name, mf.type, fmt::join(parameters, " "));
    }
  }
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const auto& output = system.outputs[o];
    double low = INFINITY, high = -INFINITY;
    for (const auto& t : output.terms) low = std::min(low, t.parameters[0]), high = std::max(high, t.parameters[0]);
    out += fmt::format("\n[Output{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", o + 1, output.name, shortest(low), shortest(high),
                       output.terms.size());
    for (std::size_t t = 0; t < output.terms.size(); ++t)
      out += fmt::format("MF{}='{}':'constant',[{}]\n", t + 1, output.terms[t].name, shortest(output.terms[t].parameters[0]));
  }
  // A rule: each input's term number (0: not tested), each output's (0: not
  // concluded), the weight and the connective (1: and).
  out += "\n[Rules]\n";
  for (const auto& rule : rules) {
    std::vector<std::size_t> antecedent(system.inputs.size(), 0), consequent(system.outputs.size(), 0);
    for (const Condition& c : rule.nodes)
      if (c.kind == Condition::Kind::proposition && c.proposition.term != no_term) antecedent[c.proposition.variable] = c.proposition.term + 1;
    consequent[rule.conclusions.front().output] = rule.conclusions.front().term + 1;
    out += fmt::format("{}, {} (1) : 1\n", fmt::join(antecedent, " "), fmt::join(consequent, " "));
  }
  return out;
}

}  // namespace fuzzy
