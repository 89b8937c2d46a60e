// segway-sim run: one controller through one scenario, as CSV and plots.

#include <fmt/format.h>

#include <filesystem>

#include "fuzzy/engine/output_file.hpp"
#include "plots.hpp"
#include "sim.hpp"

namespace segway_sim {
int run(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--bd", "--scenario", "--csv", "--plots", "--model", "--saturation", "--current-limit",
                                  "--noise", "--encoder", "--delay", "--seed", "--substeps"});
  const Scenario scenario = scenario_named(o.scenario, o.q);
  const Trajectory t = simulate(o.controller, o.q, o.bd.value_or(default_bd(o.controller)), scenario, o.plant);
  if (!o.csv.empty()) fuzzy::write_atomically(o.csv, trajectory_csv(t, scenario));
  if (!o.plots.empty()) {
    std::filesystem::create_directories(o.plots);
    fuzzy::write_atomically(fmt::format("{}/{}_q{:.1f}.svg", o.plots, o.controller, o.q), segway_sim::figure(t, scenario));
  }
  const Summary s = summarise(t);
  fmt::print("{} q = {} bd = {} scenario {}: {} samples; |phi1| max {:.4f} rad, |phi3| max {:.5f} rad, |u| max {:.2f} V\n", o.controller,
             o.q, t.bd, scenario.name, t.x.size(), s.peak_phi1, s.peak_phi3, s.peak_voltage);
  if (t.diverged_at || t.fell_at) fmt::print("{}\n", divergence_note(t));
  return exit_ok;
}

}  // namespace segway_sim
