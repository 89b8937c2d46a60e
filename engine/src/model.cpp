#include "fuzzy/engine/model.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzy {
namespace {
template <class Variables>
std::optional<std::size_t> index_by_name(const Variables& variables, std::string_view name) {
  const auto it = std::find_if(variables.begin(), variables.end(), [&](const auto& v) { return v.name == name; });
  if (it == variables.end()) return std::nullopt;
  return static_cast<std::size_t>(it - variables.begin());
}
}  // namespace

Range extent(const InputVariable& input) {
  Range range = input.range.value_or(Range{INFINITY, -INFINITY});
  for (const auto& t : input.terms)
    for (const double b : t.breakpoints) range.low = std::min(range.low, b), range.high = std::max(range.high, b);
  return range;
}

std::optional<std::size_t> Model::input_index(std::string_view name) const noexcept {
  return index_by_name(inputs, name);
}

std::optional<std::size_t> Model::output_index(std::string_view name) const noexcept {
  return index_by_name(outputs, name);
}

}  // namespace fuzzy
