// Lattice factoring: every activation that is a maximum over rules of minima
// over memberships is rewritten with as few steps as greedy algebraic factoring
// finds — the membership most of its clauses share is taken out first, so
// max(min(a, x), min(a, y)) becomes min(a, max(x, y)) — and its steps are
// shared with every other activation's, across outputs too.
//
// Exact when each step of the activation is Minimum or Maximum and its leaves
// lie in [0, 1] and are never NaN: fuzzc's memberships (clamped, NaN belonging
// to no term) and the constants 0 and 1. min and max then return one of their
// arguments unrounded, so they are associative, commutative and idempotent and
// distribute over each other bit for bit, with 0 and 1 as identities: any
// expression of the same clauses gives the same value. Under fuzzylite's and
// MATLAB's semantics a membership may be NaN, and min(NaN, x) depends on the
// order of its arguments: those activations stay as they are.

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "ir/passes/passes.hpp"
#include "ir/step_builder.hpp"

namespace fuzzy::pass {
namespace {

using Slot = SystemProgram::Slot;
using Op = SystemProgram::Op;
using Cube = std::vector<Slot>;     // the leaves one clause takes the minimum of, ascending (repeats kept)
using Clauses = std::vector<Cube>;  // the clauses the activation takes the maximum of
using ir_detail::StepBuilder;
using ir_detail::StepOp;

constexpr std::size_t max_clauses = 4096;

template <class Specs>
std::uint32_t spec_named(const Specs& specs, std::string_view keyword) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].keyword == keyword) return static_cast<std::uint32_t>(i);
  return static_cast<std::uint32_t>(specs.size());
}

class Factoring {
 public:
  explicit Factoring(const SystemProgram& p)
      : p_(p), min_{Op::tnorm, spec_named(tnorm_specs(), "Minimum")}, max_{Op::snorm, spec_named(snorm_specs(), "Maximum")} {}

  /// The leaves clauses() met: where the last one is, and a slot holding each constant.
  struct Leaves {
    Slot end = 0;  ///< one past the last
    std::optional<Slot> zero, one;
  };

  /// The clauses of slot s, or nullopt where it is not such a lattice expression.
  std::optional<Clauses> clauses(Slot s, Leaves& leaves) const {
    const SystemProgram::Instruction& k = p_.code[s];
    if (!is_step(s)) leaves.end = std::max(leaves.end, s + 1);
    if (k.op == Op::number && k.value == 0.0) {
      leaves.zero = s;
      return Clauses{};
    }
    if (k.op == Op::number && k.value == 1.0) {
      leaves.one = s;
      return Clauses{Cube{}};
    }
    if (k.op == Op::membership && p_.semantics == Semantics::fuzzc && !term_specs()[p_.terms[k.index].spec].takagi_sugeno)
      return Clauses{Cube{s}};
    if (!is_step(s)) return std::nullopt;
    auto a = clauses(k.a, leaves), b = clauses(k.b, leaves);
    if (!a || !b) return std::nullopt;
    if (k.op == Op::snorm) {
      a->insert(a->end(), b->begin(), b->end());
      return a->size() > max_clauses ? std::nullopt : a;
    }
    if (a->size() * b->size() > max_clauses) return std::nullopt;
    Clauses product;
    for (const Cube& x : *a)
      for (const Cube& y : *b) {
        Cube c;
        std::merge(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(c));
        product.push_back(std::move(c));
      }
    return product;
  }

  bool is_step(Slot s) const {
    const SystemProgram::Instruction& k = p_.code[s];
    return (k.op == min_.op && k.index == min_.spec) || (k.op == max_.op && k.index == max_.spec);
  }

  /// max over `cubes` of min over each cube's slots, the slot most cubes share taken out
  /// first; nullopt for the constant 1, which only an emptied cube can give.
  std::optional<Slot> factor(StepBuilder& steps, std::vector<Cube> cubes) const {
    std::sort(cubes.begin(), cubes.end());
    cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
    if (std::any_of(cubes.begin(), cubes.end(), [](const Cube& c) { return c.empty(); })) return std::nullopt;
    if (cubes.size() == 1) return steps.fold(min_, cubes.front(), 0);

    std::map<Slot, std::size_t> count;
    for (const Cube& c : cubes)
      for (const Slot s : c) ++count[s];
    const auto best = std::max_element(count.begin(), count.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (best->second < 2) {
      std::vector<Slot> terms;
      for (const Cube& c : cubes) terms.push_back(steps.fold(min_, c, 0));
      return steps.fold(max_, terms, 0);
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
    const auto rest = factor(steps, std::move(with));
    const Slot shared = rest ? steps.step(min_, common, *rest) : common;
    if (without.empty()) return shared;
    const auto others = factor(steps, std::move(without));
    return others ? steps.step(max_, shared, *others) : others;
  }

 private:
  const SystemProgram& p_;
  StepOp min_, max_;
};

/// Per slot: whether something other than the activations in `replaced` reads it — an
/// instruction that is not a lattice step, the outputs, the rankings — directly or
/// through lattice steps.
std::vector<bool> still_read(const SystemProgram& p, const Factoring& lattice, const std::set<Slot>& replaced) {
  std::vector<bool> read(p.code.size(), false);
  const auto root = [&](Slot s) {
    if (!replaced.contains(s)) read[s] = true;
  };
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    if (!lattice.is_step(static_cast<Slot>(s))) for_each_operand(p.code[s], root);
  }
  for (const SystemProgram::Output& out : p.outputs) {
    for (const auto& a : out.activations) root(a.degree), root(a.fired);
    root(out.any_fired), root(out.value);
  }
  for (const SystemProgram::Ranking& r : p.rankings)
    for (const Slot d : r.degrees) root(d);
  root(p.any_rule_fired);
  for (std::size_t s = p.code.size(); s-- > 0;)
    if (read[s] && lattice.is_step(static_cast<Slot>(s))) root(p.code[s].a), root(p.code[s].b);
  return read;
}

}  // namespace

SystemProgram factor_lattice(SystemProgram p) {
  const Factoring lattice(p);
  // The activations to factor: lattice expressions with a step in them, and where their new steps go.
  std::map<Slot, Clauses> factored;
  Factoring::Leaves leaves;
  for (const SystemProgram::Output& out : p.outputs)
    for (const auto& a : out.activations) {
      if (factored.contains(a.degree) || !lattice.is_step(a.degree)) continue;
      Factoring::Leaves met = leaves;
      auto clauses = lattice.clauses(a.degree, met);
      if (!clauses) continue;
      leaves = met;
      factored.emplace(a.degree, std::move(*clauses));
    }
  if (factored.empty()) return p;
  const Slot after_leaves = leaves.end;
  std::set<Slot> replaced;
  for (const auto& [slot, clauses] : factored) replaced.insert(slot);
  // The new steps are written right after the last leaf: whatever reads an activation must come later.
  for (std::size_t s = 0; s < after_leaves; ++s) {
    bool reads_one = false;
    for_each_operand(p.code[s], [&](Slot operand) { reads_one = reads_one || replaced.contains(operand); });
    if (reads_one) return p;
  }
  const std::vector<bool> read = still_read(p, lattice, replaced);

  SystemProgram q = p;
  q.code.clear();
  q.notes.clear();
  q.origins.clear();
  std::vector<Slot> renamed(p.code.size(), 0);
  const auto copy = [&](std::size_t s) {
    if (lattice.is_step(static_cast<Slot>(s)) && !read[s]) return;
    SystemProgram::Instruction k = p.code[s];
    for_each_operand(k, [&](Slot& operand) { operand = renamed[operand]; });
    renamed[s] = static_cast<Slot>(q.code.size());
    q.code.push_back(k);
    q.notes.push_back(p.notes[s]);
    q.origins.push_back(p.origins[s]);
  };
  for (std::size_t s = 0; s < after_leaves; ++s) copy(s);
  StepBuilder steps(q);
  std::map<Slot, Slot> activation;  // old slot → its factored slot
  for (const SystemProgram::Output& out : p.outputs)
    for (const auto& a : out.activations) {
      const auto found = factored.find(a.degree);
      if (found == factored.end() || activation.contains(a.degree)) continue;
      std::vector<Cube> cubes = found->second;
      for (Cube& c : cubes)
        for (Slot& s : c) s = renamed[s];
      // An empty set of clauses came from a 0 and an emptied cube from a 1: both were met.
      activation[a.degree] = cubes.empty() ? renamed[leaves.zero.value_or(0)]
                                           : lattice.factor(steps, std::move(cubes)).value_or(renamed[leaves.one.value_or(0)]);
    }
  for (const auto& [old, slot] : activation) renamed[old] = slot;
  for (std::size_t s = after_leaves; s < p.code.size(); ++s)
    if (!activation.contains(static_cast<Slot>(s))) copy(s);

  for (SystemProgram::Output& out : q.outputs) {
    for (auto& a : out.activations) a.degree = renamed[a.degree], a.fired = renamed[a.fired];
    out.any_fired = renamed[out.any_fired], out.value = renamed[out.value];
  }
  for (SystemProgram::Ranking& r : q.rankings)
    for (Slot& d : r.degrees) d = renamed[d];
  q.any_rule_fired = renamed[q.any_rule_fired];
  return q;
}

}  // namespace fuzzy::pass
