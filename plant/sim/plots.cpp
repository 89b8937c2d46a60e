#include "plots.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fuzzy/plot/svg.hpp"

namespace segway_sim {

using fuzzy::plot::line;
using fuzzy::plot::panel;

std::string figure(const fuzzy::plant::Trajectory& run, const fuzzy::plant::Scenario& scenario) {
  using fuzzy::plant::sample_time;
  std::vector<double> t, phi1, phi3, right, left, mean, e_right, e_left;
  for (std::size_t k = 0; k < run.x.size(); ++k) {
    const auto& x = run.x[k];
    t.push_back(static_cast<double>(k) * sample_time);
    phi1.push_back(x[0]);
    phi3.push_back(x[2]);
    right.push_back(x[4]);
    left.push_back(x[5]);
    mean.push_back((x[4] + x[5]) / 2);
    e_right.push_back(run.u[k][0]);
    e_left.push_back(run.u[k][1]);
  }
  const auto angles = panel("Angles", "t [s]", "angle [rad]",
                            {line("#c0392b", t, phi1, 1.5, "phi1 (trunk)"), line("#2471a3", t, phi3, 1.5, "phi3 (frame)")});
  const auto wheels = panel("Wheel speeds", "t [s]", "speed [rad/s]",
                            {line("#2471a3", t, right, 1.5, "alphaD_dot (right)"), line("#d68910", t, left, 1.5, "alphaE_dot (left)"),
                             line("#111111", t, mean, 1.0, "mean")});
  const auto voltages = panel("Motor voltages", "t [s]", "voltage [V]",
                              {line("#2471a3", t, e_right, 1.5, "e_D (right)"), line("#d68910", t, e_left, 1.5, "e_E (left)")});

  // What the user asked for over the whole scenario (also past a divergence).
  std::vector<double> ts;
  for (std::size_t k = 0; k < scenario.samples(); ++k) ts.push_back(static_cast<double>(k) * sample_time);
  const auto commands = panel("Commands", "t [s]", "M1 [N·m], h, f [rad/s]",
                              {line("#8e44ad", ts, scenario.M1, 1.5, "M1 (hip torque)"), line("#1e8449", ts, scenario.h, 1.5, "h (turn)"),
                               line("#a04000", ts, scenario.f, 1.5, "f (forward)")});

  // The silhouette (digest §8): hip at L2 (-sin phi3, cos phi3), head at hip +
  // L1 (-sin(phi1 + phi3), cos(phi1 + phi3)), as Anexo A/B draw it.
  const auto p = fuzzy::plant::thesis_parameters(run.q);
  auto body = panel("User's silhouette", "x [m]", "z [m]");
  body.equal_aspect = true;
  std::vector<double> hip_x, hip_z, head_x, head_z;
  for (std::size_t k = 0; k < run.x.size(); ++k) {
    const auto& x = run.x[k];
    hip_x.push_back(-p.L2 * std::sin(x[2]));
    hip_z.push_back(p.L2 * std::cos(x[2]));
    head_x.push_back(hip_x.back() - p.L1 * std::sin(x[0] + x[2]));
    head_z.push_back(hip_z.back() + p.L1 * std::cos(x[0] + x[2]));
  }
  body.series.push_back(line("#bbbbbb", head_x, head_z, 1.0, "head path"));
  body.series.push_back(line("#bbbbbb", hip_x, hip_z, 1.0));
  const char* colours[] = {"#1e8449", "#27ae60", "#2471a3", "#8e44ad", "#d68910", "#c0392b"};
  const double instants[] = {0.50, 1.25, 6.50, 12.50, 18.40, 24.0};
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(std::lround(instants[i] / sample_time));
    if (k >= run.x.size()) continue;
    body.series.push_back(line(colours[i], {0.0, hip_x[k], head_x[k]}, {0.0, hip_z[k], head_z[k]}, 2.5, fmt::format("t = {:.2f} s", instants[i])));
  }

  std::string title = fmt::format("{}, q = {}, bd = {}, scenario {}", run.controller, run.q, run.bd, run.scenario);
  if (run.diverged_at) title += fmt::format(" (diverged at t = {:.2f} s)", *run.diverged_at);
  return fuzzy::plot::render_svg(title, {angles, wheels, voltages, commands, body});
}

}  // namespace segway_sim
