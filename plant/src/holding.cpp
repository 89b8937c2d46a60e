#include "fuzzy/plant/holding.hpp"

#include <algorithm>
#include <stdexcept>

namespace fuzzy::plant {

std::vector<char> holds(const std::vector<HoldingRun>& runs, const BatchFuzzyController& controller, const HoldingTest& test) {
  const Conditions& c = test.conditions;
  if (c.encoder_counts > 0 || std::any_of(c.noise.begin(), c.noise.end(), [](double s) { return s > 0; }))
    throw std::invalid_argument("a holding test runs a noiseless plant read exactly");
  const std::size_t n = runs.size();
  const auto samples = constant_torque(0.0, test.seconds).samples();
  constexpr std::size_t second = 100;  // samples
  std::vector<PlantState> plant(n);
  std::vector<Vector6> a_second_ago(n, Vector6::Zero());
  std::vector<std::array<double, 2>> pending(n, {0.0, 0.0});
  std::vector<char> verdict(n, 1);
  std::vector<std::size_t> going(n);
  for (std::size_t r = 0; r < n; ++r) going[r] = r;
  // The batch's inputs and outputs, over the runs still going.
  std::array<std::vector<double>, 5> in;
  std::array<std::vector<double>, 2> out;
  for (std::size_t k = 0; k < samples && !going.empty(); ++k) {
    std::erase_if(going, [&](std::size_t r) {
      const Vector6& x = plant[r].x;
      if (out_of_bounds(x) || fallen(x)) return verdict[r] = 0, true;
      if (k % second != 0 || k == 0) return false;
      const bool settled = (x - a_second_ago[r]).cwiseAbs().maxCoeff() <= equilibrium_drift;
      a_second_ago[r] = x;
      return settled;
    });
    for (auto& v : in) v.resize(going.size());
    for (auto& v : out) v.resize(going.size());
    for (std::size_t j = 0; j < going.size(); ++j) {
      const WheelInputs w = wheel_inputs(plant[going[j]].x, 0.0, 0.0);
      in[0][j] = w.phi3, in[1][j] = w.phi3_dot, in[2][j] = w.vel_right, in[3][j] = w.vel_left, in[4][j] = w.curv;
    }
    controller(going.size(), {in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data()}, {out[0].data(), out[1].data()});
    for (std::size_t j = 0; j < going.size(); ++j) {
      const std::size_t r = going[j];
      const std::array<double, 2> computed{out[0][j], out[1][j]};
      const std::array<double, 2> demanded = c.delay ? pending[r] : computed;
      pending[r] = computed;
      advance(*runs[r].user, plant[r], demanded, runs[r].M1, c);
    }
  }
  return verdict;
}

std::vector<double> held_torques(const std::vector<Parameters>& users, const HoldingTest& test, const HoldingRunner& run,
                                 bool smallest_only) {
  const std::size_t n = users.size();
  // Per user: [held, failed] brackets the limit; failed = upper + step until a rung fails.
  std::vector<double> held(n, 0.0), failed(n, test.upper + test.step);
  std::vector<std::size_t> next_rung(n, 1);
  const auto rungs = static_cast<std::size_t>(std::max(1, test.rungs_at_once));
  std::vector<HoldingRun> batch;
  std::vector<std::size_t> owner;
  // Above a rung that failed for one user, the others need not climb (smallest_only).
  const auto ceiling = [&] {
    double c = test.upper;
    for (std::size_t u = 0; u < n; ++u)
      if (smallest_only) c = std::min(c, failed[u]);
    return c;
  };
  const auto climbing = [&](std::size_t u) { return failed[u] > test.upper && held[u] < ceiling(); };
  for (;;) {
    batch.clear();
    owner.clear();
    for (std::size_t u = 0; u < n; ++u)
      for (std::size_t r = 0; climbing(u) && r < rungs; ++r) {
        const double M1 = std::min(test.upper, static_cast<double>(next_rung[u] + r) * test.step);
        if (!batch.empty() && owner.back() == u && batch.back().M1 == M1) break;
        batch.push_back({&users[u], M1});
        owner.push_back(u);
      }
    if (batch.empty()) break;
    const auto verdict = run(batch);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const std::size_t u = owner[i];
      if (failed[u] <= test.upper) continue;  // a lower rung of this round failed
      if (verdict[i]) held[u] = batch[i].M1;
      else failed[u] = batch[i].M1;
    }
    for (std::size_t u = 0; u < n; ++u) next_rung[u] += rungs;
  }
  // Between the last rung held and the first one not: bisection, every user at once.
  for (;;) {
    batch.clear();
    owner.clear();
    for (std::size_t u = 0; u < n; ++u)
      if (failed[u] <= test.upper && failed[u] - held[u] > test.tolerance) {
        batch.push_back({&users[u], (held[u] + failed[u]) / 2});
        owner.push_back(u);
      }
    if (batch.empty()) return held;
    const auto verdict = run(batch);
    for (std::size_t i = 0; i < batch.size(); ++i) (verdict[i] ? held[owner[i]] : failed[owner[i]]) = batch[i].M1;
  }
}

}  // namespace fuzzy::plant
