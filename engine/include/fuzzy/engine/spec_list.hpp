#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace fuzzy {

/// Index of the entry whose keyword is `keyword` in one of the spec lists
/// (shape_specs, conjunction_specs, ...).
template <class Specs>
[[nodiscard]] constexpr std::optional<std::size_t> find_spec(const Specs& specs, std::string_view keyword) noexcept {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].keyword == keyword) return i;
  return std::nullopt;
}

/// Index of the element whose `name` is `name` (a variable, a term), the first if several.
template <class Named>
[[nodiscard]] std::optional<std::size_t> index_by_name(const Named& items, std::string_view name) noexcept {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  return std::nullopt;
}

/// "a, b or c": the keywords of a spec list, for "expected ..." messages.
template <class Specs>
[[nodiscard]] std::string keywords_of(const Specs& specs) {
  std::string out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (i > 0) out += (i + 1 == specs.size()) ? " or " : ", ";
    out += specs[i].keyword;
  }
  return out;
}

}  // namespace fuzzy
