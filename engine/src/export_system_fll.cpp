// A System in fuzzylite's FLL: the reverse of fuzzc's FLL reader, key for key.

#include <fmt/format.h>

#include <cmath>

#include "fuzzy/engine/export.hpp"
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

}  // namespace

std::string export_fll(const System& system) {
  // Its tolerance, sample grid, defuzzifiers and no-rule-fired default are MATLAB's, not fuzzylite's.
  if (system.semantics == Semantics::matlab)
    throw ExportError(fmt::format("{} means what MATLAB's evalfis computes, which an FLL file cannot say; export it to FIS instead", system.source));
  std::string out = fmt::format("# Exported by fuzzc from {}.\nEngine: {}\n", system.source, system.name);
  if (!system.description.empty()) out += "description: " + system.description + "\n";
  for (const auto& in : system.inputs) {
    out += fmt::format("InputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n", in.name, boolean(in.enabled), number_text(in.low),
                       number_text(in.high), boolean(in.lock_range));
    for (const auto& t : in.terms) out += term(t);
  }
  for (const auto& o : system.outputs) {
    out += fmt::format(
        "OutputVariable: {}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n  aggregation: {}\n  defuzzifier: {}\n  default: {}\n"
        "  lock-previous: {}\n",
        o.name, boolean(o.enabled), number_text(o.low), number_text(o.high), boolean(o.lock_range), norm(snorm_specs(), o.aggregation),
        defuzzifier(o.defuzzifier), number_text(o.default_value), boolean(o.lock_previous));
    for (const auto& t : o.terms) out += term(t);
  }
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
