#pragma once
#include <string>

#include "fuzzy/plant/closed_loop.hpp"

namespace segway_sim {

/// One run as the thesis's Figures 16-19 / 25-28: angles, wheel speeds with
/// their mean, motor voltages, the scenario's commands (M1, h, f), and the
/// user's silhouette at six instants. SVG text.
[[nodiscard]] std::string figure(const fuzzy::plant::Trajectory& run, const fuzzy::plant::Scenario& scenario);

}  // namespace segway_sim
