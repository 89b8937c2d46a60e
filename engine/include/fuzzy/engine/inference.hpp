#pragma once
// The reference interpreter for a System: fuzzylite 6's Engine::process,
// step for step, with its state made explicit.
//
//   x_i      = lock-range ? clamp(value_i, range) : value_i
//   for each enabled rule block, in file order:
//     d_r    = weight_r · antecedent_r          (and = conjunction, or = disjunction,
//                                              hedges applied last-written first)
//     the activation method picks the rules to trigger and their order;
//     a rule triggers when d_r > tolerance, adding (term, degree, implication)
//     to each enabled output it concludes (a conclusion's hedges change the
//     degree for it and for the conclusions after it)
//   for each enabled output, in file order:
//     nothing activated -> the last finite value (lock-previous) or the default
//     otherwise         -> its defuzzifier over the activated terms
//     then lock-range clamps
//
// State: each output's value from the call before, which lock-previous reads
// and Function terms see; fuzzylite keeps it inside its Engine, here the caller
// owns it, so one system can serve many independent streams.

#include <span>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct SystemState {
  std::vector<double> values;    ///< each output's current value (NaN at first)
  std::vector<double> previous;  ///< each output's last finite value (NaN when none)
};

[[nodiscard]] SystemState initial_state(const System& system);

/// Every intermediate value of one evaluation, for `fuzzc explain` and tests.
struct SystemTrace {
  std::vector<double> inputs;                  ///< after lock-range
  std::vector<std::vector<double>> memberships;  ///< [input][term] at those values, as the rules read them
  std::vector<std::vector<double>> degrees;    ///< [block][rule], after the weight (and the activation method)
  std::vector<std::vector<Firing>> fired;      ///< [block] in firing order, as triggered
  std::vector<std::vector<Activated>> activated;  ///< [output] in firing order
  std::vector<double> outputs;
  /// With `record_conditions`, each condition node's value when its rule's
  /// degree was taken, [block][rule][node] (hedges applied): for `fuzzc explain`.
  bool record_conditions = false;
  std::vector<std::vector<std::vector<double>>> conditions;
};

/// The activation of the output's term `term` from what was `activated` for
/// it: the output's aggregation over them (their sum without one), from 0.
/// What a chained rule tests, and under fuzzc semantics what is averaged.
[[nodiscard]] double term_activation(const SystemOutput& output, std::span<const Activated> activated, std::size_t term,
                                     const Tolerance& tolerance);

/// Evaluates `system` at `inputs` (one per input, declaration order),
/// advancing `state`. Throws std::invalid_argument on a size mismatch.
void evaluate(const System& system, std::span<const double> inputs, SystemState& state, SystemTrace& trace);

/// The outputs only (declaration order).
[[nodiscard]] std::vector<double> evaluate(const System& system, std::span<const double> inputs, SystemState& state);

}  // namespace fuzzy
