#include "fuzzy/engine/model.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzy/engine/spec_list.hpp"

namespace fuzzy {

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
