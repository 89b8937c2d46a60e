#pragma once
// The closed loop on the vehicle as it moves: the controller sampled at 100 Hz
// with its voltages held over each sample (zero-order hold), the nonlinear
// plant integrated between samples by classical Runge–Kutta (fixed steps, no
// heap), motor voltages (and optionally currents) saturated, the sensors
// optionally noisy (seeded, reproducible) and the wheel speeds read from
// quantised encoders, and optionally one sample of computation delay. A run
// ends when the user falls (|φ3| or |φ1 + φ3| past π/2) or a state passes ±100.

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/nonlinear.hpp"

namespace fuzzy::plant {

/// How the real vehicle differs from the ideal sampled loop.
struct Conditions {
  int substeps = 2;  ///< Runge–Kutta steps per 10 ms sample (docs/plant.md shows the convergence)
  double voltage_limit = std::numeric_limits<double>::infinity();  ///< |e| saturates here (24 V, Table 2)
  double current_limit = std::numeric_limits<double>::infinity();  ///< |i| saturates here (A)
  std::array<double, 6> noise{};  ///< standard deviation of the noise on each measured state (rad, rad/s)
  int encoder_counts = 0;         ///< per revolution of the wheel relative to the frame; 0: speeds read exactly
  bool delay = false;             ///< the voltages computed at sample k act from k + 1
  unsigned seed = 1;
};

/// The voltages after saturation and the currents they drive (after the current limit).
struct Drive {
  std::array<double, 2> e, i;
};
[[nodiscard]] Drive drive(const Parameters& p, const Vector6& x, const std::array<double, 2>& demanded, const Conditions& c);

/// Whether the user has fallen: the frame or the trunk past horizontal.
[[nodiscard]] inline bool fallen(const Vector6& x) noexcept {
  return !(std::abs(x[2]) <= std::numbers::pi / 2 && std::abs(x[0] + x[2]) <= std::numbers::pi / 2);
}

/// One sample of the plant: x and the wheel angles relative to the frame
/// (what the encoders count), the voltages held, RK4 in `c.substeps` steps.
struct PlantState {
  Vector6 x = Vector6::Zero();
  std::array<double, 2> encoder{0, 0};  ///< αD − φ3, αE − φ3 (rad)
};
void advance(const Parameters& p, PlantState& s, const std::array<double, 2>& demanded, double M1, const Conditions& c);

/// The controller is any callable (const Vector6& measured, double h, double f) -> std::array<double, 2>.
template <class Controller>
void run_nonlinear(const Parameters& p, const Scenario& scenario, Controller&& controller, const Conditions& c, Trajectory& t) {
  t.scenario = scenario.name;
  t.x.resize(scenario.samples());
  t.u.resize(scenario.samples());
  t.diverged_at.reset();
  t.fell_at.reset();
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double count = c.encoder_counts > 0 ? 2 * std::numbers::pi / c.encoder_counts : 0.0;
  const auto counted = [count](double angle) { return count > 0 ? count * std::floor(angle / count) : angle; };
  PlantState s;
  std::array<double, 2> last_count{0, 0}, pending{0, 0};
  for (std::size_t k = 0; k < scenario.samples(); ++k) {
    const double now = static_cast<double>(k) * sample_time;
    if (out_of_bounds(s.x) || fallen(s.x)) {
      (fallen(s.x) ? t.fell_at : t.diverged_at) = now;
      t.x.resize(k);
      t.u.resize(k);
      break;
    }
    Vector6 measured = s.x;
    for (int i = 0; i < 6; ++i)
      if (c.noise[static_cast<std::size_t>(i)] > 0) measured[i] += c.noise[static_cast<std::size_t>(i)] * unit(rng);
    if (count > 0) {  // speed from the counts of the last sample, plus the frame's measured rate
      for (int w = 0; w < 2; ++w) {
        const double counts = counted(s.encoder[static_cast<std::size_t>(w)]);
        measured[4 + w] = (counts - last_count[static_cast<std::size_t>(w)]) / sample_time + measured[3];
        last_count[static_cast<std::size_t>(w)] = counts;
      }
    }
    const std::array<double, 2> computed = controller(measured, scenario.h[k], scenario.f[k]);
    const std::array<double, 2> demanded = c.delay ? pending : computed;
    pending = computed;
    t.x[k] = s.x;
    t.u[k] = drive(p, s.x, demanded, c).e;
    advance(p, s, demanded, scenario.M1[k], c);
  }
}

}  // namespace fuzzy::plant
