#pragma once
// Exporters to other fuzzy tools' formats, from the lowered model.

#include <string>

#include "fuzzy/engine/model.hpp"

namespace fuzzy {

/// The model in fuzzylite's FLL. fuzzylite's Takagi–Sugeno average runs over
/// rules, fuzzc's over output terms after aggregating their rules; with max
/// aggregation each output term becomes one rule whose antecedent joins its
/// rules with `or` (Maximum), with sum one rule per rule. Either way fuzzylite
/// computes fuzzc's value, except that it treats activations below its
/// tolerance (1e-6 by default) as 0.
[[nodiscard]] std::string export_fll(const Model& model);

}  // namespace fuzzy
