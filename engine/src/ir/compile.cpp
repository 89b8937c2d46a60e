#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include <stdexcept>

#include "fuzzy/engine/program.hpp"

namespace fuzzy {
namespace {

using Slot = Program::Slot;
using Cube = std::vector<Slot>;  // the membership slots a rule tests, ascending

class Builder {
 public:
  explicit Builder(Program& program) : program_(program) {}

  /// The step kind(a, b), shared when it already exists. Commutative operators
  /// see (a, b) and (b, a) as one step.
  Slot step(Program::StepKind kind, Slot a, Slot b) {
    if (a > b) std::swap(a, b);
    const auto [it, inserted] = steps_.try_emplace({kind, a, b}, 0);
    if (inserted) {
      it->second = program_.step_slot(program_.steps.size());
      program_.steps.push_back({kind, a, b});
    }
    return it->second;
  }

  Slot fold(Program::StepKind kind, const std::vector<Slot>& slots) {
    if (slots.empty()) return Program::one_slot;  // a rule that tests nothing always fires
    Slot acc = slots.front();
    for (std::size_t i = 1; i < slots.size(); ++i) acc = step(kind, acc, slots[i]);
    return acc;
  }

  /// Factors max over cubes of min over each cube's slots, taking out the slot
  /// most cubes share first (greedy algebraic factoring). Returns nullopt for
  /// the constant 1, which only an emptied cube can produce.
  std::optional<Slot> factor(std::vector<Cube> cubes) {
    std::sort(cubes.begin(), cubes.end());
    cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
    if (std::any_of(cubes.begin(), cubes.end(), [](const Cube& c) { return c.empty(); })) return std::nullopt;
    if (cubes.size() == 1) return fold(Program::StepKind::conjoin, cubes.front());

    std::map<Slot, std::size_t> count;
    for (const Cube& c : cubes)
      for (const Slot s : c) ++count[s];
    const auto best = std::max_element(count.begin(), count.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (best->second < 2) {
      std::vector<Slot> terms;
      for (const Cube& c : cubes) terms.push_back(fold(Program::StepKind::conjoin, c));
      return fold(Program::StepKind::aggregate, terms);
    }
    const Slot common = best->first;
    std::vector<Cube> with, without;
    for (Cube& c : cubes) {
      const auto at = std::find(c.begin(), c.end(), common);
      if (at == c.end()) {
        without.push_back(std::move(c));
      } else {
        c.erase(at);
        with.push_back(std::move(c));
      }
    }
    const auto rest = factor(std::move(with));
    const Slot shared = rest ? step(Program::StepKind::conjoin, common, *rest) : common;
    if (without.empty()) return shared;
    const auto others = factor(std::move(without));
    return others ? step(Program::StepKind::aggregate, shared, *others) : others;
  }

 private:
  Program& program_;
  std::map<std::tuple<Program::StepKind, Slot, Slot>, Slot> steps_;
};

bool is_lattice(const Operators& ops) {
  return conjunction_specs[ops.conjunction].keyword == "min" && aggregation_specs[ops.aggregation].keyword == "max";
}

}  // namespace

Program compile_fuzzc(const System& system) {
  if (system.semantics != Semantics::fuzzc) throw std::invalid_argument("compile_fuzzc: '" + system.name + "' is not in fuzzc's semantics");
  Program program;
  program.system = system.name;
  program.source = system.source;
  program.operators = fuzzc_operators(system);

  std::vector<std::vector<Slot>> term_slot(system.inputs.size());
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const SystemInput& input = system.inputs[i];
    program.inputs.push_back({input.name, input.unit, input.origin, fuzzc_extent(input)});
    for (const Term& term : input.terms) {
      const FuzzcShape shape = fuzzc_shape(term);
      term_slot[i].push_back(Program::membership_slot(program.memberships.size()));
      program.memberships.push_back({static_cast<std::uint32_t>(i), term.name, shape_specs[shape.shape].ramps(shape.breakpoints)});
    }
  }

  // The rules of each output term, in file order, as cubes of membership slots
  // (ascending slot order is input declaration order).
  std::vector<std::vector<std::vector<Cube>>> cubes(system.outputs.size());
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const SystemOutput& output = system.outputs[o];
    auto& out = program.outputs.emplace_back();
    out.name = output.name;
    out.unit = output.unit;
    out.origin = output.origin;
    out.default_value = output.default_value;
    for (const Term& term : output.terms) out.terms.push_back({term.name, term.parameters.at(0), Program::zero_slot, {}});
    cubes[o].resize(output.terms.size());
  }
  for (const RuleBlock& block : system.blocks)
    for (const SystemRule& rule : block.rules) {
      ++program.rule_count;
      Cube cube;
      std::string tested;
      for (const Condition& c : rule.nodes)
        if (c.kind == Condition::Kind::proposition && c.proposition.term != no_term) {
          const SystemInput& input = system.inputs[c.proposition.variable];
          cube.push_back(term_slot[c.proposition.variable][c.proposition.term]);
          tested += fmt::format("{}{} is {}", tested.empty() ? "" : " and ", input.name, input.terms[c.proposition.term].name);
        }
      std::sort(cube.begin(), cube.end());
      const Conclusion& conclusion = rule.conclusions.at(0);
      cubes[conclusion.output][conclusion.term].push_back(std::move(cube));
      // "line 72, Table 6: phi3 is Z and ...", as the header's comments name the rules.
      program.outputs[conclusion.output].terms[conclusion.term].rules.push_back(rule.origin + ": " + tested);
    }

  Builder builder(program);
  const bool lattice = is_lattice(program.operators);
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    for (std::size_t t = 0; t < cubes[o].size(); ++t) {
      auto& rules = cubes[o][t];
      if (rules.empty()) continue;  // activation stays the constant 0
      Slot activation;
      if (lattice) {
        activation = builder.factor(rules).value_or(Program::one_slot);
      } else {
        std::vector<Slot> strengths;
        for (const Cube& c : rules) strengths.push_back(builder.fold(Program::StepKind::conjoin, c));
        activation = builder.fold(Program::StepKind::aggregate, strengths);
      }
      program.outputs[o].terms[t].activation = activation;
    }
  }
  return program;
}

}  // namespace fuzzy
