#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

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

Program compile(const Model& model) {
  Program program;
  program.system = model.system;
  program.source = model.source;
  program.rule_count = model.rules.size();
  program.operators = model.operators;

  std::vector<std::vector<Slot>> term_slot(model.inputs.size());
  for (std::size_t i = 0; i < model.inputs.size(); ++i) {
    program.inputs.push_back({model.inputs[i].name, model.inputs[i].unit, model.inputs[i].origin, extent(model.inputs[i])});
    for (const auto& term : model.inputs[i].terms) {
      term_slot[i].push_back(Program::membership_slot(program.memberships.size()));
      program.memberships.push_back({static_cast<std::uint32_t>(i), term.name, term.ramps});
    }
  }

  // The rules of each output term, in file order, as cubes of membership slots
  // (ascending slot order is input declaration order).
  std::vector<std::vector<std::vector<Cube>>> cubes(model.outputs.size());
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& output = model.outputs[o];
    auto& out = program.outputs.emplace_back();
    out.name = output.name;
    out.unit = output.unit;
    out.origin = output.origin;
    out.default_value = output.default_value;
    for (const auto& term : output.terms) {
      auto& t = out.terms.emplace_back();
      t.name = term.name;
      t.value = term.value;
    }
    cubes[o].resize(output.terms.size());
  }
  for (const Rule& rule : model.rules) {
    Cube cube;
    for (std::size_t i = 0; i < rule.conditions.size(); ++i)
      if (rule.conditions[i] != any_term) cube.push_back(term_slot[i][rule.conditions[i]]);
    cubes[rule.output][rule.term].push_back(std::move(cube));
    program.outputs[rule.output].terms[rule.term].rules.push_back(rule.origin);
  }

  Builder builder(program);
  const bool lattice = is_lattice(model.operators);
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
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
