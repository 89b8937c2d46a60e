#include "cpp/system_rule_lanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "common/system_code.hpp"

namespace fuzzy::system_code {
namespace {

using Op = SystemProgram::Op;
using Slot = SystemProgram::Slot;

/// A running sum as fuzzylite adds it, `pick(fired, add(sum, term), sum)` from +0.0: its
/// (fired, term) steps in rule order.
std::optional<std::vector<std::pair<Slot, Slot>>> running_sum(const SystemProgram& p, Slot s) {
  std::vector<std::pair<Slot, Slot>> steps;
  while (p.code[s].op == Op::pick) {
    const auto& k = p.code[s];
    const auto& sum = p.code[k.b];
    if (sum.op != Op::add || (sum.a != k.c && sum.b != k.c)) return std::nullopt;
    steps.emplace_back(k.a, sum.a == k.c ? sum.b : sum.a);
    s = k.c;
  }
  const auto& start = p.code[s];
  if (start.op != Op::number || start.value != 0.0 || std::signbit(start.value)) return std::nullopt;
  std::reverse(steps.begin(), steps.end());
  return steps;
}

/// The masks an `either` tree joins.
void either_leaves(const SystemProgram& p, Slot s, std::vector<Slot>& leaves) {
  if (p.code[s].op != Op::either) {
    leaves.push_back(s);
    return;
  }
  either_leaves(p, p.code[s].a, leaves);
  either_leaves(p, p.code[s].b, leaves);
}

/// How far from a number v the header's comparisons with it reach: the tolerance, and a few
/// of the scalar's steps at v for the rounding of x - v and of the bounds `near` holds.
double margin(double v, const Spelling& spelling) {
  double step = 0;
  if (spelling.single) {
    const float f = std::fabs(static_cast<float>(v));
    step = static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity())) - static_cast<double>(f);
  } else {
    step = std::nextafter(std::fabs(v), std::numeric_limits<double>::infinity()) - std::fabs(v);
  }
  return spelling.tolerance + 4 * step;
}

/// Whether some point lies in three of the open intervals.
bool three_overlap(std::vector<std::pair<double, double>> intervals) {
  std::vector<std::pair<double, int>> ends;  // at equal places an interval's end comes before another's start
  for (const auto& [low, high] : intervals) ends.emplace_back(low, 1), ends.emplace_back(high, -1);
  std::sort(ends.begin(), ends.end());
  int open = 0;
  for (const auto& e : ends)
    if ((open += e.second) >= 3) return true;
  return false;
}

bool at_most_two_fire(const SystemProgram& p, const std::vector<LaneRule>& rules, const Spelling& spelling) {
  if (rules.size() <= 2) return true;
  std::vector<std::pair<double, double>> supports;
  for (const LaneRule& r : rules) {
    const Term& t = p.terms[p.code[r.degree].index];
    std::vector<double> numbers;
    double reach = 0;
    for (const double v : t.parameters) {
      numbers.push_back(spelling.single ? static_cast<double>(static_cast<float>(v)) : v);
      if (std::isfinite(v)) reach = std::max(reach, margin(v, spelling));
    }
    const auto code = term_code(term_specs()[t.spec].keyword);
    const auto support = code && code->support ? code->support(numbers, spelling.single ? static_cast<float>(t.height) : t.height, 2 * reach)
                                               : std::nullopt;
    if (!support) return false;
    supports.push_back(*support);
  }
  return !three_overlap(std::move(supports));
}

/// The group for output o, if its value is one.
std::optional<RuleLanes> group(const SystemProgram& p, std::size_t o, const Spelling& spelling) {
  const auto& out = p.outputs[o];
  const auto& finish = p.code[out.value];
  if (finish.op != Op::finish) return std::nullopt;
  const auto& ratio = p.code[finish.a];
  if (ratio.op != Op::divide) return std::nullopt;
  const auto moments = running_sum(p, ratio.a), weights = running_sum(p, ratio.b);
  if (!moments || !weights || moments->size() != weights->size() || moments->size() < 2) return std::nullopt;
  RuleLanes g{o, 0, {}, ratio.a, ratio.b, out.any_fired};
  for (std::size_t r = 0; r < moments->size(); ++r) {
    const auto [fired, product] = (*moments)[r];
    const auto [weight_fired, degree] = (*weights)[r];
    const auto& d = p.code[degree];
    const auto& m = p.code[product];
    if (fired != weight_fired || p.code[fired].op != Op::fires || p.code[fired].a != degree || d.op != Op::membership ||
        p.code[d.a].op != Op::input || m.op != Op::multiply || (m.a != degree && m.b != degree))
      return std::nullopt;
    const Slot value = m.a == degree ? m.b : m.a;
    if (p.code[value].op != Op::membership) return std::nullopt;
    g.rules.push_back({degree, fired, value});
  }
  const auto& first = g.rules.front();
  g.input = p.code[first.degree].a;
  const Term& term = p.terms[p.code[first.degree].index];
  const Term& conclusion = p.terms[p.code[first.value].index];
  const std::string_view keyword = term_specs()[conclusion.spec].keyword;
  const auto code = term_code(term_specs()[term.spec].keyword);
  if (!code || !code->lane_parameters || (keyword != "Constant" && keyword != "Linear")) return std::nullopt;
  for (const LaneRule& r : g.rules) {
    const Term& t = p.terms[p.code[r.degree].index];
    const Term& z = p.terms[p.code[r.value].index];
    if (p.code[r.degree].a != g.input || t.spec != term.spec || z.spec != conclusion.spec || z.parameters.size() != conclusion.parameters.size())
      return std::nullopt;
  }
  std::vector<Slot> leaves, fired;
  either_leaves(p, out.any_fired, leaves);
  for (const LaneRule& r : g.rules) fired.push_back(r.fired);
  std::sort(leaves.begin(), leaves.end());
  std::sort(fired.begin(), fired.end());
  if (leaves != fired || !at_most_two_fire(p, g.rules, spelling)) return std::nullopt;
  // The group is written where the first slot it gives is: every input must be read by then.
  const Slot first_given = std::min({g.moment, g.weight, g.any_fired});
  for (Slot s = first_given; s < p.code.size(); ++s)
    if (p.code[s].op == Op::input) return std::nullopt;
  return g;
}

}  // namespace

std::vector<RuleLanes> find_rule_lanes(const SystemProgram& p, const Spelling& spelling) {
  std::vector<RuleLanes> groups;
  if (p.semantics == Semantics::matlab) return groups;
  for (std::size_t o = 0; o < p.outputs.size(); ++o)
    if (auto g = group(p, o, spelling)) groups.push_back(std::move(*g));
  return groups;
}

}  // namespace fuzzy::system_code
