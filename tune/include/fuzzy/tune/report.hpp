#pragma once
// What `fuzzc tune` prints and writes of a search.

#include <string>

#include "fuzzy/tune/search.hpp"

namespace fuzzy::tune {

/// The Markdown report: the settings, the best score over the search, the parameters' factors
/// and numbers, each user before and after.
[[nodiscard]] std::string report(const std::string& file, const Tuning& tuning, const Search& search, const Score& before,
                                 const std::string& algorithms, double seconds);

/// Every evaluation as CSV: its phase, score, the best so far, the smallest torque held, the factors.
[[nodiscard]] std::string history_csv(const Tuning& tuning, const Search& search);

}  // namespace fuzzy::tune
