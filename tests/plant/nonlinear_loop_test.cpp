// The closed loop on the nonlinear plant: what each of its conditions does.

#include <catch2/catch.hpp>

#include <cmath>

#include "fuzzy/plant/lqr.hpp"
#include "fuzzy/plant/nonlinear_loop.hpp"

using Catch::Matchers::WithinAbs;
using namespace fuzzy::plant;

namespace {

/// A stabilising state feedback: the 100 Hz LQR of the corrected linear model.
Matrix26 corrected_lqr() {
  const auto plant = sample(linearise_at_rest(thesis_parameters(1.0)));
  return dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R()).K;
}

Trajectory run(const Conditions& c, const Scenario& s, double gain_scale = 1.0) {
  const Matrix26 K = corrected_lqr() * gain_scale;
  Trajectory t;
  run_nonlinear(thesis_parameters(1.0), s, [&](const Vector6& x, double, double) {
    const Eigen::Vector2d u = K * x;
    return std::array<double, 2>{u[0], u[1]};
  }, c, t);
  return t;
}

}  // namespace

TEST_CASE("the loop's integration converges as the Runge-Kutta steps shrink", "[nonlinear][loop]") {
  Conditions coarse, fine;
  coarse.substeps = 4;
  fine.substeps = 64;
  const auto a = run(coarse, constant_torque(20)), b = run(fine, constant_torque(20));
  REQUIRE(a.x.size() == b.x.size());
  double worst = 0;
  for (std::size_t k = 0; k < a.x.size(); ++k) worst = std::max(worst, (a.x[k] - b.x[k]).cwiseAbs().maxCoeff());
  CHECK(worst < 1e-6);
}

TEST_CASE("saturated voltages never exceed the limit, and the run records what was applied", "[nonlinear][loop]") {
  Conditions c;
  c.voltage_limit = 1;  // the unsaturated run peaks near 1.9 V
  const auto t = run(c, constant_torque(30));
  double peak = 0;
  for (const auto& u : t.u) peak = std::max({peak, std::abs(u[0]), std::abs(u[1])});
  CHECK(peak <= 1);
  CHECK(peak == 1);  // it saturated
}

TEST_CASE("a user who leans too hard falls, and the run says when", "[nonlinear][loop]") {
  Conditions c;
  c.voltage_limit = 24;
  const auto t = run(c, constant_torque(400));
  REQUIRE(t.fell_at.has_value());
  CHECK_FALSE(t.diverged_at.has_value());
  CHECK(*t.fell_at < 24);
  CHECK(t.x.size() == static_cast<std::size_t>(std::lround(*t.fell_at / sample_time)));
  CHECK(fallen((Vector6() << 1.0, 0, 0.6, 0, 0, 0).finished()));
  CHECK_FALSE(fallen((Vector6() << 1.0, 0, -0.6, 0, 0, 0).finished()));
}

TEST_CASE("sensor noise is reproducible from its seed and changes the run", "[nonlinear][loop]") {
  Conditions a;
  a.noise = {0.001, 0.001, 0.001, 0.001, 0.01, 0.01};
  a.seed = 7;
  Conditions b = a;
  Conditions other = a;
  other.seed = 8;
  const auto s = constant_torque(5, 2);
  const auto ta = run(a, s), tb = run(b, s), tc = run(other, s);
  CHECK(ta.u == tb.u);
  CHECK(ta.u != tc.u);
}

TEST_CASE("quantised encoders give wheel speeds in whole counts per sample", "[nonlinear][loop]") {
  Conditions c;
  c.encoder_counts = 1000;
  Trajectory t;
  const Matrix26 K = corrected_lqr();
  int checked = 0;
  run_nonlinear(thesis_parameters(1.0), constant_torque(10, 1), [&](const Vector6& x, double, double) {
    // without noise the frame's rate is exact: the rest is counts / T
    const double counts = (x[4] - x[3]) * sample_time / (2 * M_PI / 1000);
    checked += std::abs(counts - std::round(counts)) < 1e-6;
    const Eigen::Vector2d u = K * x;
    return std::array<double, 2>{u[0], u[1]};
  }, c, t);
  CHECK(checked == static_cast<int>(t.x.size()));
}

TEST_CASE("with a sample of delay the voltages are the previous sample's", "[nonlinear][loop]") {
  Conditions now, late;
  late.delay = true;
  const auto a = run(now, constant_torque(10, 1));
  const auto b = run(late, constant_torque(10, 1));
  CHECK(b.u[0] == std::array<double, 2>{0, 0});
  CHECK(a.u[1] != b.u[1]);
}
