// A System in fuzzylite's FLL: the reverse of fuzzc's FLL reader, key for key.

#include <fmt/format.h>

#include <cmath>

#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return shortest(x);
}

std::string boolean(bool b) { return b ? "true" : "false"; }

template <class Specs>
std::string norm(const Specs& specs, std::size_t index) {
  return index == no_operator ? "none" : std::string(specs[index].keyword);
}

std::string term(const Term& t) {
  const TermSpec& s = term_specs()[t.spec];
  std::string out = fmt::format("  term: {} {}", t.name, s.keyword);
  if (s.arity == TermArity::formula) return out + " " + t.formula.source + "\n";
  for (const double p : t.parameters) out += fmt::format(" {}", number(p));
  if (s.height && t.height != 1.0) out += fmt::format(" {}", number(t.height));
  return out + "\n";
}

/// Fully parenthesised: fuzzylite reads the same tree whatever its precedences.
std::string condition(const System& system, const SystemRule& rule, std::size_t node) {
  const Condition& c = rule.nodes[node];
  if (c.kind == Condition::Kind::proposition) return proposition_text(system, c.proposition);
  const auto operand = [&](std::size_t n) {
    const std::string text = condition(system, rule, n);
    return rule.nodes[n].kind == Condition::Kind::proposition ? text : "(" + text + ")";
  };
  return operand(c.left) + (c.kind == Condition::Kind::conjunction ? " and " : " or ") + operand(c.right);
}

std::string activation(const RuleBlock& b) {
  const ActivationSpec& spec = activation_specs()[b.activation];
  const ActivationParameters& p = b.activation_parameters;
  std::string out(spec.keyword);
  if (spec.parameters == "n") out += fmt::format(" {}", number(p.count));
  if (spec.parameters == "n threshold") out += fmt::format(" {} {}", number(p.count), number(p.threshold));
  if (spec.parameters == "comparison value") out += fmt::format(" {} {}", threshold_comparisons()[p.comparison].keyword, number(p.threshold));
  return out;
}

std::string defuzzifier(const Defuzzifier& d) {
  switch (d.family) {
    case Defuzzifier::Family::none: return "none";
    case Defuzzifier::Family::integral: return fmt::format("{} {}", integral_defuzzifier_specs()[d.spec].keyword, d.resolution);
    case Defuzzifier::Family::weighted: break;
  }
  return fmt::format("{} {}", weighted_defuzzifier_specs()[d.spec].keyword, weighted_type_names[static_cast<int>(d.type)]);
}

}  // namespace

std::string export_fll(const System& system) {
  std::string out = fmt::format("# Exported by fuzzc from {}.\nEngine: {}\n", system.source, system.name);
  if (!system.description.empty()) out += "description: " + system.description + "\n";
  for (const auto& in : system.inputs) {
    out += fmt::format("InputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n", in.name, boolean(in.enabled), number(in.low),
                       number(in.high), boolean(in.lock_range));
    for (const auto& t : in.terms) out += term(t);
  }
  for (const auto& o : system.outputs) {
    out += fmt::format(
        "OutputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n  aggregation: {}\n  defuzzifier: {}\n  default: {}\n"
        "  lock-previous: {}\n",
        o.name, boolean(o.enabled), number(o.low), number(o.high), boolean(o.lock_range), norm(snorm_specs(), o.aggregation),
        defuzzifier(o.defuzzifier), number(o.default_value), boolean(o.lock_previous));
    for (const auto& t : o.terms) out += term(t);
  }
  for (const auto& b : system.blocks) {
    out += fmt::format("RuleBlock: {}\n  enabled: {}\n  conjunction: {}\n  disjunction: {}\n  implication: {}\n  activation: {}\n", b.name,
                       boolean(b.enabled), norm(tnorm_specs(), b.conjunction), norm(snorm_specs(), b.disjunction),
                       norm(tnorm_specs(), b.implication), activation(b));
    for (const auto& r : b.rules) {
      out += "  rule: if " + condition(system, r, r.nodes.size() - 1) + " then ";
      for (std::size_t k = 0; k < r.conclusions.size(); ++k) out += (k == 0 ? "" : " and ") + conclusion_text(system, r.conclusions[k]);
      if (r.weight != 1.0) out += " with " + number(r.weight);
      out += "\n";
    }
  }
  return out;
}

}  // namespace fuzzy
