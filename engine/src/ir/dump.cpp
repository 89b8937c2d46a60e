#include <fmt/format.h>

#include <filesystem>

#include "fuzzy/engine/fuzzc_form.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy {
namespace {

std::string with_unit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : fmt::format("{} [{}]", name, unit);
}

std::string ramp(const Ramp& r) { return fmt::format("(x - {}) * {}", shortest(r.anchor), shortest(r.slope)); }

}  // namespace

OperationCount count_operations(const FuzzcForm& p) {
  OperationCount count;
  for (const auto& m : p.memberships) {
    const auto ramp = [](const Ramp& r) { return r.anchor == 0.0 ? 1u : 2u; };
    const bool one_edge = m.ramps[0].anchor == m.ramps[1].anchor && m.ramps[0].slope == m.ramps[1].slope;
    count.memberships += ramp(m.ramps[0]) + (one_edge ? 0 : ramp(m.ramps[1]) + 1) + 2;
  }
  count.steps = p.steps.size();
  for (const auto& output : p.outputs) count.defuzzification += 3 * output.terms.size() + 3;
  return count;
}

std::string dump(const FuzzcForm& p) {
  std::string out = fmt::format("# fuzzc IR: system {} from {}, {} rules, {} slots\n", p.system,
                                std::filesystem::path(p.source).filename().string(), p.rule_count, p.slot_count());
  const auto ops = count_operations(p);
  out += fmt::format("# {} operations per evaluation: {} in memberships, {} steps, {} in defuzzification\n", ops.total(),
                     ops.memberships, ops.steps, ops.defuzzification);
  out += fmt::format("operators {}, {}, {}\n", conjunction_specs[p.operators.conjunction].keyword,
                     aggregation_specs[p.operators.aggregation].keyword, defuzzifier_specs[p.operators.defuzzifier].keyword);
  for (const auto& input : p.inputs) out += fmt::format("input {}\n", with_unit(input.name, input.unit));
  out += fmt::format("s{} = 0\ns{} = 1\n", FuzzcForm::zero_slot, FuzzcForm::one_slot);
  for (std::size_t m = 0; m < p.memberships.size(); ++m) {
    const auto& mu = p.memberships[m];
    const auto& r = mu.ramps;
    const std::string edges = r[0].anchor == r[1].anchor && r[0].slope == r[1].slope
                                  ? ramp(r[0])
                                  : fmt::format("min({}, {})", ramp(r[0]), ramp(r[1]));
    out += fmt::format("s{} = {} is {}: clamp({}, 0, 1) at x = {}\n", FuzzcForm::membership_slot(m), p.inputs[mu.input].name, mu.term,
                       edges, p.inputs[mu.input].name);
  }
  const auto conj = conjunction_specs[p.operators.conjunction].keyword;
  const auto aggr = aggregation_specs[p.operators.aggregation].keyword;
  for (std::size_t s = 0; s < p.steps.size(); ++s) {
    const auto& step = p.steps[s];
    out += fmt::format("s{} = {}(s{}, s{})\n", p.step_slot(s), step.kind == FuzzcForm::StepKind::conjoin ? conj : aggr, step.a, step.b);
  }
  for (const auto& output : p.outputs) {
    out += fmt::format("output {} default {}\n", with_unit(output.name, output.unit), shortest(output.default_value));
    for (const auto& term : output.terms)
      out += fmt::format("  {} = {}: s{} ({} rule{})\n", term.name, shortest(term.value), term.activation, term.rules.size(),
                         term.rules.size() == 1 ? "" : "s");
  }
  return out;
}

}  // namespace fuzzy
