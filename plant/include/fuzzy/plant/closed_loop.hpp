#pragma once
// The thesis's closed loops at T = 0.01 s (digest §4, §6) and what is measured on them.
//
//  fuzzy         x[k+1] = G x[k] + H [eD; eE; M1[k]] with (G, H) the zero-order hold
//                of (A, [B N₁]); the controller reads x[k] directly (Anexo B).
//  lqr           Anexo A: the 12-state continuous system [x; e], e = x - x̂,
//                  [x; e]' = [A + BK, -BK; 0, A - K_o C] [x; e] + [N; 0] [M1; h; f],
//                with M1, h, f linear between samples as Scilab's csim takes them:
//                an exact first-order hold. u = K (x - e) + K S [h; f].
//  lqr-discrete  the fuzzy loop's plant with u[k] = K (x[k] + S [h; f]) held over
//                the sample, K from the discrete Riccati equation at 100 Hz.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fuzzy/plant/discretise.hpp"
#include "fuzzy/plant/model.hpp"
#include "fuzzy/plant/scenario.hpp"

namespace fuzzy::plant {

/// What each wheel's fuzzy controller reads (digest §5).
struct WheelInputs {
  double phi3, phi3_dot, vel_right, vel_left, curv;
};
[[nodiscard]] inline WheelInputs wheel_inputs(const Vector6& x, double h, double f) noexcept {
  return {x[2], x[3], x[4] - f - h, x[5] - f + h, x[4] - x[5] - 2 * h};
}

/// A run: x[k] and what was applied at k, for the samples of its scenario (not
/// kept here, to spare a copy per run). Passing one back in reuses its storage.
struct Trajectory {
  std::string controller;
  std::string scenario;                    ///< its name
  double q = 1.0;
  double bd = 0.0;
  std::vector<Vector6> x;                  ///< x[k], k = 0 .. samples - 1 (fewer when it diverged)
  std::vector<std::array<double, 2>> u;    ///< what was applied at k
  std::optional<double> diverged_at;       ///< t of the first sample past the bound
  std::optional<double> fell_at;           ///< the nonlinear plant: t of the first sample with the user past horizontal
};

/// A state beyond this (rad, rad/s) counts as diverged: the linear model has
/// long stopped meaning anything (the user lies on the floor at |phi| = π/2).
inline constexpr double divergence_bound = 100.0;

/// The plant the fuzzy and discrete LQR loops run: x[k+1] = G x[k] + H [eD; eE; M1].
struct SampledPlant {
  Matrix6 G;
  Eigen::Matrix<double, 6, 3> H;
};
[[nodiscard]] SampledPlant sample(const LinearModel& model, double T = sample_time);

[[nodiscard]] inline bool out_of_bounds(const Vector6& x) noexcept { return !(x.cwiseAbs().maxCoeff() <= divergence_bound); }  // NaN too

/// Each run writes into `out`, reusing its storage (q and bd are the caller's to set).
/// The controller is any callable WheelInputs -> std::array<double, 2>; a
/// template, so a generated header's evaluate() inlines into the loop.
template <class Controller>
void run_fuzzy(const SampledPlant& plant, const Scenario& scenario, Controller&& controller, Trajectory& t) {
  t.controller = "fuzzy";
  t.scenario = scenario.name;
  t.x.resize(scenario.samples());
  t.u.resize(scenario.samples());
  t.diverged_at.reset();
  Vector6 x = Vector6::Zero();
  for (std::size_t k = 0; k < scenario.samples(); ++k) {
    if (out_of_bounds(x)) {
      t.diverged_at = static_cast<double>(k) * sample_time;
      t.x.resize(k);
      t.u.resize(k);
      break;
    }
    const std::array<double, 2> u = controller(wheel_inputs(x, scenario.h[k], scenario.f[k]));
    t.x[k] = x;
    t.u[k] = u;
    x = plant.G * x + plant.H * Eigen::Vector3d(u[0], u[1], scenario.M1[k]);
  }
}
void run_lqr_observer(const LinearModel& model, const Scenario& scenario, const Matrix26& K, const Eigen::Matrix<double, 6, 4>& Ko,
                      Trajectory& out);
void run_lqr_discrete(const SampledPlant& plant, const Scenario& scenario, const Matrix26& K, Trajectory& out);

template <class Controller>
[[nodiscard]] Trajectory run_fuzzy(const SampledPlant& plant, const Scenario& scenario, Controller&& controller) {
  Trajectory t;
  run_fuzzy(plant, scenario, controller, t);
  return t;
}
[[nodiscard]] inline Trajectory run_lqr_observer(const LinearModel& model, const Scenario& scenario, const Matrix26& K,
                                                 const Eigen::Matrix<double, 6, 4>& Ko) {
  Trajectory t;
  run_lqr_observer(model, scenario, K, Ko, t);
  return t;
}
[[nodiscard]] inline Trajectory run_lqr_discrete(const SampledPlant& plant, const Scenario& scenario, const Matrix26& K) {
  Trajectory t;
  run_lqr_discrete(plant, scenario, K, t);
  return t;
}

/// The observation error Anexo A starts from.
[[nodiscard]] Vector6 thesis_observer_error();

/// Settling time of `signal` to `target` within a band of 5% of |step| after
/// sample `from` (looking no further than sample `until`); nullopt if it does not settle.
[[nodiscard]] std::optional<double> settling_time(const std::vector<double>& signal, std::size_t from, std::size_t until,
                                                  double target, double step);

struct Summary {
  std::optional<double> forward_response;  ///< mean wheel speed after f: -1 -> 0 (t = 18.01 s)
  std::optional<double> turn_response;     ///< (alphaD_dot - alphaE_dot) / 2 after h: 0 -> 1 (t = 3.00 s)
  double peak_phi1 = 0, peak_phi3 = 0, peak_voltage = 0;
};
/// The numbers Section 7 compares, on a thesis-scenario run.
[[nodiscard]] Summary summarise(const Trajectory& run);

/// A fuzzy controller over n states at once (structure of arrays): five input
/// arrays in WheelInputs order, two output arrays (eD, eE).
using BatchFuzzyController =
    std::function<void(std::size_t n, const std::array<const double*, 5>& inputs, const std::array<double*, 2>& outputs)>;

struct SweepRun {
  double M1 = 0;
  std::optional<double> diverged_at;  ///< as in Trajectory
  Vector6 final_state = Vector6::Zero();
  double peak_lean = 0;  ///< largest |phi1 + phi3| before it diverged (the trunk from vertical)
};

/// The fuzzy loop at one user for every constant torque in `torques` (h = f = 0),
/// all runs advanced together: one batch controller call per sample, and the
/// plant update vectorised across runs. Each run is run_fuzzy on
/// constant_torque(M1, seconds) with the same controller, to rounding: the
/// plant update adds its terms in another order.
[[nodiscard]] std::vector<SweepRun> sweep_fuzzy(const SampledPlant& plant, const std::vector<double>& torques, double seconds,
                                                const BatchFuzzyController& controller);

/// Largest constant M1 in [0, upper] (to `tolerance` N·m) for which `stays_bounded(M1)`.
/// Assumes the runs are bounded below the limit and diverge above it.
[[nodiscard]] double largest_bounded_torque(const std::function<bool(double)>& stays_bounded, double upper, double tolerance = 0.01);

}  // namespace fuzzy::plant
