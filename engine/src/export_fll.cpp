#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

std::string antecedent(const Model& model, const Rule& rule) {
  std::string out;
  for (std::size_t i = 0; i < rule.conditions.size(); ++i)
    if (rule.conditions[i] != any_term)
      out += fmt::format("{}{} is {}", out.empty() ? "" : " and ", model.inputs[i].name, model.inputs[i].terms[rule.conditions[i]].name);
  return out;
}

}  // namespace

std::string export_fll(const Model& model) {
  std::string out = fmt::format("# Exported by fuzzc from {}.\nEngine: {}\n", model.source, model.system);
  for (const auto& input : model.inputs) {
    const Range range = extent(input);
    out += fmt::format("InputVariable: {}\n  enabled: true\n  range: {} {}\n  lock-range: false\n", input.name, shortest(range.low),
                       shortest(range.high));
    for (const auto& t : input.terms) {
      const ShapeSpec& spec = shape_specs[t.shape];
      out += fmt::format("  term: {} {}", t.name, spec.fll_class);
      for (std::size_t k = 0; k < spec.arity; ++k) out += fmt::format(" {}", shortest(t.breakpoints[spec.fll_order[k]]));
      out += '\n';
    }
  }
  for (const auto& output : model.outputs) {
    double low = INFINITY, high = -INFINITY;
    for (const auto& t : output.terms) low = std::min(low, t.value), high = std::max(high, t.value);
    out += fmt::format(
        "OutputVariable: {}\n  enabled: true\n  range: {} {}\n  lock-range: false\n  aggregation: none\n  defuzzifier: {}\n"
        "  default: {}\n  lock-previous: false\n",
        output.name, shortest(low), shortest(high), defuzzifier_specs[model.operators.defuzzifier].fll,
        std::isnan(output.default_value) ? std::string("nan") : shortest(output.default_value));
    for (const auto& t : output.terms) out += fmt::format("  term: {} Constant {}\n", t.name, shortest(t.value));
  }
  const std::string_view disjunction = aggregation_specs[model.operators.aggregation].fll_disjunction;
  out += fmt::format("RuleBlock: rules\n  enabled: true\n  conjunction: {}\n  disjunction: {}\n  implication: none\n  activation: General\n",
                     conjunction_specs[model.operators.conjunction].fll, disjunction.empty() ? "none" : disjunction);
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& output = model.outputs[o];
    for (std::size_t t = 0; t < output.terms.size(); ++t) {
      std::vector<std::string> antecedents;
      for (const auto& rule : model.rules)
        if (rule.output == o && rule.term == t) antecedents.push_back(antecedent(model, rule));
      if (antecedents.empty()) continue;
      const std::string conclusion = fmt::format(" then {} is {}\n", output.name, output.terms[t].name);
      if (disjunction.empty()) {
        for (const auto& a : antecedents) out += fmt::format("  rule: if {}{}", a, conclusion);
        continue;
      }
      std::string joined;
      for (const auto& a : antecedents) joined += fmt::format("{}({})", joined.empty() ? "" : " or ", a);
      out += fmt::format("  rule: if {}{}", joined, conclusion);
    }
  }
  return out;
}

}  // namespace fuzzy
