#include "fuzzy/engine/mirror.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <set>

#include "fuzzy/engine/operators.hpp"

namespace fuzzy {
namespace {

using Slot = FuzzcForm::Slot;
using Clause = std::vector<Slot>;  // a conjunction of memberships, sorted
using Form = std::vector<Clause>;  // a disjunction of clauses: sorted, none containing another

constexpr std::size_t max_clauses = 4096;
constexpr std::size_t max_inputs = 8;  // 8! orders of the inputs at most

/// Sorts and removes duplicate and absorbed clauses (c ⊇ d makes d ∨ c = d).
Form reduced(Form f) {
  std::sort(f.begin(), f.end(), [](const Clause& a, const Clause& b) { return a.size() != b.size() ? a.size() < b.size() : a < b; });
  f.erase(std::unique(f.begin(), f.end()), f.end());
  Form kept;
  for (auto& c : f)
    if (std::none_of(kept.begin(), kept.end(), [&](const Clause& d) { return std::includes(c.begin(), c.end(), d.begin(), d.end()); }))
      kept.push_back(std::move(c));
  std::sort(kept.begin(), kept.end());
  return kept;
}

/// Every slot's reduced disjunctive normal form, or nullopt past max_clauses.
std::optional<std::vector<Form>> normal_forms(const FuzzcForm& p) {
  std::vector<Form> forms(p.slot_count());
  forms[FuzzcForm::one_slot] = {Clause{}};
  for (std::size_t m = 0; m < p.memberships.size(); ++m) forms[FuzzcForm::membership_slot(m)] = {Clause{FuzzcForm::membership_slot(m)}};
  for (std::size_t s = 0; s < p.steps.size(); ++s) {
    const auto& step = p.steps[s];
    const Form& a = forms[step.a];
    const Form& b = forms[step.b];
    Form f;
    if (step.kind == FuzzcForm::StepKind::aggregate) {
      f = a;
      f.insert(f.end(), b.begin(), b.end());
    } else {
      if (a.size() * b.size() > max_clauses) return std::nullopt;
      for (const auto& ca : a)
        for (const auto& cb : b) {
          Clause c;
          std::set_union(ca.begin(), ca.end(), cb.begin(), cb.end(), std::back_inserter(c));
          f.push_back(std::move(c));
        }
    }
    forms[p.step_slot(s)] = reduced(std::move(f));
    if (forms[p.step_slot(s)].size() > max_clauses) return std::nullopt;
  }
  return forms;
}

bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// The inputs an output's activations read, ascending.
std::vector<std::uint32_t> inputs_read(const FuzzcForm& p, const std::vector<Form>& forms, const FuzzcForm::Output& output) {
  std::set<std::uint32_t> read;
  for (const auto& term : output.terms)
    for (const auto& clause : forms[term.activation])
      for (const Slot s : clause) read.insert(p.memberships[s - FuzzcForm::first_membership].input);
  return {read.begin(), read.end()};
}

/// Per term: how many of its clauses test `input` — what a renaming must keep.
std::vector<std::size_t> signature(const FuzzcForm& p, const std::vector<Form>& forms, const FuzzcForm::Output& output, std::uint32_t input) {
  std::vector<std::size_t> counts;
  for (const auto& term : output.terms)
    counts.push_back(static_cast<std::size_t>(std::count_if(forms[term.activation].begin(), forms[term.activation].end(), [&](const Clause& c) {
      return std::any_of(c.begin(), c.end(), [&](Slot s) { return p.memberships[s - FuzzcForm::first_membership].input == input; });
    })));
  return counts;
}

bool renames(const std::vector<Form>& forms, const FuzzcForm::Output& a, const FuzzcForm::Output& b, const std::vector<Slot>& partner) {
  for (std::size_t k = 0; k < a.terms.size(); ++k) {
    Form mapped = forms[a.terms[k].activation];
    for (auto& clause : mapped) {
      for (Slot& s : clause) s = partner[s];
      std::sort(clause.begin(), clause.end());
    }
    std::sort(mapped.begin(), mapped.end());
    if (mapped != forms[b.terms[k].activation]) return false;
  }
  return true;
}

std::optional<std::vector<Slot>> find_partner(const FuzzcForm& p, const std::vector<Form>& forms, const FuzzcForm::Output& a, const FuzzcForm::Output& b) {
  if (a.terms.size() != b.terms.size() || !same_number(a.default_value, b.default_value)) return std::nullopt;
  for (std::size_t k = 0; k < a.terms.size(); ++k)
    if (!same_number(a.terms[k].value, b.terms[k].value)) return std::nullopt;
  const auto from = inputs_read(p, forms, a);
  auto to = inputs_read(p, forms, b);
  if (from.size() != to.size() || from.size() > max_inputs) return std::nullopt;
  std::vector<std::vector<Slot>> terms_of(p.inputs.size());
  for (std::size_t m = 0; m < p.memberships.size(); ++m) terms_of[p.memberships[m].input].push_back(FuzzcForm::membership_slot(m));
  std::vector<std::vector<std::size_t>> signature_a(p.inputs.size()), signature_b(p.inputs.size());
  for (const auto i : from) signature_a[i] = signature(p, forms, a, i);
  for (const auto i : to) signature_b[i] = signature(p, forms, b, i);
  do {
    bool fits = true;
    for (std::size_t i = 0; i < from.size() && fits; ++i)
      fits = terms_of[from[i]].size() == terms_of[to[i]].size() && signature_a[from[i]] == signature_b[to[i]];
    if (!fits) continue;
    for (std::uint32_t reversed = 0; reversed < (1u << from.size()); ++reversed) {
      std::vector<Slot> partner(p.slot_count());
      for (std::size_t s = 0; s < partner.size(); ++s) partner[s] = static_cast<Slot>(s);
      for (std::size_t i = 0; i < from.size(); ++i) {
        const auto& source = terms_of[from[i]];
        auto target = terms_of[to[i]];
        if ((reversed >> i) & 1u) std::reverse(target.begin(), target.end());
        for (std::size_t t = 0; t < source.size(); ++t) partner[source[t]] = target[t];
      }
      if (renames(forms, a, b, partner)) return partner;
    }
  } while (std::next_permutation(to.begin(), to.end()));
  return std::nullopt;
}

}  // namespace

std::optional<MirroredOutputs> find_mirrored_outputs(const FuzzcForm& program) {
  if (conjunction_specs[program.operators.conjunction].keyword != "min" || aggregation_specs[program.operators.aggregation].keyword != "max")
    return std::nullopt;
  const auto forms = normal_forms(program);
  if (!forms) return std::nullopt;
  for (std::size_t a = 0; a < program.outputs.size(); ++a)
    for (std::size_t b = a + 1; b < program.outputs.size(); ++b)
      if (auto partner = find_partner(program, *forms, program.outputs[a], program.outputs[b]))
        return MirroredOutputs{a, b, std::move(*partner)};
  return std::nullopt;
}

}  // namespace fuzzy
