#pragma once
// The rule maps of a .fuzzy file as it writes them, for `fuzzc table`, `plot` and `report`.

#include <string>
#include <vector>

#include "fuzzy/engine/model.hpp"
#include "fuzzy/plot/model_plots.hpp"

namespace fuzzc {

/// Each map of the file at `path`, which must already have loaded into `model`:
/// its title (the comment above it), outputs and 'when' clause, and its grid.
[[nodiscard]] std::vector<fuzzy::plot::RuleMap> rule_maps(const std::string& path, const fuzzy::Model& model);

}  // namespace fuzzc
