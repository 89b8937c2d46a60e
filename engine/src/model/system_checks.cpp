#include "fuzzy/engine/system_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace fuzzy {
namespace {

/// The points an output's integrating defuzzifier samples: fuzzylite's
/// `resolution` cell middles, or MATLAB's `points` from end to end.
struct Grid {
  int count;
  bool ends;  ///< MATLAB's, both ends included
  [[nodiscard]] double at(int i, double low, double high) const {
    return ends ? low + (high - low) / (count - 1) * i : low + (i + 0.5) * ((high - low) / count);
  }
};

/// How many of the grid's points fall where the term exceeds the tolerance,
/// and how wide that stretch is, measured on a grid 16 times finer.
struct Support {
  int samples = 0;
  double width = 0;
};

Support support(const Term& term, const SystemOutput& out, const Grid& grid, const TermContext& context) {
  Support s;
  for (int i = 0; i < grid.count; ++i)
    if (term.membership(grid.at(i, out.low, out.high), context) > context.tolerance.epsilon) ++s.samples;
  const int fine = 16 * grid.count;
  const double fx = (out.high - out.low) / fine;
  for (int i = 0; i < fine; ++i)
    if (term.membership(out.low + (i + 0.5) * fx, context) > context.tolerance.epsilon) s.width += fx;
  return s;
}

std::optional<Grid> grid_of(const Defuzzifier& d) {
  if (d.family == Defuzzifier::Family::integral) return Grid{d.resolution, false};
  if (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify) return Grid{d.resolution, true};
  return std::nullopt;
}

/// Whether some output term reads input `i` (a Linear term's coefficient, or any Function).
bool read_by_consequent(const System& system, std::size_t i) {
  for (const SystemOutput& o : system.outputs)
    for (const Term& t : o.terms) {
      const std::string_view keyword = term_specs()[t.spec].keyword;
      if (keyword == "Function" || (keyword == "Linear" && i < t.parameters.size() && t.parameters[i] != 0)) return true;
    }
  return false;
}

void unused_warnings(const System& system, std::vector<SystemWarning>& out) {
  std::vector<std::vector<bool>> input_used(system.inputs.size()), output_used(system.outputs.size());
  for (std::size_t i = 0; i < system.inputs.size(); ++i) input_used[i].assign(system.inputs[i].terms.size(), false);
  for (std::size_t o = 0; o < system.outputs.size(); ++o) output_used[o].assign(system.outputs[o].terms.size(), false);
  for (const RuleBlock& block : system.blocks)
    for (const SystemRule& rule : block.rules) {
      for (const Condition& c : rule.nodes)
        if (c.kind == Condition::Kind::proposition && c.proposition.term != no_term)
          (c.proposition.on_output ? output_used : input_used)[c.proposition.variable][c.proposition.term] = true;
      for (const Conclusion& c : rule.conclusions) output_used[c.output][c.term] = true;
    }
  const auto report = [&](const auto& variables, const auto& used, std::string_view kind, std::string_view whole, std::string_view part,
                          const auto& spared) {
    for (std::size_t v = 0; v < variables.size(); ++v) {
      if (!variables[v].enabled || variables[v].terms.empty()) continue;
      if (std::none_of(used[v].begin(), used[v].end(), [](bool u) { return u; })) {
        if (!spared(v)) out.push_back({variables[v].origin, fmt::format("{} '{}' {}", kind, variables[v].name, whole), {}});
        continue;
      }
      for (std::size_t t = 0; t < used[v].size(); ++t)
        if (!used[v][t])
          out.push_back({variables[v].terms[t].origin.empty() ? variables[v].origin : variables[v].terms[t].origin,
                         fmt::format("term '{}' of {} '{}' {}", variables[v].terms[t].name, kind, variables[v].name, part), {}});
    }
  };
  report(system.inputs, input_used, "input", "is tested by no rule", "is tested by no rule",
         [&](std::size_t i) { return read_by_consequent(system, i); });
  report(system.outputs, output_used, "output", "is concluded by no rule; it always takes its default", "is concluded by no rule",
         [](std::size_t) { return false; });
}

/// Every combination of the terms of the inputs an output's rules test should
/// meet at least one rule; lists the ones that do not.
void coverage_warnings(const System& system, std::vector<SystemWarning>& out) {
  using Conditions = std::vector<std::size_t>;
  const auto describe = [&](const Conditions& conditions) {
    std::string text;
    for (std::size_t i = 0; i < conditions.size(); ++i)
      if (conditions[i] != no_term)
        text += fmt::format("{}{} is {}", text.empty() ? "" : " and ", system.inputs[i].name, system.inputs[i].terms[conditions[i]].name);
    return text;
  };
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    std::vector<Conditions> rules;
    bool plain = true;
    for (const RuleBlock& block : system.blocks)
      for (const SystemRule& rule : block.rules)
        if (std::any_of(rule.conclusions.begin(), rule.conclusions.end(), [&](const Conclusion& c) { return c.output == o; })) {
          auto terms = plain_conjunction(system, rule);
          plain = plain && terms.has_value();
          if (terms) rules.push_back(std::move(*terms));
        }
    if (!plain || rules.empty()) continue;
    std::vector<std::size_t> tested;  // inputs this output's rules test
    for (std::size_t i = 0; i < system.inputs.size(); ++i)
      if (std::any_of(rules.begin(), rules.end(), [&](const Conditions& r) { return r[i] != no_term; })) tested.push_back(i);
    if (tested.empty()) continue;
    std::size_t combinations = 1;
    for (const std::size_t i : tested) {
      combinations *= system.inputs[i].terms.size();
      if (combinations > coverage_limit) break;
    }
    if (combinations > coverage_limit) continue;
    std::set<Conditions> exact;  // rules that test all of them
    std::vector<const Conditions*> partial;
    for (const Conditions& r : rules) {
      if (std::all_of(tested.begin(), tested.end(), [&](std::size_t i) { return r[i] != no_term; }))
        exact.insert(r);
      else
        partial.push_back(&r);
    }
    Conditions combo(system.inputs.size(), no_term);
    for (const std::size_t i : tested) combo[i] = 0;
    std::vector<std::string> uncovered;
    std::size_t uncovered_count = 0;
    for (std::size_t n = 0; n < combinations; ++n) {
      const bool covered = exact.count(combo) > 0 || std::any_of(partial.begin(), partial.end(), [&](const Conditions* r) {
                             return std::all_of(tested.begin(), tested.end(), [&](std::size_t i) { return (*r)[i] == no_term || (*r)[i] == combo[i]; });
                           });
      if (!covered && uncovered_count++ < uncovered_listed) uncovered.push_back("not covered: " + describe(combo));
      for (const std::size_t i : tested) {  // next combination, odometer order
        if (++combo[i] < system.inputs[i].terms.size()) break;
        combo[i] = 0;
      }
    }
    if (uncovered_count == 0) continue;
    const SystemOutput& output = system.outputs[o];
    if (uncovered_count > uncovered.size()) uncovered.push_back(fmt::format("and {} more", uncovered_count - uncovered.size()));
    out.push_back({output.origin,
                   fmt::format("{} of {} combinations of input terms fire no rule for '{}'{}", uncovered_count, combinations, output.name,
                               std::isnan(output.default_value) ? " (and it has no default)" : ""),
                   std::move(uncovered)});
  }
}

}  // namespace

std::vector<SystemWarning> warnings(const System& system) {
  std::vector<SystemWarning> out;
  unused_warnings(system, out);
  coverage_warnings(system, out);
  // Linear and Function terms read variables; sets on an integrated output rarely do, and 0 stands in for them here.
  const std::vector<double> inputs(system.inputs.size(), 0.0), outputs(system.outputs.size(), 0.0);
  const TermContext context{system.tolerance, inputs, outputs, system.semantics};
  for (const SystemOutput& o : system.outputs) {
    if (o.defuzzifier.family == Defuzzifier::Family::weighted && o.defuzzifier.type != WeightedType::takagi_sugeno)
      for (const Term& t : o.terms)
        if (!term_specs()[t.spec].monotonic && !term_specs()[t.spec].takagi_sugeno)
          out.push_back({o.origin, fmt::format("term '{}' of output '{}' is not monotonic, so its Tsukamoto defuzzifier cannot invert it: "
                                               "fuzzylite takes the term's membership at the activation degree instead, and so does fuzzc",
                                               t.name, o.name), {}});
    const auto grid = grid_of(o.defuzzifier);
    if (!grid || !std::isfinite(o.low + o.high)) continue;
    const double beyond = 1e-9 * (o.high - o.low);
    for (const Term& t : o.terms) {
      for (const double edge : {o.low, o.high}) {
        const double x = edge == o.low ? edge - beyond : edge + beyond;
        const double mu = t.membership(x, context);
        if (mu > cut_off_warning)
          out.push_back({o.origin, fmt::format("term '{}' of output '{}' is {:.3g} just beyond the range's end at {}: the defuzzifier "
                                               "leaves out the part of the set past it",
                                               t.name, o.name, mu, edge), {}});
      }
      const Support s = support(t, o, *grid, context);
      if (s.width > 0 && s.samples < min_samples) {
        const int needed = static_cast<int>(std::ceil(min_samples * (o.high - o.low) / s.width)) + (grid->ends ? 1 : 0);
        out.push_back({o.origin, fmt::format("{} {} samples term '{}' of output '{}' at {} point{} (it is {:.3g} wide); give at least {}",
                                             grid->ends ? "the number of points" : "resolution", grid->count, t.name, o.name, s.samples,
                                             s.samples == 1 ? "" : "s", s.width, needed), {}});
      }
    }
  }
  return out;
}

}  // namespace fuzzy
