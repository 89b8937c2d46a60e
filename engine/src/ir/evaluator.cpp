#include "fuzzy/engine/evaluator.hpp"

#include "fuzzy/engine/pairwise.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace fuzzy {
namespace {

// Selects on one-lane vectors: GCC turns ?: chains over constants (the clamp)
// into compare-and-jump, but a vector select is always min, max or a blend, so
// the kernel has no floating-point compare feeding a branch (the
// evaluator_branch_free test checks its disassembly). Same values as std::min,
// std::max and shapes.hpp's membership().
#if defined(__GNUC__)
typedef double lane __attribute__((vector_size(sizeof(double))));
inline double lo(double a, double b) noexcept {
  const lane x{a}, y{b};
  return (y < x ? y : x)[0];
}
inline double hi(double a, double b) noexcept {
  const lane x{a}, y{b};
  return (x < y ? y : x)[0];
}
/// zero < den ? value : fallback
inline double fired_or(double den, double value, double fallback) noexcept {
  const lane d{den}, zero{0.0}, x{value}, y{fallback};
  return (zero < d ? x : y)[0];
}
#else
inline double lo(double a, double b) noexcept { return min_keep_first(a, b); }
inline double hi(double a, double b) noexcept { return std::max(a, b); }
inline double fired_or(double den, double value, double fallback) noexcept { return 0.0 < den ? value : fallback; }
#endif

/// membership() of shapes.hpp: clamp(min(r0, r1), 0, 1), NaN -> 0.
inline double clamped_membership(const Ramps& r, double x) noexcept {
  const double floor = hi(0.0, lo(r[0](x), r[1](x)));
  return lo(floor, 1.0);
}

}  // namespace

Evaluator::Evaluator(const SystemProgram& program) : Evaluator(fuzzc_form(program)) {}

Evaluator::Evaluator(const FuzzcForm& program)
    : input_count_(program.inputs.size()), values_(program.slot_count(), 0.0), kernel_(pick(program.operators)) {
  values_[FuzzcForm::zero_slot] = 0.0;
  values_[FuzzcForm::one_slot] = 1.0;
  for (const auto& m : program.memberships) {
    membership_input_.push_back(m.input);
    membership_ramps_.push_back(m.ramps);
  }

  // Depth of each slot; steps of one depth and kind form a run. New slot numbers
  // follow the run order, so each run writes a contiguous range.
  const std::size_t first_step = program.step_slot(0);
  std::vector<std::uint32_t> depth(program.slot_count(), 0);
  for (std::size_t s = 0; s < program.steps.size(); ++s) {
    const auto& step = program.steps[s];
    depth[first_step + s] = 1 + std::max(depth[step.a], depth[step.b]);
  }
  std::vector<std::size_t> order(program.steps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return std::pair(depth[first_step + x], program.steps[x].kind) < std::pair(depth[first_step + y], program.steps[y].kind);
  });
  std::vector<std::uint32_t> renumber(program.slot_count());
  std::iota(renumber.begin(), renumber.begin() + static_cast<std::ptrdiff_t>(first_step), 0u);
  for (std::size_t i = 0; i < order.size(); ++i) renumber[first_step + order[i]] = static_cast<std::uint32_t>(first_step + i);

  operand_a_.assign(program.slot_count(), 0);
  operand_b_.assign(program.slot_count(), 0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& step = program.steps[order[i]];
    const auto slot = static_cast<std::uint32_t>(first_step + i);
    operand_a_[slot] = renumber[step.a];
    operand_b_[slot] = renumber[step.b];
    const bool conjoin = step.kind == FuzzcForm::StepKind::conjoin;
    const auto d = depth[first_step + order[i]];
    if (runs_.empty() || runs_.back().conjoin != conjoin || depth[first_step + order[i - 1]] != d)
      runs_.push_back({slot, slot + 1, conjoin});
    else
      runs_.back().end = slot + 1;
  }

  term_begin_.push_back(0);
  for (const auto& output : program.outputs) {
    for (const auto& term : output.terms) {
      term_activation_.push_back(renumber[term.activation]);
      term_value_.push_back(term.value);
    }
    term_begin_.push_back(static_cast<std::uint32_t>(term_activation_.size()));
    output_defaults_.push_back(output.default_value);
    sums_.resize(std::max(sums_.size(), output.terms.size()));
    auto& products = products_.emplace_back();  // act * 0 adds nothing: only the other terms
    for (std::uint32_t t = term_begin_[term_begin_.size() - 2]; t < term_begin_.back(); ++t)
      if (term_value_[t] != 0.0) products.push_back(t);
  }
}

template <std::size_t C, std::size_t A, std::size_t D>
void Evaluator::kernel(Evaluator& e, const double* inputs, double* outputs) noexcept {
  constexpr auto conjoin = conjunction_specs[C].combine;
  constexpr auto aggregate = aggregation_specs[A].combine;
  constexpr auto finish = defuzzifier_specs[D].finish;
  double* v = e.values_.data();
  const std::size_t memberships = e.membership_ramps_.size();
  for (std::size_t m = 0; m < memberships; ++m)
    v[FuzzcForm::first_membership + m] = clamped_membership(e.membership_ramps_[m], inputs[e.membership_input_[m]]);
  const std::uint32_t* a = e.operand_a_.data();
  const std::uint32_t* b = e.operand_b_.data();
  for (const Run& run : e.runs_) {
    if (run.conjoin)
      for (std::uint32_t s = run.begin; s < run.end; ++s) v[s] = conjoin(v[a[s]], v[b[s]]);
    else
      for (std::uint32_t s = run.begin; s < run.end; ++s) v[s] = aggregate(v[a[s]], v[b[s]]);
  }
  for (std::size_t o = 0; o + 1 < e.term_begin_.size(); ++o) {
    double* sums = e.sums_.data();
    std::size_t count = 0;
    for (const std::uint32_t t : e.products_[o]) sums[count++] = v[e.term_activation_[t]] * e.term_value_[t];
    const double num = pairwise_sum(std::span(sums, count));
    count = 0;
    for (std::uint32_t t = e.term_begin_[o]; t < e.term_begin_[o + 1]; ++t) sums[count++] = v[e.term_activation_[t]];
    const double den = pairwise_sum(std::span(sums, count));
    outputs[o] = fired_or(den, finish(num, den), e.output_defaults_[o]);
  }
}

Evaluator::Kernel Evaluator::pick(const Operators& ops) {
  // Every (conjunction, aggregation, defuzzifier) triple of the spec lists, instantiated once.
  constexpr std::size_t nc = conjunction_specs.size(), na = aggregation_specs.size(), nd = defuzzifier_specs.size();
  constexpr auto table = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array<Kernel, sizeof...(I)>{&kernel<I / (na * nd), (I / nd) % na, I % nd>...};
  }(std::make_index_sequence<nc * na * nd>{});
  return table[(ops.conjunction * na + ops.aggregation) * nd + ops.defuzzifier];
}

void Evaluator::evaluate(std::span<const double> inputs, std::span<double> outputs) noexcept {
  kernel_(*this, inputs.data(), outputs.data());
}

std::vector<double> Evaluator::evaluate(std::span<const double> inputs) {
  if (inputs.size() != input_count_) throw std::invalid_argument("wrong number of inputs");
  std::vector<double> outputs(output_count());
  evaluate(inputs, outputs);
  return outputs;
}

}  // namespace fuzzy
