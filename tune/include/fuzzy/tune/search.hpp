#pragma once
// The search over a Tuning's factors: NLopt on their logarithms within each
// group's bounds, phase after phase, every evaluation kept.

#include <nlopt.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/tune/tuning.hpp"

namespace fuzzy::tune {

/// One evaluation, as the history keeps it.
struct Visit {
  std::string phase;
  std::vector<double> factors;
  Score score;
};

struct Search {
  const Tuning* tuning = nullptr;
  std::string phase;
  std::vector<Visit> visits;
  std::size_t best = 0;
};

/// crs2 or isres (global), bobyqa or cobyla (local); nullopt for any other name.
[[nodiscard]] std::optional<nlopt::algorithm> algorithm_named(std::string_view name, bool global);

/// Up to `evaluations` of `algorithm` from x (the factors' logarithms), named `phase` in the
/// history; x ends at the best visit so far.
void run_phase(Search& search, nlopt::algorithm algorithm, std::string phase, std::size_t evaluations, std::vector<double>& x);

}  // namespace fuzzy::tune
