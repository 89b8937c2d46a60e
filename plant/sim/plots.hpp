#pragma once
#include <string>

#include "fuzzy/plant/closed_loop.hpp"

namespace segway_sim {

/// One run as the thesis's Figures 16-19 / 25-28: angles, wheel speeds with
/// their mean, motor voltages, and the user's silhouette at six instants. SVG text.
[[nodiscard]] std::string figure(const fuzzy::plant::Trajectory& run);

}  // namespace segway_sim
