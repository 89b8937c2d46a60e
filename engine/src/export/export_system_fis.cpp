// A System in MATLAB's semantics (read from a FIS, or a .fuzzy file under
// `semantics matlab`) written back as a FIS, key for key as writefis writes
// them; reading it back gives the same system.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fuzzc_fis.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/fis_names.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

std::string norm_name(std::span<const FisNorm> names, std::span<const NormSpec> specs, std::size_t index, std::string_view unused) {
  if (index == no_operator) return std::string(unused);  // evalfis reads it and the rules never use it
  for (const FisNorm& n : names)
    if (n.norm == specs[index].keyword) return std::string(n.fis);
  throw ExportError(fmt::format("{} has no FIS name", specs[index].keyword));
}

std::string term_line(std::size_t k, const Term& t) {
  const FisTerm* entry = fis_term_of(term_specs()[t.spec].keyword);
  if (entry == nullptr) throw ExportError(fmt::format("term '{}' is a {}, which has no MATLAB membership function", t.name, term_specs()[t.spec].keyword));
  std::vector<std::string> numbers;
  for (const double x : fis_parameters(*entry, t.parameters)) numbers.push_back(number_text(x));
  return fmt::format("MF{}='{}':'{}',[{}]\n", k + 1, t.name, entry->fis, fmt::join(numbers, " "));
}

/// Octave's hedge code h for an exponent the System applies: μ^h in an
/// antecedent, d^(1/h) in a Sugeno consequent (`inverse`); h is 0.1 to 9.9 in
/// tenths, and must give back exactly the exponent the FIS reader computes.
double octave_code(double applied, bool inverse, const std::string& rule) {
  const double h = std::round((inverse ? 1 / applied : applied) * 10) / 10;
  if (h < 0.1 || h > 9.9 || (inverse ? 1 / h : h) != applied)
    throw ExportError(fmt::format("{}: the hedge ^{} has no FIS code (Octave's codes give exponents 0.1 to 9.9 in tenths)", rule, number_text(applied)));
  return h;
}

/// A rule code: the term's number, Octave's hedge h as the fraction h/10, negative for NOT.
std::string code(std::size_t term, bool negated, double h) {
  std::string number = fmt::format("{}", term + 1);
  if (h != 0) number += fmt::format(".{:02}", static_cast<int>(std::round(h * 10)));
  return negated ? "-" + number : number;
}

struct Hedges {
  bool negated = false;
  double exponent = 0;  ///< 0: none
};

Hedges hedges_of(const std::vector<Hedge>& hedges, const std::string& rule) {
  Hedges out;
  for (const Hedge& h : hedges) {
    const auto& spec = hedge_specs()[h.spec];
    if (spec.replaces_term) continue;  // `any`: code 0
    if (spec.keyword == "not" && !out.negated && out.exponent == 0) out.negated = true;
    else if (spec.takes_exponent) out.exponent = h.exponent;
    else throw ExportError(fmt::format("{}: hedge '{}' has no FIS code", rule, spec.keyword));
  }
  return out;
}

std::string rule_line(const System& system, const SystemRule& rule) {
  const std::string where = rule.origin.empty() ? rule.text : rule.origin;
  std::vector<std::string> antecedent(system.inputs.size(), "0"), consequent(system.outputs.size(), "0");
  bool disjunction = false, every_any = true;
  for (const Condition& c : rule.nodes) {
    if (c.kind != Condition::Kind::proposition) {
      disjunction = c.kind == Condition::Kind::disjunction;
      continue;
    }
    const Proposition& p = c.proposition;
    const Hedges h = hedges_of(p.hedges, where);
    if (p.term == no_term) {
      if (h.exponent != 0) throw ExportError(fmt::format("{}: 'any' takes no hedge in a FIS", where));
      continue;  // code 0: AND folds a 1 in, OR a 0; the all-`any` rules are below
    }
    every_any = false;
    antecedent[p.variable] = code(p.term, h.negated, h.exponent == 0 ? 0 : octave_code(h.exponent, false, where));
  }
  bool connection_or = disjunction;
  if (every_any) {
    // `x is any` (fires fully) is AND over no input; `x is not any` (never) is OR over none.
    connection_or = !rule.nodes.back().proposition.hedges.empty() && hedges_of(rule.nodes.back().proposition.hedges, where).negated;
  } else if (disjunction && std::any_of(rule.nodes.begin(), rule.nodes.end(), [](const Condition& c) {
               return c.kind == Condition::Kind::proposition && c.proposition.term == no_term;
             })) {
    throw ExportError(fmt::format("{}: 'any' in an 'or' has no FIS code (code 0 counts as 0 there)", where));
  }
  for (const Conclusion& c : rule.conclusions) {
    const Hedges h = hedges_of(c.hedges, where);
    consequent[c.output] = code(c.term, h.negated, h.exponent == 0 ? 0 : octave_code(h.exponent, true, where));
  }
  return fmt::format("{}, {} ({}) : {}\n", fmt::join(antecedent, " "), fmt::join(consequent, " "), number_text(rule.weight), connection_or ? 2 : 1);
}

}  // namespace

std::string export_fis(const System& system) {
  if (system.semantics == Semantics::fuzzc) return export_fuzzc_fis(system);
  if (system.semantics != Semantics::matlab)
    throw ExportError(fmt::format("{} means what fuzzylite computes, which a FIS cannot say (its sampling, tolerance and defaults are MATLAB's); "
                                  "export it to FLL instead",
                                  system.source));
  if (system.blocks.size() != 1) throw ExportError("a FIS has one rule block");
  const RuleBlock& block = system.blocks.front();
  const SystemOutput* first = system.outputs.empty() ? nullptr : &system.outputs.front();
  const bool mamdani = first != nullptr && first->defuzzifier.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[first->defuzzifier.spec].defuzzify;
  for (const auto& out : system.outputs)
    if (out.defuzzifier.family != Defuzzifier::Family::fis || out.defuzzifier != first->defuzzifier || out.aggregation != first->aggregation)
      throw ExportError(fmt::format("output '{}': a FIS has one MATLAB defuzzifier and aggregation for all its outputs", out.name));
  if (mamdani && first->defuzzifier.resolution != 101)
    throw ExportError(fmt::format("a FIS samples its outputs at 101 points, not {} (MATLAB's evalfisOptions sets that, not the file)",
                                  first->defuzzifier.resolution));
  std::size_t rules = block.rules.size();
  std::string out = fmt::format(
      "% Exported by fuzzc from {}.\n\n[System]\nName='{}'\nType='{}'\nVersion=2.0\nNumInputs={}\nNumOutputs={}\nNumRules={}\n"
      "AndMethod='{}'\nOrMethod='{}'\n",
      system.source, system.name, mamdani ? "mamdani" : "sugeno", system.inputs.size(), system.outputs.size(), rules,
      norm_name(fis_tnorms(), tnorm_specs(), block.conjunction, "min"), norm_name(fis_snorms(), snorm_specs(), block.disjunction, "max"));
  // A Sugeno FIS may leave out the two evalfis ignores there.
  const std::size_t aggregation = first ? first->aggregation : no_operator;
  if (mamdani || block.implication != no_operator) out += fmt::format("ImpMethod='{}'\n", norm_name(fis_tnorms(), tnorm_specs(), block.implication, "min"));
  if (mamdani || aggregation != no_operator) out += fmt::format("AggMethod='{}'\n", norm_name(fis_snorms(), snorm_specs(), aggregation, "max"));
  out += fmt::format("DefuzzMethod='{}'\n", first ? fis_defuzzifier_specs()[first->defuzzifier.spec].keyword : "centroid");
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const auto& in = system.inputs[i];
    out += fmt::format("\n[Input{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", i + 1, in.name, number_text(in.low), number_text(in.high), in.terms.size());
    for (std::size_t t = 0; t < in.terms.size(); ++t) out += term_line(t, in.terms[t]);
  }
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const auto& output = system.outputs[o];
    out += fmt::format("\n[Output{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}\n", o + 1, output.name, number_text(output.low), number_text(output.high),
                       output.terms.size());
    for (std::size_t t = 0; t < output.terms.size(); ++t) out += term_line(t, output.terms[t]);
  }
  out += "\n[Rules]\n";
  for (const auto& rule : block.rules) out += rule_line(system, rule);
  return out;
}

}  // namespace fuzzy
