#pragma once
// Warnings about a System that reads and runs, but likely not as its author meant.

#include <string>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct SystemWarning {
  std::string origin;  ///< where the variable or term was declared ("Laundry.fll:15")
  std::string message;
  std::vector<std::string> notes;  ///< what it lists, one line each
};

/// In any semantics: a variable or term no rule uses (an input counts as used
/// by a consequent that reads it: Linear, Function), and for each output whose
/// rules all conjoin plain propositions on inputs, the combinations of the terms
/// they test that fire no rule (up to `coverage_limit` combinations, the first
/// `uncovered_listed` of them as notes).
///
/// For each output defuzzified over a sample grid (Centroid, Bisector, the
/// maxima): a term whose membership exceeds `cut_off_warning` just beyond the
/// output's range (the defuzzifier never sees that part: a shoulder, or a
/// Gaussian's tail when it is more than a tail), and a term so narrow that the
/// grid samples it fewer than `min_samples` times. For a Tsukamoto (or
/// Automatic) weighted output: a term that is not monotonic, which fuzzylite
/// does not invert but reads at the activation degree.
[[nodiscard]] std::vector<SystemWarning> warnings(const System& system);

inline constexpr double cut_off_warning = 0.01;

/// Combinations checked for coverage at most, per output.
inline constexpr std::size_t coverage_limit = 1'000'000;
/// Uncovered combinations listed per output.
inline constexpr std::size_t uncovered_listed = 10;

/// Fewer samples than this across a term's support get a warning.
inline constexpr int min_samples = 4;

}  // namespace fuzzy
