// segway-sim montecarlo: the probability of a fall over the spread of the users' bodies and the sensors' noise.

#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "fuzzy/plant/parallel.hpp"
#include "sim.hpp"

namespace segway_sim {
namespace {

/// The thesis's parameters for `q` with every mass and inertia scaled by its own
/// factor, uniform in [1 - spread, 1 + spread].
Parameters spread_parameters(double q, double bd, double spread, std::mt19937_64& rng) {
  Parameters p = thesis_parameters(q, bd);
  std::uniform_real_distribution<double> factor(1 - spread, 1 + spread);
  for (double* v : {&p.m1, &p.m2, &p.m3, &p.md, &p.Iy1, &p.Iz1, &p.Iy2, &p.Iz2, &p.Iy3, &p.Iz3, &p.Iyd, &p.Izd, &p.Im}) *v *= factor(rng);
  return p;
}

/// Wilson's 95 % interval for k successes in n trials.
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n) {
  const double z = 1.96, nn = static_cast<double>(n), phat = static_cast<double>(k) / nn;
  const double centre = (phat + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(phat * (1 - phat) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

int montecarlo(std::vector<std::string_view> args) {
  // the vehicle as it moves, with Table 2's voltage limit, unless the command line says otherwise
  if (std::find(args.begin(), args.end(), "--model") == args.end()) args.insert(args.end(), {"--model", "nonlinear"});
  if (std::find(args.begin(), args.end(), "--saturation") == args.end()) args.insert(args.end(), {"--saturation", "24"});
  const bool every_controller = std::find(args.begin(), args.end(), "--controller") == args.end();
  if (every_controller) args.insert(args.end(), {"--controller", "fuzzy"});
  const Options o = parse(args, {"--controller", "--q", "--bd", "--scenario", "--model", "--saturation", "--current-limit", "--noise", "--encoder",
                                  "--delay", "--seed", "--substeps", "--runs", "--spread"});
  const Scenario scenario = scenario_named(o.scenario, o.q);
  fmt::print("{} runs of scenario {} at q = {}, {} plant; every mass and inertia scaled by its own factor in [{}, {}], noise seeded {} + run\n",
             o.runs, scenario.name, o.q, o.plant.model, 1 - o.spread, 1 + o.spread, o.plant.conditions.seed);
  fmt::print("{:<14} {:>6} {:>8}  {}\n", "controller", "falls", "P(fall)", "95 % interval (Wilson)");
  const std::vector<std::string_view> rows = every_controller ? std::vector<std::string_view>{"fuzzy", "lqr", "lqr-corrected"}
                                                              : std::vector<std::string_view>{o.controller};
  for (const auto controller : rows) {
    std::vector<char> fell(o.runs, 0);
    parallel_for(o.runs, [&](std::size_t r) {
      std::mt19937_64 rng(o.plant.conditions.seed + r);
      PlantChoice plant = o.plant;
      plant.conditions.seed = static_cast<unsigned>(o.plant.conditions.seed + r);
      const Trajectory t = simulate(controller, spread_parameters(o.q, o.bd.value_or(default_bd(controller)), o.spread, rng), scenario, plant);
      fell[r] = t.fell_at || t.diverged_at;
    });
    const auto falls = static_cast<std::size_t>(std::count(fell.begin(), fell.end(), 1));
    const auto [low, high] = wilson_interval(falls, o.runs);
    fmt::print("{:<14} {:>6} {:>8.3f}  {:.3f} .. {:.3f}\n", controller, falls, static_cast<double>(falls) / static_cast<double>(o.runs), low, high);
  }
  return exit_ok;
}

}  // namespace segway_sim
