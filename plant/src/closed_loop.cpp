#include "fuzzy/plant/closed_loop.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzy::plant {
namespace {

void start(Trajectory& t, std::string_view controller, const Scenario& scenario) {
  t.controller = controller;
  t.scenario = scenario.name;
  t.x.clear();
  t.u.clear();
  t.x.reserve(scenario.samples());
  t.u.reserve(scenario.samples());
  t.diverged_at.reset();
}

}  // namespace

SampledPlant sample(const LinearModel& model, double T) {
  Eigen::MatrixXd inputs(6, 3);
  inputs << model.B, model.N.col(0);
  const auto zoh = zero_order_hold(model.A, inputs, T);
  return {zoh.Phi, zoh.Gamma};
}

Vector6 thesis_observer_error() { return (Vector6() << 0.1, -0.1, -0.1, 0.01, 0.1, 0.1).finished(); }

void run_lqr_discrete(const SampledPlant& plant, const Scenario& scenario, const Matrix26& K, Trajectory& t) {
  start(t, "lqr-discrete", scenario);
  const Matrix62 S = command_offsets();
  Vector6 x = Vector6::Zero();
  for (std::size_t k = 0; k < scenario.samples(); ++k) {
    if (out_of_bounds(x)) {
      t.diverged_at = static_cast<double>(k) * sample_time;
      break;
    }
    const Eigen::Vector2d u = K * (x + S * Eigen::Vector2d(scenario.h[k], scenario.f[k]));
    t.x.push_back(x);
    t.u.push_back({u[0], u[1]});
    x = plant.G * x + plant.H * Eigen::Vector3d(u[0], u[1], scenario.M1[k]);
  }
}

void run_lqr_observer(const LinearModel& model, const Scenario& scenario, const Matrix26& K, const Eigen::Matrix<double, 6, 4>& Ko,
                      Trajectory& t) {
  start(t, "lqr", scenario);
  using Matrix12 = Eigen::Matrix<double, 12, 12>;
  Eigen::MatrixXd A_ex = Eigen::MatrixXd::Zero(12, 12);
  A_ex.topLeftCorner<6, 6>() = model.A + model.B * K;
  A_ex.topRightCorner<6, 6>() = -model.B * K;
  A_ex.bottomRightCorner<6, 6>() = model.A - Ko * model.C;
  Eigen::MatrixXd N_ex = Eigen::MatrixXd::Zero(12, 3);
  N_ex.topRows<6>() = with_commands(model, K);
  const auto foh = first_order_hold(A_ex, N_ex, sample_time);
  const Matrix12 Phi = foh.Phi;
  const Eigen::Matrix<double, 12, 3> G0 = foh.Gamma0, G1 = foh.Gamma1;
  const Eigen::Matrix<double, 2, 2> KS = K * command_offsets();

  Eigen::Matrix<double, 12, 1> z;
  z << Vector6::Zero(), thesis_observer_error();
  const auto w = [&](std::size_t k) { return Eigen::Vector3d(scenario.M1[k], scenario.h[k], scenario.f[k]); };
  for (std::size_t k = 0; k < scenario.samples(); ++k) {
    const Vector6 x = z.head<6>();
    if (out_of_bounds(x)) {
      t.diverged_at = static_cast<double>(k) * sample_time;
      break;
    }
    const Eigen::Vector2d u = K * (x - z.tail<6>()) + KS * Eigen::Vector2d(scenario.h[k], scenario.f[k]);
    t.x.push_back(x);
    t.u.push_back({u[0], u[1]});
    if (k + 1 < scenario.samples()) z = Phi * z + G0 * w(k) + G1 * w(k + 1);
  }
}

std::optional<double> settling_time(const std::vector<double>& signal, std::size_t from, std::size_t until, double target,
                                    double step) {
  until = std::min(until, signal.size());
  if (from >= until) return std::nullopt;
  const double band = 0.05 * std::abs(step);
  std::size_t last_outside = from;  // the last sample outside the band, or `from`
  bool settled = false;
  for (std::size_t k = from; k < until; ++k) {
    const bool inside = std::abs(signal[k] - target) <= band;
    if (!inside) last_outside = k;
    settled = inside;
  }
  if (!settled) return std::nullopt;
  return static_cast<double>(last_outside + 1 - from) * sample_time;
}

Summary summarise(const Trajectory& run) {
  std::vector<double> mean, turn;
  Summary s;
  for (std::size_t k = 0; k < run.x.size(); ++k) {
    const Vector6& x = run.x[k];
    mean.push_back((x[4] + x[5]) / 2);
    turn.push_back((x[4] - x[5]) / 2);
    s.peak_phi1 = std::max(s.peak_phi1, std::abs(x[0]));
    s.peak_phi3 = std::max(s.peak_phi3, std::abs(x[2]));
    s.peak_voltage = std::max({s.peak_voltage, std::abs(run.u[k][0]), std::abs(run.u[k][1])});
  }
  // f goes -1 -> 0 after k = 1800; nothing else changes until h returns to 0 after k = 2100.
  s.forward_response = settling_time(mean, 1801, 2401, 0.0, 1.0);
  // h goes 0 -> 1 at k = 300; f and M1 change next at k = 600.
  s.turn_response = settling_time(turn, 300, 600, 1.0, 1.0);
  return s;
}

std::vector<SweepRun> sweep_fuzzy(const SampledPlant& plant, const std::vector<double>& torques, double seconds,
                                  const BatchFuzzyController& controller) {
  const std::size_t n = torques.size();
  const auto samples = constant_torque(0.0, seconds).samples();
  // Structure of arrays: state i of run r is x[i * n + r].
  std::vector<double> x(6 * n, 0.0), next(6 * n), curv(n), e_right(n), e_left(n);
  std::vector<SweepRun> runs(n);
  for (std::size_t r = 0; r < n; ++r) runs[r].M1 = torques[r];
  const auto state = [&](std::vector<double>& v, int i) { return v.data() + static_cast<std::size_t>(i) * n; };
  for (std::size_t k = 0; k < samples; ++k) {
    for (std::size_t r = 0; r < n; ++r) {
      double largest = 0;
      for (int i = 0; i < 6; ++i) largest = std::max(largest, std::abs(x[static_cast<std::size_t>(i) * n + r]));
      if (!runs[r].diverged_at && !(largest <= divergence_bound)) runs[r].diverged_at = static_cast<double>(k) * sample_time;
      if (!runs[r].diverged_at) runs[r].peak_lean = std::max(runs[r].peak_lean, std::abs(x[r] + x[2 * n + r]));
    }
    if (k + 1 == samples) break;
    // h = f = 0: vel_right = alphaD_dot, vel_left = alphaE_dot, curv = alphaD_dot - alphaE_dot.
    const double* alphaD = state(x, 4);
    const double* alphaE = state(x, 5);
    for (std::size_t r = 0; r < n; ++r) curv[r] = alphaD[r] - alphaE[r];
    controller(n, {state(x, 2), state(x, 3), alphaD, alphaE, curv.data()}, {e_right.data(), e_left.data()});
    for (int i = 0; i < 6; ++i) {
      double* out = state(next, i);
      for (std::size_t r = 0; r < n; ++r) out[r] = plant.H(i, 0) * e_right[r] + plant.H(i, 1) * e_left[r] + plant.H(i, 2) * torques[r];
      for (int j = 0; j < 6; ++j) {
        const double g = plant.G(i, j);
        const double* in = state(x, j);
        for (std::size_t r = 0; r < n; ++r) out[r] += g * in[r];
      }
    }
    x.swap(next);
  }
  for (std::size_t r = 0; r < n; ++r)
    for (int i = 0; i < 6; ++i) runs[r].final_state[i] = x[static_cast<std::size_t>(i) * n + r];
  return runs;
}

double largest_bounded_torque(const std::function<bool(double)>& stays_bounded, double upper, double tolerance) {
  if (stays_bounded(upper)) return upper;
  double low = 0.0, high = upper;
  while (high - low > tolerance) {
    const double mid = (low + high) / 2;
    (stays_bounded(mid) ? low : high) = mid;
  }
  return low;
}

}  // namespace fuzzy::plant
