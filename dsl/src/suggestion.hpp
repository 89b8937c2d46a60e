#pragma once
// "Did you mean": the hint every reader adds to an unknown name.

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// Levenshtein distance: insertions, deletions and substitutions of one byte.
[[nodiscard]] inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" when one candidate is close enough to be a typo (within a
/// third of the name's length, at least 2 edits, and keeping some of it: 'M' is
/// not a typo of 'L'), else "".
template <class Names>
[[nodiscard]] std::string suggestion(std::string_view wrong, const Names& candidates) {
  std::string_view best;
  std::size_t best_distance = std::min(std::max<std::size_t>(2, wrong.size() / 3) + 1, wrong.size());
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(wrong, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  }
  return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
}

/// Every input's and output's name.
[[nodiscard]] inline std::vector<std::string> variable_names(const System& system) {
  std::vector<std::string> names = names_of(system.inputs);
  for (const auto& out : system.outputs) names.push_back(out.name);
  return names;
}

}  // namespace fuzzy::dsl
