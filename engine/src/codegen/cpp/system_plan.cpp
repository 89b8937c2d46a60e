#include "cpp/system_plan.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/fuzzc_form.hpp"

#include "common/system_code.hpp"
#include "cpp/system_samples.hpp"

namespace fuzzy::system_code {
namespace {

using Op = SystemProgram::Op;
using Slot = SystemProgram::Slot;

std::vector<Slot> kept_terms(const SystemProgram& p, const Liveness& live, const std::vector<bool>& masks) {
  // -0.0 only as a number, or as the sum of two -0.0 (round to nearest), or picked.
  std::vector<bool> never_negative_zero(p.code.size(), false);
  std::vector<Slot> kept(p.code.size(), no_partner);
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const auto& k = p.code[s];
    if (k.op == Op::number) never_negative_zero[s] = !(k.value == 0.0 && std::signbit(k.value));
    if (k.op == Op::add) never_negative_zero[s] = never_negative_zero[k.a] || never_negative_zero[k.b];
    if (k.op != Op::pick || masks[s]) continue;
    never_negative_zero[s] = never_negative_zero[k.b] && never_negative_zero[k.c];
    const auto& sum = p.code[k.b];
    if (!live.used[s] || sum.op != Op::add || live.readers[k.b] != 1 || !never_negative_zero[k.c] || (sum.a != k.c && sum.b != k.c)) continue;
    kept[s] = sum.a == k.c ? sum.b : sum.a;  // y + z = z + y, exactly
    kept[k.b] = absorbed;
  }
  return kept;
}

void pair_terms(const SystemProgram& p, const Liveness& live, HeaderPlan& plan) {
  plan.term_partner.assign(p.code.size(), no_partner);
  plan.term_first.assign(p.code.size(), no_partner);
  const auto lanes = [&](std::size_t s) {
    if (p.code[s].op != Op::membership || !live.used[s] || p.code[p.code[s].a].op != Op::input) return false;
    const auto code = term_code(term_specs()[p.terms[p.code[s].index].spec].keyword);
    return code && code->lane_parameters;
  };
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    if (!lanes(s) || plan.term_first[s] != no_partner) continue;
    for (std::size_t t = s + 1; t < p.code.size(); ++t)
      if (lanes(t) && plan.term_first[t] == no_partner && plan.term_partner[t] == no_partner && p.code[t].a == p.code[s].a &&
          p.terms[p.code[t].index].spec == p.terms[p.code[s].index].spec) {
        plan.term_partner[s] = static_cast<Slot>(t);
        plan.term_first[t] = static_cast<Slot>(s);
        break;
      }
  }
}

}  // namespace

HeaderPlan plan_header(const SystemProgram& p, const Spelling& spelling, const std::vector<Slot>& input_slots, const std::vector<bool>& masks) {
  HeaderPlan plan;
  plan.live = liveness(p, input_slots);
  plan.kept = kept_terms(p, plan.live, masks);
  pair_terms(p, plan.live, plan);
  plan.groups = find_rule_lanes(p, spelling);
  plan.group_of.assign(p.code.size(), plan.groups.size());
  for (std::size_t g = 0; g < plan.groups.size(); ++g)
    plan.group_of[plan.groups[g].moment] = plan.group_of[plan.groups[g].weight] = plan.group_of[plan.groups[g].any_fired] = g;
  plan.integral_partner = integral_partners(p);
  plan.paired_later.assign(p.code.size(), false);
  for (std::size_t s = 0; s < p.code.size(); ++s)
    if (plan.integral_partner[s] != no_partner) plan.paired_later[plan.integral_partner[s]] = true;
  return plan;
}

}  // namespace fuzzy::system_code

namespace fuzzy {

std::string describe_header_plan(const SystemProgram& p, const CodegenOptions& options) {
  if (p.semantics == Semantics::fuzzc) return dump(fuzzc_form(p));
  using Op = SystemProgram::Op;
  using Slot = SystemProgram::Slot;
  using system_code::no_partner;
  const system_code::Spelling spelling{options.scalar == "float", p.tolerance.epsilon};
  const auto plan = system_code::plan_header(p, spelling, system_code::input_slots(p), system_code::mask_slots(p));
  const auto name = [](Slot s) { return system_code::slot_name(s); };
  std::string out = fmt::format("C++ header ({}): what it does with the slots besides writing them\n", spelling.single ? "float" : "double");
  std::size_t left_out = 0;
  for (std::size_t s = 0; s < p.code.size(); ++s)
    if (!plan.live.used[s] && p.code[s].op != Op::defuzzify && p.code[s].op != Op::finish) ++left_out;
  out += fmt::format("  left out, read by nothing: {}\n", left_out);
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const auto& k = p.code[s];
    if (plan.kept[s] != no_partner && plan.kept[s] != system_code::absorbed)
      out += fmt::format("  kept sum: {} = {} + keep({}, {}) in place of pick {} {} {}\n", name(static_cast<Slot>(s)), name(k.c), name(k.a),
                         name(plan.kept[s]), name(k.a), name(k.b), name(k.c));
    if (plan.term_partner[s] != no_partner)
      out += fmt::format("  two terms in one evaluation's lanes: {} ({}) and {} ({})\n", name(static_cast<Slot>(s)), p.terms[k.index].name,
                         name(plan.term_partner[s]), p.terms[p.code[plan.term_partner[s]].index].name);
    if (plan.integral_partner[s] != no_partner)
      out += fmt::format("  two integral outputs scanned side by side: {} and {}\n", p.outputs[k.index].name,
                         p.outputs[p.code[plan.integral_partner[s]].index].name);
  }
  for (const auto& g : plan.groups)
    out += fmt::format("  rules in lanes: {}'s {} rules on {} ({}), giving {} (moment), {} (weight), {} (fired)\n", p.outputs[g.output].name,
                       g.rules.size(), p.inputs[p.code[g.input].index].name, name(g.input), name(g.moment), name(g.weight), name(g.any_fired));
  return out;
}

}  // namespace fuzzy
