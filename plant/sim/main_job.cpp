// segway-sim with no command: every controller on the thesis scenario, linear and nonlinear, as a table and plots.

#include <fmt/format.h>

#include <filesystem>

#include "fuzzy/engine/output_file.hpp"
#include "plots.hpp"
#include "sim.hpp"

namespace segway_sim {
namespace {

std::string seconds(const std::optional<double>& t, double window) {
  return t ? fmt::format("{:.2f} s", *t) : fmt::format("> {:.2f} s", window);
}

/// The comparison table; with `held_seconds`, a column of the largest constant M1 held that long too.
void print_table(const std::vector<std::string_view>& rows, const PlantChoice& plant, const std::string& dir, const std::string& prefix,
                 std::optional<double> held_seconds = std::nullopt) {
  const std::string held_head = held_seconds ? fmt::format(" {:>12}", fmt::format("held {:.0f} s", *held_seconds)) : "";
  fmt::print("{:<13} {:>4} {:>8} {:>12} {:>12} {:>10} {:>10} {:>9} {:>12}{}\n", "controller", "q", "bd", "forward", "turn",
             "|phi1| max", "|phi3| max", "|u| max", "M1 limit", held_head);
  fmt::print("{:<13} {:>4} {:>8} {:>12} {:>12} {:>10} {:>10} {:>9} {:>12}{}\n", "", "", "", "response", "response", "[rad]", "[rad]", "[V]",
             "[N·m]", held_seconds ? fmt::format(" {:>12}", "[N·m]") : "");
  for (const auto controller : rows) {
    for (const double q : {0.8, 1.0, 1.2}) {
      const double bd = default_bd(controller);
      const Scenario scenario = thesis_scenario(q);
      const Trajectory t = simulate(controller, q, bd, scenario, plant);
      const Summary s = summarise(t);
      // A stable linear loop holds every constant M1.
      const bool any = !is_fuzzy(controller) && plant.model != "nonlinear";
      const double limit = any ? INFINITY : bisected_limit(controller, q, bd, plant);
      // Held longer, never more: the 24 s limit bounds the search.
      const std::string held =
          held_seconds ? fmt::format(" {:>12}", limit_string(bisected_limit(controller, q, bd, plant, *held_seconds, limit))) : "";
      fmt::print("{:<13} {:>4.1f} {:>8} {:>12} {:>12} {:>10.4f} {:>10.5f} {:>9.2f} {:>12}{}  {}\n", controller, q, bd,
                 seconds(s.forward_response, 6.0), seconds(s.turn_response, 3.0), s.peak_phi1, s.peak_phi3, s.peak_voltage,
                 any ? "any (linear)" : limit_string(limit), held, divergence_note(t));
      fuzzy::write_atomically(fmt::format("{}/{}{}_q{:.1f}.svg", dir, prefix, controller, q), segway_sim::figure(t, scenario));
    }
  }
}

}  // namespace

int main_job() {
  const std::string dir = "plots";
  std::filesystem::create_directories(dir);
  fmt::print("Kiyohara (2011): the thesis scenario (24 s, T = 0.01 s) on the linearised plant.\n");
  fmt::print("Response: time for the signal to stay within 5% of the step: the mean wheel speed after f\n");
  fmt::print("goes -1 -> 0 (t = 18.01 s), the turn rate (alphaD_dot - alphaE_dot)/2 after h goes 0 -> 1 (t = 3 s).\n");
  fmt::print("M1 limit: the largest constant hip torque (h = f = 0) with every state within ±{} for 24 s.\n\n", divergence_bound);
  print_table({"fuzzy", "lqr", "lqr-discrete"}, {}, dir, "");

  PlantChoice nonlinear{"nonlinear", {}};
  nonlinear.conditions.voltage_limit = 24;
  fmt::print("\nThe same on the nonlinear plant (docs/plant.md), voltages saturated at ±24 V; lqr is K_ot as\n");
  fmt::print("state feedback, lqr-corrected the 100 Hz LQR designed on the corrected linear model. M1 limit:\n");
  fmt::print("also without the user falling (|phi3| or |phi1 + phi3| past pi/2); held 300 s: the same over 300 s.\n");
  fmt::print("fuzzy-tuned: rules/segway_tuned.fuzzy, the thesis's rules with the numbers 'fuzzc tune' found (docs/simulation.md).\n\n");
  print_table({"fuzzy", "fuzzy-tuned", "lqr", "lqr-corrected"}, nonlinear, dir, "nonlinear_", 300.0);
  fmt::print("\nPlots: {0}/<controller>_q<q>.svg and {0}/nonlinear_<controller>_q<q>.svg (angles, wheel speeds,\n"
             "voltages, commands, the user's silhouette).\n", dir);
  return exit_ok;
}

}  // namespace segway_sim
