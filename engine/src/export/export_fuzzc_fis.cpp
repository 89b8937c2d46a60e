#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

/// A Sugeno FIS combines singletons that stand at one value before it
/// averages; with sum that is still fuzzc's meaning, with max only when an
/// output's values are distinct.
void require_distinct_values(const Model& model) {
  if (aggregation_specs[model.operators.aggregation].keyword == "sum") return;
  for (const auto& output : model.outputs)
    for (std::size_t a = 0; a < output.terms.size(); ++a)
      for (std::size_t b = a + 1; b < output.terms.size(); ++b)
        if (output.terms[a].value == output.terms[b].value)
          throw ExportError(fmt::format(
              "output '{}': terms '{}' and '{}' are both {}, and a FIS merges them before averaging (with aggregation {}, fuzzc "
              "counts each); give them distinct values to export to FIS",
              output.name, output.terms[a].name, output.terms[b].name, shortest(output.terms[a].value),
              aggregation_specs[model.operators.aggregation].keyword));
}

}  // namespace

std::string export_fis(const Model& model) {
  require_distinct_values(model);
  std::string out = fmt::format(
      "% Exported by fuzzc from {}: a Sugeno FIS with one rule per fuzzc rule.\n"
      "% Each input's Range holds every breakpoint; fuzzc's memberships are constant beyond it,\n"
      "% so a tool that clips inputs to the Range computes fuzzc's values.\n",
      model.source);
  for (const auto& output : model.outputs)
    if (!std::isnan(output.default_value))
      out += fmt::format("% '{}' is {} in fuzzc where no rule fires; FIS has no default value.\n", output.name,
                         shortest(output.default_value));
  out += fmt::format(
      "\n[System]\nName='{}'\nType='sugeno'\nVersion=2.0\nNumInputs={}\nNumOutputs={}\nNumRules={}\nAndMethod='{}'\n"
      "OrMethod='max'\nImpMethod='prod'\nAggMethod='{}'\nDefuzzMethod='{}'\n",
      model.system, model.inputs.size(), model.outputs.size(), model.rules.size(), conjunction_specs[model.operators.conjunction].fis,
      aggregation_specs[model.operators.aggregation].fis, defuzzifier_specs[model.operators.defuzzifier].fis);
  for (std::size_t i = 0; i < model.inputs.size(); ++i) {
    const auto& input = model.inputs[i];
    const Range range = extent(input);
    out += fmt::format("\n[Input{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", i + 1, input.name, shortest(range.low),
                       shortest(range.high), input.terms.size());
    for (std::size_t t = 0; t < input.terms.size(); ++t) {
      const auto& term = input.terms[t];
      const FisShape mf = shape_specs[term.shape].fis(term.breakpoints, range.low, range.high);
      std::vector<std::string> parameters;
      for (std::size_t k = 0; k < mf.count; ++k) parameters.push_back(shortest(mf.parameters[k]));
      out += fmt::format("MF{}='{}':'{}',[{}]\n", t + 1, term.name, mf.type, fmt::join(parameters, " "));
    }
  }
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& output = model.outputs[o];
    double low = INFINITY, high = -INFINITY;
    for (const auto& t : output.terms) low = std::min(low, t.value), high = std::max(high, t.value);
    out += fmt::format("\n[Output{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", o + 1, output.name, shortest(low), shortest(high),
                       output.terms.size());
    for (std::size_t t = 0; t < output.terms.size(); ++t)
      out += fmt::format("MF{}='{}':'constant',[{}]\n", t + 1, output.terms[t].name, shortest(output.terms[t].value));
  }
  // A rule: each input's term number (0: not tested), each output's (0: not
  // concluded), the weight and the connective (1: and).
  out += "\n[Rules]\n";
  for (const auto& rule : model.rules) {
    std::vector<std::size_t> antecedent, consequent(model.outputs.size(), 0);
    for (const std::size_t c : rule.conditions) antecedent.push_back(c == any_term ? 0 : c + 1);
    consequent[rule.output] = rule.term + 1;
    out += fmt::format("{}, {} (1) : 1\n", fmt::join(antecedent, " "), fmt::join(consequent, " "));
  }
  return out;
}

}  // namespace fuzzy
