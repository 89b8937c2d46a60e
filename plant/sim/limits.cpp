// segway-sim limits: the largest constant M1 a controller holds.

#include <fmt/format.h>

#include "sim.hpp"

namespace segway_sim {
int limits(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--bd", "--model", "--saturation", "--current-limit", "--noise", "--encoder", "--delay",
                                  "--seed", "--substeps", "--seconds"});
  const double bd = o.bd.value_or(default_bd(o.controller));
  fmt::print("{} q = {} bd = {}: largest constant M1 with every state within ±{}{} for {} s (h = f = 0), by bisection to 0.01 N·m:\n",
             o.controller, o.q, bd, divergence_bound, o.plant.model == "nonlinear" ? " and the user standing" : "", o.seconds);
  fmt::print("  {} N·m\n", limit_string(bisected_limit(o.controller, o.q, bd, o.plant, o.seconds)));
  if (!is_fuzzy(o.controller) && o.plant.model != "nonlinear") {
    const LinearModel m = linear_model(o.plant.model, thesis_parameters(o.q, bd));
    const Matrix26 K = gain_of(o.controller);
    const Vector6 steady = -(m.A + m.B * K).inverse() * m.N.col(0);
    fmt::print("  the loop is linear and stable: every M1 stays bounded; phi1 settles at {:.4f} rad per N·m ({:.2f} rad at 30 N·m)\n",
               steady[0], 30 * steady[0]);
  }
  return exit_ok;
}

}  // namespace segway_sim
