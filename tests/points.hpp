#pragma once
// Inputs for the thesis's controller that the tests share: every breakpoint and
// just either side of it, and random points out to far beyond the limits.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace test {

/// The limits L of phi3, phi3_dot, vel_right, vel_left, curv (digest §5).
inline constexpr double segway_limits[] = {0.011, 0.08, 0.9, 0.9, 0.3};

/// Every breakpoint of a limit L (-L, 0, L), just either side of each, and values far beyond.
inline std::vector<double> probes(double limit) {
  const double d = limit * 1e-9;
  return {-std::numeric_limits<double>::infinity(), -1e6 * limit, -limit - d, -limit, -limit + d, -limit / 2, -d,
          -std::numeric_limits<double>::denorm_min(), 0.0, d, limit / 3, limit - d, limit, limit + d, 10 * limit};
}

/// The full grid of probes over the five inputs (15^5 points), visited one at a time.
template <class F>
void for_each_probe_point(F&& visit) {
  std::vector<double> x(5);
  for (const double a : probes(segway_limits[0]))
    for (const double b : probes(segway_limits[1]))
      for (const double c : probes(segway_limits[2]))
        for (const double d : probes(segway_limits[3]))
          for (const double e : probes(segway_limits[4])) {
            x = {a, b, c, d, e};
            visit(x);
          }
}

/// `count` random points: mostly within ±3 L, a fifth at magnitudes up to 1e8 L.
inline std::vector<std::vector<double>> random_points(std::size_t count, unsigned seed = 20111214) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> near(-3.0, 3.0);
  std::uniform_real_distribution<double> exponent(-3.0, 8.0);
  std::bernoulli_distribution far(0.2), negative(0.5);
  std::vector<std::vector<double>> points(count, std::vector<double>(5));
  for (auto& x : points)
    for (std::size_t i = 0; i < 5; ++i)
      x[i] = (far(rng) ? (negative(rng) ? -1 : 1) * std::pow(10.0, exponent(rng)) : near(rng)) * segway_limits[i];
  return points;
}

}  // namespace test
