#pragma once
#include <charconv>
#include <cmath>
#include <string>

namespace fuzzy {

/// `value` as the shortest text that reads back to the same number.
template <class T>
[[nodiscard]] std::string shortest(T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

/// shortest, with any NaN written "nan" (its sign means nothing to a reader;
/// infinities come out as inf and -inf): how files and tables write numbers.
[[nodiscard]] inline std::string number_text(double value) { return std::isnan(value) ? "nan" : shortest(value); }

}  // namespace fuzzy
