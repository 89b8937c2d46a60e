#pragma once
// A System in fuzzc's own semantics (Semantics::fuzzc) read back in the .fuzzy
// file's terms: each input term as the thesis's shape it is, each input's
// extent, the operators by the file's names. The DSL's lowering writes such a
// System; the compiler, the exporters and the pictures read it through these.

#include <cstddef>
#include <span>
#include <vector>

#include "fuzzy/engine/operators.hpp"
#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct Range {
  double low = 0.0;
  double high = 0.0;
};

/// A fuzzc-semantics input term as the .fuzzy file writes it: its shape and
/// breakpoints (the lowering's inverse: Ramp(b, a) falling is shoulder_left(a, b)).
struct FuzzcShape {
  std::size_t shape;  ///< into shape_specs
  std::vector<double> breakpoints;
};
[[nodiscard]] FuzzcShape fuzzc_shape(const Term& term);

/// A fuzzc-semantics input's extent: its range (if it has one) widened to hold
/// every breakpoint, the breakpoints' span without one; beyond it each membership is constant.
[[nodiscard]] Range fuzzc_extent(const SystemInput& input);
/// The same of a range [low, high] (infinite: none) and terms.
[[nodiscard]] Range fuzzc_extent(double low, double high, std::span<const Term> terms);

/// The operators of a System in fuzzc's semantics, by the .fuzzy file's names.
[[nodiscard]] Operators fuzzc_operators(const System& system);
/// The same of a rule block's t-norm, an output's aggregation and weighted defuzzifier
/// (into tnorm_specs, snorm_specs, weighted_defuzzifier_specs; no_operator: none given).
[[nodiscard]] Operators fuzzc_operators(std::size_t tnorm, std::size_t snorm, std::size_t defuzzifier);

}  // namespace fuzzy
