// fuzzc explain FILE.fuzzy --set NAME=VALUE ...: one evaluation, step by step.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cli.hpp"
#include "fuzzy/dsl/spelling.hpp"
#include "fuzzy/engine/fis_names.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzc {

const std::string_view explain_help = R"(usage: fuzzc explain FILE.fuzzy|FILE.fll|FILE.fis --set INPUT=VALUE ...

Evaluates the rules once, with the reference interpreter, and shows each step:
every input's memberships, the rules that fired with their strengths (strongest
first), each output term's activation (to 6 digits), and the defuzzified value
(in full). Give every input with --set (nan and inf are accepted).

For a fuzzylite system (an .fll file, or 'semantics fuzzylite'), block by
block: the rules in the order they fired, each with its degree after its
weight and the activation method, and under it the value of each of its
propositions with their hedges; then per output the activated terms, the
aggregated set at 11 points across the range (an integrating defuzzifier) or
each term's z (a weighted one), and the value. Evaluated once, from a fresh
state (lock-previous has no last value). A MATLAB FIS (.fis) is shown the
same way, in one block, with MATLAB's names for its methods.
)";
namespace {

std::string unit_of(const std::string& unit) { return unit.empty() ? "" : fmt::format(" [{}]", unit); }

std::string number(double x) { return fmt::format("{:.6g}", x); }

/// fuzzc's semantics: each term's activation, then the average over the terms.
void explain_by_term(const fuzzy::System& system, std::size_t o, std::span<const fuzzy::Activated> activated, double value,
                     const std::string& aggregation) {
  const auto& out = system.outputs[o];
  fmt::print("\n{}{}: activations ({})\n", out.name, unit_of(out.unit), aggregation);
  for (std::size_t t = 0; t < out.terms.size(); ++t)
    fmt::print("  {:<6} = {:<8} {}\n", out.terms[t].name, fuzzy::shortest(out.terms[t].parameters[0]),
               number(fuzzy::term_activation(out, activated, t, system.tolerance)));
  const bool averages = fuzzy::weighted_defuzzifier_specs()[out.defuzzifier.spec].averages;
  fmt::print("  {} = {} ({})\n", out.name, fuzzy::shortest(value),
             activated.empty() ? "no rule fired: the default"
                               : averages ? "sum(act * value) / sum(act) over the output's terms" : "sum(act * value) over the output's terms");
}

int explain_system(const std::string& path, const CommandLine& line) {
  const fuzzy::System system = load_system(path);
  // Names as the file spells them: fuzzylite's class names in FLL, snake case in .fuzzy.
  const auto spelling = path.ends_with(".fuzzy") ? fuzzy::dsl::Spelling::fuzzy : fuzzy::dsl::Spelling::fll;
  const auto word = [&](std::string_view keyword) { return fuzzy::dsl::spelled(keyword, spelling); };
  // A FIS names its norms as MATLAB (and Octave) do: the first FIS name of the class.
  const bool fis_file = path.ends_with(".fis");
  const bool fuzzc = system.semantics == fuzzy::Semantics::fuzzc;
  const auto norm_name = [&](std::span<const fuzzy::NormSpec> specs, std::span<const fuzzy::FisNorm> fis_names, std::size_t index) {
    if (index == fuzzy::no_operator) return std::string("none");
    if (fis_file)
      for (const fuzzy::FisNorm& n : fis_names)
        if (n.norm == specs[index].keyword) return std::string(n.fis);
    return word(specs[index].keyword);
  };
  // fuzzc's own files name their one conjunction and aggregation as they write them: min, max.
  const fuzzy::Operators fuzzc_ops = fuzzc ? fuzzy::fuzzc_operators(system) : fuzzy::Operators{};
  const auto tnorm_name = [&](std::size_t index) {
    return fuzzc ? std::string(fuzzy::conjunction_specs[fuzzc_ops.conjunction].keyword) : norm_name(fuzzy::tnorm_specs(), fuzzy::fis_tnorms(), index);
  };
  const auto snorm_name = [&](std::size_t index) {
    return fuzzc ? std::string(fuzzy::aggregation_specs[fuzzc_ops.aggregation].keyword) : norm_name(fuzzy::snorm_specs(), fuzzy::fis_snorms(), index);
  };

  const std::vector<double> x = every_input(fuzzy::names_of(system.inputs), system.name, line, "explain");
  fuzzy::SystemState state = fuzzy::initial_state(system);
  fuzzy::SystemTrace trace;
  trace.record_conditions = true;
  fuzzy::evaluate(system, x, state, trace);
  const fuzzy::TermContext context{system.tolerance, trace.inputs, state.values, system.semantics};
  const bool fired_any = std::any_of(trace.fired.begin(), trace.fired.end(), [](const auto& block) { return !block.empty(); });

  fmt::print("inputs\n");
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const auto& in = system.inputs[i];
    std::string terms;
    for (const auto& t : in.terms) terms += fmt::format("  {} {}", t.name, number(t.membership(trace.inputs[i], context)));
    const std::string clamped = trace.inputs[i] != x[i] && !std::isnan(x[i]) ? fmt::format(" (locked to {})", fuzzy::shortest(trace.inputs[i])) : "";
    fmt::print("  {} = {}{}{}{}:{}\n", in.name, fuzzy::shortest(x[i]), unit_of(in.unit), clamped, in.enabled ? "" : " (disabled)", terms);
  }
  for (std::size_t b = 0; b < system.blocks.size(); ++b) {
    const auto& block = system.blocks[b];
    const std::string title = block.name.empty() ? fmt::format("block {}", b + 1) : "block " + block.name;
    if (!block.enabled) {
      fmt::print("\n{}: disabled\n", title);
      continue;
    }
    if (fuzzc)
      fmt::print("\n{} of {} rules fired (conjunction {})\n", trace.fired[b].size(), block.rules.size(), tnorm_name(block.conjunction));
    else
      fmt::print("\n{} (conjunction {}, disjunction {}, implication {}, activation {}): {} of {} rules fired\n", title,
                 tnorm_name(block.conjunction), snorm_name(block.disjunction), tnorm_name(block.implication),
                 word(fuzzy::activation_specs()[block.activation].keyword), trace.fired[b].size(), block.rules.size());
    for (const auto& f : trace.fired[b]) {
      const auto& rule = block.rules[f.rule];
      fmt::print("  {:<9} {}  ({}{})\n", number(f.degree), rule.text, rule.origin,
                 rule.weight != 1.0 ? fmt::format(", weight {}", fuzzy::shortest(rule.weight)) : "");
      std::string parts;
      for (std::size_t n = 0; n < rule.nodes.size(); ++n)
        if (rule.nodes[n].kind == fuzzy::Condition::Kind::proposition)
          parts += fmt::format("{}{} = {}", parts.empty() ? "" : ", ", fuzzy::proposition_text(system, rule.nodes[n].proposition),
                               number(trace.conditions[b][f.rule][n]));
      fmt::print("            {}\n", parts);
    }
  }
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const auto& out = system.outputs[o];
    const auto& d = out.defuzzifier;
    const bool fis = d.family == fuzzy::Defuzzifier::Family::fis;
    const bool integrates = d.family == fuzzy::Defuzzifier::Family::integral || (fis && fuzzy::fis_defuzzifier_specs()[d.spec].defuzzify);
    std::string defuzzifier = "none";
    switch (d.family) {
      case fuzzy::Defuzzifier::Family::none: break;
      case fuzzy::Defuzzifier::Family::integral:
        defuzzifier = fmt::format("{} {}", word(fuzzy::integral_defuzzifier_specs()[d.spec].keyword), d.resolution);
        break;
      case fuzzy::Defuzzifier::Family::weighted:
        defuzzifier = fmt::format("{} {}", word(fuzzy::weighted_defuzzifier_specs()[d.spec].keyword), word(fuzzy::weighted_type_names[static_cast<int>(d.type)]));
        break;
      case fuzzy::Defuzzifier::Family::fis:
        defuzzifier = integrates ? fmt::format("{} over {} points", fuzzy::fis_defuzzifier_specs()[d.spec].keyword, d.resolution)
                                 : std::string(fuzzy::fis_defuzzifier_specs()[d.spec].keyword);
        break;
    }
    const auto& activated = trace.activated[o];
    if (fuzzc) {
      explain_by_term(system, o, activated, trace.outputs[o], snorm_name(out.aggregation));
      continue;
    }
    fmt::print("\n{} (aggregation {}, defuzzifier {}){}\n", out.name, snorm_name(out.aggregation), defuzzifier,
               out.enabled ? "" : ": disabled");
    if (!out.enabled) continue;
    if (system.semantics == fuzzy::Semantics::matlab && !fired_any) {
      fmt::print("  no rule fired: {} = {} (the middle of its range, as evalfis gives)\n", out.name, fuzzy::shortest(trace.outputs[o]));
      continue;
    }
    if (activated.empty() && !fis) {
      fmt::print("  nothing activated: {} = {} (the default{})\n", out.name, fuzzy::shortest(trace.outputs[o]),
                 out.lock_previous ? ", no last value yet" : "");
      continue;
    }
    std::string list;
    for (const auto& a : activated) list += fmt::format("{}{} {}", list.empty() ? "" : ", ", a.term->name, number(a.degree));
    fmt::print("  activated, in firing order: {}\n", list);
    if (integrates && std::isfinite(out.low + out.high)) {
      const fuzzy::AggregatedSet set{activated, out.aggregation, &context};
      std::string xs, mus;
      for (int k = 0; k <= 10; ++k) {
        const double at = out.low + k * (out.high - out.low) / 10;
        const std::string a = number(at), m = number(set.membership(at));
        const std::size_t width = std::max(a.size(), m.size());
        xs += fmt::format("  {:>{}}", a, width);
        mus += fmt::format("  {:>{}}", m, width);
      }
      fmt::print("  aggregated set:\n    x {}\n    μ {}\n", xs, mus);
    } else if (d.family == fuzzy::Defuzzifier::Family::weighted || fis) {
      std::string zs;
      for (const auto& a : activated) {
        const double z = d.type == fuzzy::WeightedType::takagi_sugeno || fis ? a.term->membership(a.degree, context)
                                                                      : a.term->tsukamoto(a.degree, out.low, out.high, context);
        zs += fmt::format("{}{} {}", zs.empty() ? "" : ", ", a.term->name, number(z));
      }
      fmt::print("  z at each activation: {}\n", zs);
    }
    fmt::print("  {} = {}{}\n", out.name, fuzzy::shortest(trace.outputs[o]), out.lock_range ? " (after lock-range)" : "");
  }
  return exit_ok;
}

}  // namespace

int run_explain(Args args) {
  const CommandLine line("explain", args, {"--set"});
  return explain_system(line.file(), line);
}

}  // namespace fuzzc
