#include "fuzzy/engine/model.hpp"

#include <algorithm>

namespace fuzzy {
namespace {
template <class Variables>
std::optional<std::size_t> index_by_name(const Variables& variables, std::string_view name) {
  const auto it = std::find_if(variables.begin(), variables.end(), [&](const auto& v) { return v.name == name; });
  if (it == variables.end()) return std::nullopt;
  return static_cast<std::size_t>(it - variables.begin());
}
}  // namespace

std::optional<std::size_t> Model::input_index(std::string_view name) const noexcept {
  return index_by_name(inputs, name);
}

std::optional<std::size_t> Model::output_index(std::string_view name) const noexcept {
  return index_by_name(outputs, name);
}

}  // namespace fuzzy
