// Reads a compiled program in fuzzc's semantics as the thesis's form
// (fuzzy/engine/fuzzc_form.hpp): its memberships, the steps its activations
// read, in code order, and each output's terms.

#include "fuzzy/engine/fuzzc_form.hpp"

#include <stdexcept>

namespace fuzzy {

FuzzcForm fuzzc_form(const SystemProgram& p) {
  using Op = SystemProgram::Op;
  if (p.semantics != Semantics::fuzzc) throw std::invalid_argument("fuzzc_form: '" + p.system + "' is not in fuzzc's semantics");
  FuzzcForm form;
  form.system = p.system;
  form.source = p.source;
  form.rule_count = p.rule_count;
  const SystemProgram::Output* first = p.outputs.empty() ? nullptr : &p.outputs.front();
  form.operators = fuzzc_operators(p.conjunction, first ? first->aggregation : no_operator, first ? first->defuzzifier.spec : no_operator);

  // The steps: what the activations read, back to the memberships and constants.
  std::vector<bool> step(p.code.size(), false);
  for (const SystemProgram::Output& out : p.outputs)
    for (const auto& a : out.activations) step[a.degree] = true;
  for (std::size_t s = p.code.size(); s-- > 0;) {
    const SystemProgram::Instruction& k = p.code[s];
    const bool combines = k.op == Op::tnorm || k.op == Op::snorm || k.op == Op::add;
    if (!combines) step[s] = false;
    else if (step[s]) step[k.a] = step[k.b] = true;
  }

  std::vector<std::vector<Term>> terms(p.inputs.size());
  std::vector<FuzzcForm::Slot> slot(p.code.size(), FuzzcForm::zero_slot);
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const SystemProgram::Instruction& k = p.code[s];
    if (k.op == Op::number && k.value == 1.0) slot[s] = FuzzcForm::one_slot;
    if (k.op != Op::membership) continue;
    const Term& term = p.terms[k.index];
    const std::uint32_t input = p.code[k.a].index;
    const FuzzcShape shape = fuzzc_shape(term);
    slot[s] = FuzzcForm::membership_slot(form.memberships.size());
    form.memberships.push_back({input, term.name, shape_specs[shape.shape].ramps(shape.breakpoints)});
    terms[input].push_back(term);
  }
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    if (!step[s]) continue;
    const auto kind = p.code[s].op == Op::tnorm ? FuzzcForm::StepKind::conjoin : FuzzcForm::StepKind::aggregate;
    form.steps.push_back({kind, slot[p.code[s].a], slot[p.code[s].b]});
    slot[s] = form.step_slot(form.steps.size() - 1);
  }

  for (std::size_t i = 0; i < p.inputs.size(); ++i) {
    const SystemProgram::Input& in = p.inputs[i];
    form.inputs.push_back({in.name, in.unit, in.origin, fuzzc_extent(in.low, in.high, terms[i])});
  }
  for (const SystemProgram::Output& out : p.outputs) {
    FuzzcForm::Output& o = form.outputs.emplace_back();
    o.name = out.name;
    o.unit = out.unit;
    o.origin = out.origin;
    o.default_value = out.default_value;
    for (const auto& a : out.activations) o.terms.push_back({p.terms[a.term].name, p.terms[a.term].parameters.at(0), slot[a.degree], a.rules});
  }
  return form;
}

}  // namespace fuzzy
