#pragma once
// The rule maps of a file, for `fuzzc table`, `plot` and `report`: a .fuzzy file's as it writes
// them, or the grids the rules of any other form.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/plot/plots.hpp"

namespace fuzzc {

/// Each map of the .fuzzy file at `path`, which must already have loaded (as a
/// System, whose `output_index` names its outputs): its title (the
/// comment above it), outputs and 'when' clause, and its grid, labels with
/// their hedges as written.
[[nodiscard]] std::vector<fuzzy::plot::RuleMap> rule_maps(const std::string& path, const std::function<std::size_t(std::string_view)>& output_index);

/// The maps `table`, `plot` and `report` show of the file at `path`, read as
/// `system`: a .fuzzy file's maps as it writes them, else the grids its rules
/// form (fuzzy::plot::rule_grids).
[[nodiscard]] std::vector<fuzzy::plot::RuleMap> maps_of(const std::string& path, const fuzzy::System& system);

}  // namespace fuzzc
