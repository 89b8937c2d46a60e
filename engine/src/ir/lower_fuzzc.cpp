// Lowers a System in fuzzc's semantics (the thesis's) into the flat IR, in the
// order its interpreter computes: the constants 0 and 1, the inputs, every
// input term's membership, then each rule's strength folded over its tests in
// input order and each output term's activation over its rules in file order
// (steps shared where they repeat), then each output's weighted average over
// its terms with both sums pairwise. Factoring the activations is a pass
// (passes/factor_lattice.cpp), exact only for some operators.

#include "ir/lower_fuzzc.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ir/step_builder.hpp"

namespace fuzzy {
namespace {

using Slot = SystemProgram::Slot;
using Op = SystemProgram::Op;
using ir_detail::StepBuilder;
using ir_detail::StepOp;

std::uint32_t index(std::size_t i) { return static_cast<std::uint32_t>(i); }

Slot emit(SystemProgram& p, const SystemProgram::Instruction& instruction, std::string note = {}) {
  p.code.push_back(instruction);
  p.notes.push_back(std::move(note));
  p.origins.push_back(instruction.op == Op::membership ? p.terms[instruction.index].origin : "");
  return index(p.code.size() - 1);
}

/// Σ `slots` as pairwise_sum (fuzzy/engine/pairwise.hpp) adds them; `zero` for none.
Slot pairwise(SystemProgram& p, std::vector<Slot> slots, Slot zero) {
  if (slots.empty()) return zero;
  while (slots.size() > 1) {
    std::vector<Slot> next;
    for (std::size_t i = 0; i + 1 < slots.size(); i += 2) next.push_back(emit(p, {Op::add, 0, slots[i], slots[i + 1]}));
    if (slots.size() % 2 == 1) next.push_back(slots.back());
    slots = std::move(next);
  }
  return slots.front();
}

}  // namespace

SystemProgram lower_fuzzc(const System& system) {
  SystemProgram p;
  p.system = system.name;
  p.source = system.source;
  p.semantics = system.semantics;
  p.tolerance = system.tolerance;
  if (!system.blocks.empty()) p.conjunction = system.blocks.front().conjunction;
  const Slot zero = emit(p, {Op::number, 0, 0, 0, 0, 0.0});
  const Slot one = emit(p, {Op::number, 0, 0, 0, 0, 1.0});

  std::vector<Slot> input_slots;
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const SystemInput& in = system.inputs[i];
    p.inputs.push_back({in.name, in.low, in.high, false, in.unit, in.origin});
    input_slots.push_back(emit(p, {Op::input, index(i)}));
  }
  std::vector<std::vector<Slot>> membership(system.inputs.size());
  for (std::size_t i = 0; i < system.inputs.size(); ++i)
    for (const Term& term : system.inputs[i].terms) {
      p.terms.push_back(term);
      membership[i].push_back(emit(p, {Op::membership, index(p.terms.size() - 1), input_slots[i]},
                                   fmt::format("{} is {}", system.inputs[i].name, term.name)));
    }

  // Each output term's rules, in file order, as the membership slots they test in
  // ascending order (which is input declaration order).
  std::vector<std::vector<std::vector<std::vector<Slot>>>> tests(system.outputs.size());
  std::vector<std::vector<std::vector<std::string>>> origins(system.outputs.size());
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    tests[o].resize(system.outputs[o].terms.size());
    origins[o].resize(system.outputs[o].terms.size());
  }
  for (const RuleBlock& block : system.blocks)
    for (const SystemRule& rule : block.rules) {
      ++p.rule_count;
      std::vector<Slot> cube;
      std::string tested;
      for (const Condition& c : rule.nodes)
        if (c.kind == Condition::Kind::proposition && c.proposition.term != no_term) {
          const SystemInput& input = system.inputs[c.proposition.variable];
          cube.push_back(membership[c.proposition.variable][c.proposition.term]);
          tested += fmt::format("{}{} is {}", tested.empty() ? "" : " and ", input.name, input.terms[c.proposition.term].name);
        }
      std::sort(cube.begin(), cube.end());
      const Conclusion& conclusion = rule.conclusions.at(0);
      tests[conclusion.output][conclusion.term].push_back(std::move(cube));
      // "line 72, Table 6: phi3 is Z and ...", as the header's comments name the rules.
      origins[conclusion.output][conclusion.term].push_back(rule.origin + ": " + tested);
    }
  const StepOp conjoin = system.blocks.empty() ? StepOp{} : StepOp{Op::tnorm, index(system.blocks.front().conjunction)};

  StepBuilder steps(p);
  for (std::size_t o = 0; o < system.outputs.size(); ++o) {
    const SystemOutput& out = system.outputs[o];
    SystemProgram::Output& po = p.outputs.emplace_back();
    po.name = out.name;
    po.unit = out.unit;
    po.origin = out.origin;
    po.low = out.low;
    po.high = out.high;
    po.default_value = out.default_value;
    po.defuzzifier = out.defuzzifier;
    po.aggregation = out.aggregation;
    const StepOp aggregate = out.aggregation == no_operator ? StepOp{Op::add, 0} : StepOp{Op::snorm, index(out.aggregation)};
    for (std::size_t t = 0; t < out.terms.size(); ++t) {
      std::vector<Slot> strengths;
      for (const auto& cube : tests[o][t]) strengths.push_back(steps.fold(conjoin, cube, one));
      p.terms.push_back(out.terms[t]);
      po.activations.push_back({index(p.terms.size() - 1), steps.fold(aggregate, strengths, zero), one, no_operator, 0, origins[o][t]});
    }
  }

  for (std::size_t o = 0; o < p.outputs.size(); ++o) {
    SystemProgram::Output& out = p.outputs[o];
    std::vector<Slot> products, activations;
    for (const SystemProgram::Activation& a : out.activations) {
      const double value = p.terms[a.term].parameters.at(0);
      if (value != 0.0) products.push_back(emit(p, {Op::multiply, 0, a.degree, emit(p, {Op::number, 0, 0, 0, 0, value})}));
      activations.push_back(a.degree);
    }
    const Slot num = pairwise(p, products, zero), den = pairwise(p, activations, zero);
    const Slot result = weighted_defuzzifier_specs()[out.defuzzifier.spec].averages ? emit(p, {Op::divide, 0, num, den}) : num;
    out.any_fired = emit(p, {Op::fires, 0, den});
    out.value = emit(p, {Op::finish, index(o), result}, fmt::format("{}'s value", out.name));
  }
  p.any_rule_fired = zero;
  return p;
}

}  // namespace fuzzy
