#pragma once
// The rule maps of a .fuzzy file as it writes them, for `fuzzc table`, `plot` and `report`.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/plot/plots.hpp"

namespace fuzzc {

/// Each map of the .fuzzy file at `path`, which must already have loaded (as a
/// Model or a System, whose `output_index` names its outputs): its title (the
/// comment above it), outputs and 'when' clause, and its grid, labels with
/// their hedges as written.
[[nodiscard]] std::vector<fuzzy::plot::RuleMap> rule_maps(const std::string& path, const std::function<std::size_t(std::string_view)>& output_index);

}  // namespace fuzzc
