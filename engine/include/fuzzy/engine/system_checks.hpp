#pragma once
// Warnings about a System that reads and runs, but likely not as its author meant.

#include <string>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct SystemWarning {
  std::string origin;  ///< where the variable was declared ("Laundry.fll:15")
  std::string message;
};

/// For each output defuzzified over a sample grid (Centroid, Bisector, the
/// maxima): a term whose membership exceeds `cut_off_warning` just beyond the
/// output's range (the defuzzifier never sees that part: a shoulder, or a
/// Gaussian's tail when it is more than a tail), and a term so narrow that the
/// grid samples it fewer than `min_samples` times. For a Tsukamoto (or
/// Automatic) weighted output: a term that is not monotonic, which fuzzylite
/// does not invert but reads at the activation degree.
[[nodiscard]] std::vector<SystemWarning> warnings(const System& system);

inline constexpr double cut_off_warning = 0.01;

/// Fewer samples than this across a term's support get a warning.
inline constexpr int min_samples = 4;

}  // namespace fuzzy
