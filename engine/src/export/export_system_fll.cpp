// A System in fuzzylite's FLL: the reverse of fuzzc's FLL reader, key for key.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

std::string boolean(bool b) { return b ? "true" : "false"; }

template <class Specs>
std::string norm(const Specs& specs, std::size_t index) {
  return index == no_operator ? "none" : std::string(specs[index].keyword);
}

std::string term(const Term& t) {
  const TermSpec& s = term_specs()[t.spec];
  std::string out = fmt::format("  term: {} {}", t.name, s.keyword);
  if (s.arity == TermArity::formula) return out + " " + t.formula.source + "\n";
  for (const double p : t.parameters) out += fmt::format(" {}", number_text(p));
  if (s.height && t.height != 1.0) out += fmt::format(" {}", number_text(t.height));
  return out + "\n";
}

std::string activation(const RuleBlock& b) {
  const ActivationSpec& spec = activation_specs()[b.activation];
  const ActivationParameters& p = b.activation_parameters;
  std::string out(spec.keyword);
  if (spec.parameters == "n") out += fmt::format(" {}", number_text(p.count));
  if (spec.parameters == "n threshold") out += fmt::format(" {} {}", number_text(p.count), number_text(p.threshold));
  if (spec.parameters == "comparison value") out += fmt::format(" {} {}", threshold_comparisons()[p.comparison].keyword, number_text(p.threshold));
  return out;
}

std::string defuzzifier(const Defuzzifier& d) {
  switch (d.family) {
    case Defuzzifier::Family::none: return "none";
    case Defuzzifier::Family::integral: return fmt::format("{} {}", integral_defuzzifier_specs()[d.spec].keyword, d.resolution);
    case Defuzzifier::Family::weighted: break;
    case Defuzzifier::Family::fis: throw ExportError(fmt::format("MATLAB's {} has no FLL equivalent", fis_defuzzifier_specs()[d.spec].keyword));
  }
  return fmt::format("{} {}", weighted_defuzzifier_specs()[d.spec].keyword, weighted_type_names[static_cast<int>(d.type)]);
}

/// A variable of the system: an input or an output, by index.
struct VariableRef {
  bool output;
  std::size_t index;
};

/// Whether a formula of `terms` names the variable `v`.
bool names(const std::vector<Term>& terms, VariableRef v) {
  const auto kind = v.output ? FormulaStep::Kind::output : FormulaStep::Kind::input;
  for (const Term& t : terms)
    for (const FormulaStep& step : t.formula.steps)
      if (step.kind == kind && step.index == v.index) return true;
  return false;
}

/// The order the variables are written in. fuzzylite evaluates a Function term as it reads it,
/// so a formula may name only the variables above it: inputs then outputs, as fuzzylite's own
/// exporter writes them, except that a variable comes only after every variable its formulas
/// name (the first such in that order each time, so the file a reader wrote comes back in its
/// own order). Throws ExportError when formulas name each other round a cycle.
std::vector<VariableRef> declaration_order(const System& system) {
  std::vector<VariableRef> pending, order;
  for (std::size_t i = 0; i < system.inputs.size(); ++i) pending.push_back({false, i});
  for (std::size_t o = 0; o < system.outputs.size(); ++o) pending.push_back({true, o});
  const auto terms = [&](VariableRef v) -> const std::vector<Term>& { return v.output ? system.outputs[v.index].terms : system.inputs[v.index].terms; };
  const auto name = [&](VariableRef v) -> const std::string& { return v.output ? system.outputs[v.index].name : system.inputs[v.index].name; };
  while (!pending.empty()) {
    const auto ready = std::find_if(pending.begin(), pending.end(), [&](VariableRef v) {
      return std::none_of(pending.begin(), pending.end(), [&](VariableRef other) { return names(terms(v), other); });
    });
    if (ready == pending.end()) {
      std::string cycle;
      for (const VariableRef v : pending) cycle += (cycle.empty() ? "'" : ", '") + name(v) + "'";
      throw ExportError(fmt::format("the formulas of {} name each other: fuzzylite reads a formula only after the variables it names", cycle));
    }
    order.push_back(*ready);
    pending.erase(ready);
  }
  return order;
}

std::string input_text(const SystemInput& in) {
  std::string out = fmt::format("InputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n", in.name, boolean(in.enabled), number_text(in.low),
                                number_text(in.high), boolean(in.lock_range));
  for (const auto& t : in.terms) out += term(t);
  return out;
}

std::string output_text(const SystemOutput& o) {
  std::string out = fmt::format(
      "OutputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n  aggregation: {}\n  defuzzifier: {}\n  default: {}\n"
      "  lock-previous: {}\n",
      o.name, boolean(o.enabled), number_text(o.low), number_text(o.high), boolean(o.lock_range), norm(snorm_specs(), o.aggregation),
      defuzzifier(o.defuzzifier), number_text(o.default_value), boolean(o.lock_previous));
  for (const auto& t : o.terms) out += term(t);
  return out;
}

/// `b`'s condition joined to `a`'s with a disjunction: b's nodes after a's, then the `or` of the two roots.
void disjoin(std::vector<Condition>& a, const std::vector<Condition>& b) {
  const std::size_t left = a.size() - 1, offset = a.size();
  for (Condition c : b) {
    if (c.kind != Condition::Kind::proposition) c.left += offset, c.right += offset;
    a.push_back(c);
  }
  a.push_back({Condition::Kind::disjunction, {}, left, a.size() - 1});
}

/// A system in fuzzc's semantics as fuzzylite computes it. fuzzylite's
/// Takagi–Sugeno average runs over rules, fuzzc's over output terms after
/// aggregating their rules: with max aggregation each output term becomes one
/// rule whose antecedent joins its rules with `or` (Maximum), with sum one rule
/// per rule, grouped by term. Inputs range over their extent, outputs over
/// their values. fuzzylite then computes fuzzc's value, except that it treats
/// activations below its tolerance (1e-6 by default) as 0.
System fuzzylite_equivalent(const System& fuzzc) {
  System s = fuzzc;
  s.semantics = Semantics::fuzzylite;
  s.tolerance = Tolerance{};
  for (SystemInput& in : s.inputs) {
    const Range extent = fuzzc_extent(in);
    in.low = extent.low, in.high = extent.high;
  }
  for (SystemOutput& out : s.outputs) {
    out.low = INFINITY, out.high = -INFINITY;
    for (const Term& t : out.terms) out.low = std::min(out.low, t.parameters[0]), out.high = std::max(out.high, t.parameters[0]);
    out.aggregation = no_operator;
  }
  RuleBlock& block = s.blocks.front();
  block.name = "rules";
  block.disjunction = fuzzc.outputs.empty() ? no_operator : fuzzc.outputs.front().aggregation;
  block.rules.clear();
  for (std::size_t o = 0; o < fuzzc.outputs.size(); ++o)
    for (std::size_t t = 0; t < fuzzc.outputs[o].terms.size(); ++t) {
      SystemRule* joined = nullptr;
      for (const SystemRule& rule : fuzzc.blocks.front().rules) {
        if (rule.conclusions.front().output != o || rule.conclusions.front().term != t) continue;
        if (joined != nullptr && block.disjunction != no_operator) {
          disjoin(joined->nodes, rule.nodes);
          continue;
        }
        joined = &block.rules.emplace_back(rule);
      }
    }
  for (SystemRule& rule : block.rules) rule.text = rule_text(s, rule, Grouping::every);
  return s;
}

}  // namespace

std::string export_fll(const System& system) {
  if (system.semantics == Semantics::fuzzc) return export_fll(fuzzylite_equivalent(system));
  // Its tolerance, sample grid, defuzzifiers and no-rule-fired default are MATLAB's, not fuzzylite's.
  if (system.semantics == Semantics::matlab)
    throw ExportError(fmt::format("{} means what MATLAB's evalfis computes, which an FLL file cannot say; export it to FIS instead", system.source));
  std::string out = fmt::format("# Exported by fuzzc from {}.\nEngine: {}\n", system.source, system.name);
  if (!system.description.empty()) out += "description: " + system.description + "\n";
  for (const VariableRef v : declaration_order(system))
    out += v.output ? output_text(system.outputs[v.index]) : input_text(system.inputs[v.index]);
  for (const auto& b : system.blocks) {
    out += fmt::format("RuleBlock: {}\n  enabled: {}\n  conjunction: {}\n  disjunction: {}\n  implication: {}\n  activation: {}\n", b.name,
                       boolean(b.enabled), norm(tnorm_specs(), b.conjunction), norm(snorm_specs(), b.disjunction),
                       norm(tnorm_specs(), b.implication), activation(b));
    for (const auto& r : b.rules) {
      // Fully parenthesised: fuzzylite reads the same tree whatever its precedences.
      out += fmt::format("  rule: {}\n", rule_text(system, r, Grouping::every));
    }
  }
  return out;
}

}  // namespace fuzzy
