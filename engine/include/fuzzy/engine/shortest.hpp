#pragma once
#include <charconv>
#include <string>

namespace fuzzy {

/// `value` as the shortest text that reads back to the same number.
template <class T>
[[nodiscard]] std::string shortest(T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

}  // namespace fuzzy
