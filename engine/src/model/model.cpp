#include "fuzzy/engine/model.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzy/engine/spec_list.hpp"

namespace fuzzy {

Range extent(const InputVariable& input) {
  Range range = input.range.value_or(Range{INFINITY, -INFINITY});
  for (const auto& t : input.terms)
    for (const double b : t.breakpoints) range.low = std::min(range.low, b), range.high = std::max(range.high, b);
  return range;
}

std::optional<std::size_t> Model::input_index(std::string_view name) const noexcept {
  return index_by_name(inputs, name);
}

std::optional<std::size_t> Model::output_index(std::string_view name) const noexcept {
  return index_by_name(outputs, name);
}

System to_system(const Model& model) {
  System system;
  system.name = model.system;
  system.source = model.source;
  system.semantics = Semantics::fuzzc;
  system.tolerance.epsilon = 0.0;
  const auto spec_of = [](std::string_view keyword) { return *find_spec(term_specs(), keyword); };
  for (const InputVariable& in : model.inputs) {
    SystemInput& s = system.inputs.emplace_back();
    s.name = in.name, s.unit = in.unit, s.origin = in.origin;
    if (in.range) s.low = in.range->low, s.high = in.range->high;
    for (const InputTerm& t : in.terms) {
      const ShapeSpec& shape = shape_specs[t.shape];
      Term& term = s.terms.emplace_back();
      term.name = t.name;
      term.spec = spec_of(shape.fll_class);
      for (std::size_t k = 0; k < shape.arity; ++k) term.parameters.push_back(t.breakpoints[shape.fll_order[k]]);
    }
  }
  const std::string_view disjunction = aggregation_specs[model.operators.aggregation].fll_disjunction;
  const std::size_t aggregation = disjunction.empty() ? no_operator : *find_spec(snorm_specs(), disjunction);
  const std::string_view weighted = defuzzifier_specs[model.operators.defuzzifier].fll;
  for (const OutputVariable& out : model.outputs) {
    SystemOutput& s = system.outputs.emplace_back();
    s.name = out.name, s.unit = out.unit, s.origin = out.origin;
    s.default_value = out.default_value;
    s.aggregation = aggregation;
    s.defuzzifier.family = Defuzzifier::Family::weighted;
    s.defuzzifier.spec = *find_spec(weighted_defuzzifier_specs(), weighted.substr(0, weighted.find(' ')));
    s.defuzzifier.type = WeightedType::takagi_sugeno;
    for (const OutputTerm& t : out.terms) {
      Term& term = s.terms.emplace_back();
      term.name = t.name;
      term.spec = spec_of("Constant");
      term.parameters = {t.value};
    }
  }
  RuleBlock& block = system.blocks.emplace_back();
  block.conjunction = *find_spec(tnorm_specs(), conjunction_specs[model.operators.conjunction].fll);
  for (const Rule& r : model.rules) {
    SystemRule& rule = block.rules.emplace_back();
    rule.origin = r.origin.substr(0, r.origin.find(": "));  // "line 72, Table 6": the text says the rest
    for (std::size_t i = 0; i < r.conditions.size(); ++i) {
      if (r.conditions[i] == any_term) continue;
      rule.nodes.push_back({Condition::Kind::proposition, {false, i, r.conditions[i], {}}});
      if (rule.nodes.size() > 1)
        rule.nodes.push_back({Condition::Kind::conjunction, {}, rule.nodes.size() == 2 ? 0 : rule.nodes.size() - 2, rule.nodes.size() - 1});
    }
    if (rule.nodes.empty()) rule.nodes.push_back({Condition::Kind::proposition, {false, 0, no_term, {}}});
    rule.conclusions.push_back({r.output, r.term, {}});
    rule.text = rule_text(system, rule, Grouping::needed);
  }
  return system;
}

}  // namespace fuzzy
