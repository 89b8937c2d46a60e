// The closed loops: scenario, limits, and independent checks of the trajectories.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "anexo_b.hpp"
#include "fuzzy/engine/csv.hpp"
#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/lqr.hpp"
#include "segway.hpp"

using Catch::Matchers::WithinAbs;
using namespace fuzzy::plant;

namespace {

const auto generated = generated_voltages<segway::Inputs>;

std::array<double, 2> thesis_controller(const WheelInputs& w) {
  const auto o = oracle::anexo_b({w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv});
  return {o.outputd, o.outpute};
}

/// Largest difference of each state over a run, relative to that state's peak.
double relative_gap(const Trajectory& a, const Trajectory& b) {
  REQUIRE(a.x.size() == b.x.size());
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    double peak = 0, gap = 0;
    for (std::size_t k = 0; k < a.x.size(); ++k) {
      peak = std::max(peak, std::abs(a.x[k][i]));
      gap = std::max(gap, std::abs(a.x[k][i] - b.x[k][i]));
    }
    worst = std::max(worst, gap / peak);
  }
  return worst;
}

bool fuzzy_holds(double M1) {
  const auto plant = sample(linearise(thesis_parameters(1.0, bd_anexo_b)));
  return !run_fuzzy(plant, constant_torque(M1), generated).diverged_at;
}

}  // namespace

TEST_CASE("the thesis scenario, sample by sample", "[plant][scenario]") {
  const auto s = thesis_scenario(1.2);
  REQUIRE(s.samples() == 2401);
  const double q3 = std::pow(1.2, 3);
  const auto [k, M1, h, f] = GENERATE(table<std::size_t, double, double, double>({
      {0, 5, 0, 0}, {299, 5, 0, 0}, {300, 5, 1, 0}, {599, 5, 1, 0}, {600, -5, 1, 3}, {900, -5, 1, 3}, {901, -5, 0, 3},
      {1199, -5, 0, 3}, {1200, 0, 0, -1}, {1499, 0, 0, -1}, {1500, 0, -1, -1}, {1800, 0, -1, -1}, {1801, 0, -1, 0},
      {2100, 0, -1, 0}, {2101, 0, 0, 0}, {2400, 0, 0, 0},
  }));
  CHECK(s.M1[k] == M1 * q3);
  CHECK(s.h[k] == h);
  CHECK(s.f[k] == f);
}

TEST_CASE("a user profile comes from a t,M1,h,f table", "[plant][scenario]") {
  const auto s = scenario_from_csv("t,M1,h,f,note\n0,1,0,0,a\n0.01,2,0.5,-1,b\n0.02,3,0,0,c\n", "profile.csv");
  CHECK(s.M1 == std::vector<double>{1, 2, 3});
  CHECK(s.h[1] == 0.5);
  CHECK_THROWS_WITH(scenario_from_csv("t,M1,h,f\n0,1,0,0\n0.5,1,0,0\n", "p.csv"), Catch::Contains("should be at t = 0.01"));
}

TEST_CASE("the fuzzy loop with the generated header equals the loop with Anexo B's code", "[plant][fuzzy]") {
  // Same plant, two controllers: fuzzc's header and the literal transcription
  // of the thesis's inference. The trajectories must agree far inside 1e-6 of each state's peak.
  for (const double q : {0.8, 1.0, 1.2}) {
    const auto plant = sample(linearise(thesis_parameters(q, bd_anexo_b)));
    const auto ours = run_fuzzy(plant, thesis_scenario(q), generated);
    const auto thesis = run_fuzzy(plant, thesis_scenario(q), thesis_controller);
    CHECK_FALSE(ours.diverged_at);
    CHECK(relative_gap(ours, thesis) < 1e-9);
  }
}

TEST_CASE("the fuzzy controller holds a constant M1 of 7 N·m but not 8 at q = 1", "[plant][fuzzy][limits]") {
  // The thesis: "loses stability at M1 = 8 N·m".
  CHECK(fuzzy_holds(7.0));
  CHECK_FALSE(fuzzy_holds(8.0));
  const double limit = largest_bounded_torque(fuzzy_holds, 100.0);
  CHECK(limit > 7.0);
  CHECK(limit < 8.0);
}

TEST_CASE("the batched sweep equals one run at a time", "[plant][fuzzy][sweep]") {
  const auto plant = sample(linearise(thesis_parameters(1.1, bd_anexo_b)));
  std::vector<double> torques;
  for (int t = 0; t < 37; ++t) torques.push_back(0.3 * t);  // 37: not a multiple of any vector width
  const auto runs = sweep_fuzzy(plant, torques, 24.0, generated_batch<segway::InputArrays, segway::OutputArrays>());
  REQUIRE(runs.size() == torques.size());
  std::size_t diverged = 0;
  for (const auto& run : runs) {
    const auto one = run_fuzzy(plant, constant_torque(run.M1), generated);
    INFO("M1 = " << run.M1);
    CHECK(run.diverged_at.has_value() == one.diverged_at.has_value());
    if (one.diverged_at) {
      CHECK(std::abs(*run.diverged_at - *one.diverged_at) <= 0.011);
      ++diverged;
      continue;
    }
    for (int i = 0; i < 6; ++i) CHECK_THAT(run.final_state[i], WithinAbs(one.x.back()[i], 1e-9 * (1 + std::abs(one.x.back()[i]))));
  }
  CHECK(diverged > 0);  // the range crosses the limit, so both kinds of run are checked
  CHECK(diverged < runs.size());
}

TEST_CASE("the LQR with observer holds 30 N·m, leaning the trunk by about 0.89 rad", "[plant][lqr][limits]") {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  const auto run = run_lqr_observer(m, constant_torque(30.0), published_K(), published_observer_gain());
  CHECK_FALSE(run.diverged_at);
  CHECK_THAT(run.x.back()[0], WithinAbs(0.89, 0.01));
}

TEST_CASE("the first-order-hold LQR run equals a fine Runge-Kutta integration of Anexo A's system", "[plant][lqr]") {
  // An independent integrator: RK4 at T/100 on the 12-state system with M1, h, f
  // interpolated linearly between samples, as Scilab's csim does.
  const double q = 1.2;
  const auto m = linearise(thesis_parameters(q, bd_anexo_a));
  const auto scenario = thesis_scenario(q);
  const auto exact = run_lqr_observer(m, scenario, published_K(), published_observer_gain());
  const Matrix26 K = published_K();
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  A.topLeftCorner<6, 6>() = m.A + m.B * K;
  A.topRightCorner<6, 6>() = -m.B * K;
  A.bottomRightCorner<6, 6>() = m.A - published_observer_gain() * m.C;
  Eigen::Matrix<double, 12, 3> N = Eigen::Matrix<double, 12, 3>::Zero();
  N.topRows<6>() = with_commands(m, K);
  Eigen::Matrix<double, 12, 1> z;
  z << Vector6::Zero(), thesis_observer_error();
  constexpr int substeps = 100;
  const double dt = sample_time / substeps;
  Trajectory fine = exact;
  for (std::size_t k = 0; k + 1 < scenario.samples(); ++k) {
    fine.x[k] = z.head<6>();
    const Eigen::Vector3d w0(scenario.M1[k], scenario.h[k], scenario.f[k]), w1(scenario.M1[k + 1], scenario.h[k + 1], scenario.f[k + 1]);
    const auto w = [&](double s) { return Eigen::Vector3d(w0 + (w1 - w0) * s); };
    const auto f = [&](const Eigen::Matrix<double, 12, 1>& y, double s) { return Eigen::Matrix<double, 12, 1>(A * y + N * w(s)); };
    for (int j = 0; j < substeps; ++j) {
      const double s = static_cast<double>(j) / substeps, h = 1.0 / substeps;
      const auto k1 = f(z, s), k2 = f(z + dt / 2 * k1, s + h / 2), k3 = f(z + dt / 2 * k2, s + h / 2), k4 = f(z + dt * k3, s + h);
      z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  fine.x.back() = z.head<6>();
  CHECK(relative_gap(exact, fine) < 1e-8);
}

TEST_CASE("golden trajectories are unchanged", "[plant][golden]") {
  // tests/golden/trajectories/*.csv come from `segway-sim run` (refresh commands in
  // tests/golden/README.md); a change beyond 1e-9 of a state's peak means the loop changed.
  const auto [controller, q, file] = GENERATE(table<std::string, double, std::string>({
      {"fuzzy", 0.8, "fuzzy_q0.8.csv"}, {"fuzzy", 1.0, "fuzzy_q1.0.csv"}, {"fuzzy", 1.2, "fuzzy_q1.2.csv"},
      {"lqr", 1.0, "lqr_q1.0.csv"}, {"lqr-discrete", 1.0, "lqr-discrete_q1.0.csv"},
  }));
  std::ifstream in(std::string(FUZZC_SOURCE_DIR) + "/tests/golden/trajectories/" + file);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const auto table = fuzzy::csv::parse(text.str());
  const std::vector<std::string> columns{"phi1", "phi1_dot", "phi3", "phi3_dot", "alphaD_dot", "alphaE_dot"};
  const auto rows = fuzzy::csv::numbers(table, columns);

  Trajectory run;
  if (controller == "fuzzy") {
    run = run_fuzzy(sample(linearise(thesis_parameters(q, bd_anexo_b))), thesis_scenario(q), generated);
  } else if (controller == "lqr") {
    run = run_lqr_observer(linearise(thesis_parameters(q, bd_anexo_a)), thesis_scenario(q), published_K(), published_observer_gain());
  } else {
    const auto design = sample(linearise(thesis_parameters(1.0, bd_anexo_a)));
    const Matrix26 K = dlqr(design.G, design.H.leftCols<2>(), thesis_Q(), thesis_R()).K;
    run = run_lqr_discrete(sample(linearise(thesis_parameters(q, bd_anexo_a))), thesis_scenario(q), K);
  }
  Trajectory golden = run;
  REQUIRE(rows.size() == run.x.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < 6; ++i) golden.x[k][i] = rows[k][static_cast<std::size_t>(i)];
  INFO(file << ": refresh with the command in tests/golden/README.md if the change is intended");
  CHECK(relative_gap(run, golden) < 1e-9);
}
