#pragma once
// How FLL and .fuzzy spell the entries of the engine's spec lists.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace fuzzy::dsl {

/// FLL writes fuzzylite's class names (`SigmoidDifference`); .fuzzy writes them in snake case (`sigmoid_difference`).
enum class Spelling { fll, fuzzy };

[[nodiscard]] std::string spelled(std::string_view keyword, Spelling spelling);

template <class Specs>
[[nodiscard]] std::optional<std::size_t> find_spelled(const Specs& specs, std::string_view word, Spelling spelling) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (spelled(specs[i].keyword, spelling) == word) return i;
  return std::nullopt;
}

/// "a, b or c" in the spelling.
template <class Specs>
[[nodiscard]] std::string spelled_list(const Specs& specs, Spelling spelling) {
  std::string out;
  for (std::size_t i = 0; i < specs.size(); ++i)
    out += (i == 0 ? "" : i + 1 == specs.size() ? " or " : ", ") + spelled(specs[i].keyword, spelling);
  return out;
}

}  // namespace fuzzy::dsl
