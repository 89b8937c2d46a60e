#pragma once
// The reference interpreter: plain loops over the model, written to be read
// rather than to be fast. Every other evaluator is tested against it.
//
//   μ[i][t]   = clamp(min(ramp0(x_i), ramp1(x_i)), 0, 1)         membership
//   s[r]      = conj over the inputs r tests of μ[i][term]         strength
//   act[o][t] = aggr over the rules concluding term t of o of s[r] (starts at 0)
//   y[o]      = defuzz(Σ act·value, Σ act)  if Σ act > 0, else the output's default
//               (both sums added in pairwise order, fuzzy/engine/pairwise.hpp)
//
// With the default operators (min, max, weighted average) every term of the
// output counts in the denominator, a singleton at 0 included.
//
// Non-finite inputs: ±inf behaves like a value far beyond every breakpoint
// (shoulders saturate). NaN belongs to no term (every membership 0), so rules
// that test it do not fire; an output none of whose rules fire takes its
// default, NaN when none is given.

#include <span>
#include <vector>

#include "fuzzy/engine/model.hpp"

namespace fuzzy {

/// Every intermediate value of one evaluation, for `fuzzc explain` and tests.
struct Trace {
  std::vector<std::vector<double>> memberships;  ///< [input][term]
  std::vector<double> strengths;                 ///< [rule]
  std::vector<std::vector<double>> activations;  ///< [output][term]
  std::vector<double> outputs;                   ///< [output]
  std::vector<double> scratch;                   ///< working space for the sums
};

/// Evaluates `model` at `inputs` (one per input, declaration order) into
/// `trace`, reusing its storage. Throws std::invalid_argument on a size mismatch.
void evaluate(const Model& model, std::span<const double> inputs, Trace& trace);

/// The outputs only (declaration order).
[[nodiscard]] std::vector<double> evaluate(const Model& model, std::span<const double> inputs);

}  // namespace fuzzy
