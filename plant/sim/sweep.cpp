// segway-sim sweep: every (q, constant M1) for a while, bounded or not, as CSV and heatmaps.

#include <fmt/format.h>

#include "fuzzy/engine/csv.hpp"
#include "fuzzy/engine/output_file.hpp"
#include "fuzzy/plant/parallel.hpp"
#include "fuzzy/plot/svg.hpp"
#include "sim.hpp"

namespace segway_sim {
namespace {

/// "low:high:step" as the values low, low + step, ... up to high (within a hundredth of a step).
std::vector<double> grid(std::string_view option, std::string_view text) {
  const auto first = text.find(':'), second = text.rfind(':');
  if (first == std::string_view::npos || first == second) throw Usage(fmt::format("{} takes LOW:HIGH:STEP, not '{}'", option, text));
  const double low = number(option, text.substr(0, first)), high = number(option, text.substr(first + 1, second - first - 1)),
               step = number(option, text.substr(second + 1));
  if (!(step > 0) || high < low || (high - low) / step > 1e5) throw Usage(fmt::format("{}: '{}' is not a grid LOW <= HIGH, STEP > 0", option, text));
  std::vector<double> values;
  for (long k = 0; low + static_cast<double>(k) * step <= high + step * 0.01; ++k) values.push_back(low + static_cast<double>(k) * step);
  return values;
}

/// One controller's map: each (q, M1) run, bounded or not, with its peak lean.
struct SweepCell {
  const char* status = "bounded";
  double lean = 0;  ///< the trunk from vertical, |phi1 + phi3|
};

std::vector<SweepCell> sweep_cells(std::string_view controller, const std::vector<double>& qs, const std::vector<double>& torques, double bd,
                                   const PlantChoice& plant, double seconds) {
  std::vector<SweepCell> cells(qs.size() * torques.size());
  if (is_fuzzy(controller) && plant.model != "nonlinear") {
    // A user's torques advance together through the header's structure-of-arrays form.
    const BatchFuzzyController batch = fuzzy_batch(controller);
    parallel_for(qs.size(), [&](std::size_t row) {
      const Parameters p = thesis_parameters(qs[row], bd);
      const auto runs = sweep_fuzzy(sample(linear_model(plant.model, p)), torques, seconds, batch);
      for (std::size_t c = 0; c < runs.size(); ++c)
        cells[row * torques.size() + c] = {runs[c].diverged_at ? "diverged" : "bounded", runs[c].peak_lean};
    });
    return cells;
  }
  // Each (q, M1) run on its own: spread over the cores, gathered in grid order.
  parallel_for(cells.size(), [&](std::size_t i) {
    const Trajectory t = simulate(controller, qs[i / torques.size()], bd, constant_torque(torques[i % torques.size()], seconds), plant);
    for (const auto& x : t.x) cells[i].lean = std::max(cells[i].lean, std::abs(x[0] + x[2]));
    cells[i].status = t.fell_at ? "fell" : t.diverged_at ? "diverged" : "bounded";
  });
  return cells;
}

}  // namespace

int sweep(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--m1", "--bd", "--csv", "--plot", "--model", "--saturation", "--current-limit", "--noise",
                                  "--encoder", "--delay", "--seed", "--substeps", "--seconds"}, true);
  const auto qs = grid("--q", o.q_grid), torques = grid("--m1", o.m1_grid);
  std::string csv = "controller,q,M1,status,peak_lean\n";
  std::vector<fuzzy::plot::Panel> panels;
  for (const auto controller : listed(o.controller)) {
    const double bd = o.bd.value_or(default_bd(controller));
    const auto cells = sweep_cells(controller, qs, torques, bd, o.plant, o.seconds);
    fuzzy::plot::Heatmap map;
    map.x = {torques.front(), torques.back()};
    map.y = {qs.front(), qs.back()};
    map.columns = torques.size();
    map.rows = qs.size();
    map.label = "peak lean [rad]";
    map.diverging = false;
    std::size_t bounded = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool held = std::string_view(cells[i].status) == "bounded";
      bounded += held;
      map.values.push_back(held ? cells[i].lean : std::nan(""));
      csv += fmt::format("{},{},{},{},{}\n", controller, fuzzy::csv::format_number(qs[i / torques.size()]),
                         fuzzy::csv::format_number(torques[i % torques.size()]), cells[i].status, fuzzy::csv::format_number(cells[i].lean));
    }
    fmt::print("{} bd = {}{}: {} of {} runs (q {} x M1 {}, {} s each) bounded, the rest {}\n", controller, bd,
               o.plant.model == "thesis" ? "" : ", " + o.plant.model + " plant", bounded, cells.size(), o.q_grid, o.m1_grid, o.seconds,
               o.plant.model == "nonlinear" ? "fell or diverged" : "diverged");
    auto panel = fuzzy::plot::panel(fmt::format("{} (bd = {})", controller, bd), "constant M1 [N·m]", "q (user's size)");
    panel.heatmap = std::move(map);
    panels.push_back(std::move(panel));
  }
  // One colour scale for every map, so that side by side they compare.
  fuzzy::plot::Interval leans{0, 0};
  for (const auto& p : panels)
    for (const double v : p.heatmap->values)
      if (std::isfinite(v)) leans.high = std::max(leans.high, v);
  for (auto& p : panels) p.heatmap->scale = leans;
  if (!o.csv.empty()) fuzzy::write_atomically(o.csv, csv);
  if (!o.plot.empty())
    fuzzy::write_atomically(o.plot, fuzzy::plot::render_svg(fmt::format("Peak lean |phi1 + phi3| under a constant hip torque held {} s, {} plant (grey: {})",
                                                           o.seconds, o.plant.model,
                                                           o.plant.model == "nonlinear" ? "fell or diverged" : "diverged"),
                                               panels, {static_cast<int>(panels.size()), 820, 560}));
  return exit_ok;
}

}  // namespace segway_sim
