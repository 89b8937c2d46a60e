// The nonlinear plant: a mechanical system (symmetric positive mass matrix,
// energy kept when nothing dissipates), whose Jacobian at rest is the
// corrected linear model.

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "fuzzy/plant/nonlinear.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace fuzzy::plant;

namespace {

Vector6 random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-3, 3), wheel(-20, 20);
  Vector6 x;
  x << angle(rng), rate(rng), angle(rng), rate(rng), wheel(rng), wheel(rng);
  return x;
}

/// One classical Runge–Kutta step with the currents held at 0 (motors open-circuit).
Vector6 rk4_open_circuit(const Parameters& p, const Vector6& x, double dt) {
  const auto f = [&](const Vector6& s) { return state_derivative_with_currents(p, s, 0, 0, 0); };
  const Vector6 k1 = f(x), k2 = f(x + dt / 2 * k1), k3 = f(x + dt / 2 * k2), k4 = f(x + dt * k3);
  return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

}  // namespace

TEST_CASE("the mass matrix is symmetric and positive definite everywhere", "[nonlinear]") {
  std::mt19937 rng(11);
  const double q = GENERATE(0.8, 1.0, 1.2);
  const Parameters p = thesis_parameters(q);
  for (int trial = 0; trial < 200; ++trial) {
    const auto e = equations_of_motion(p, random_state(rng), 1.5, -2.0, 3.0);
    CHECK((e.M - e.M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * e.M.cwiseAbs().maxCoeff());
    CHECK(Eigen::SelfAdjointEigenSolver<Matrix4>(e.M).eigenvalues().minCoeff() > 0);
  }
}

TEST_CASE("the 3 x 3 positive definite solve gives Eigen's LLT's bits", "[nonlinear]") {
  // Entries over nine decades, as the mass matrix's (1e-3 .. 1e2) and more.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int differing = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    Eigen::Matrix3d R;
    for (int i = 0; i < 9; ++i) R(i) = unit(rng) * std::pow(10.0, 3 * unit(rng));
    const Eigen::Matrix3d A = R * R.transpose() + 1e-3 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d b(100 * unit(rng), unit(rng), 1e-3 * unit(rng));
    const Eigen::Vector3d ours = solve_positive_definite(A, b), eigens = A.llt().solve(b);
    for (int i = 0; i < 3; ++i) differing += std::bit_cast<std::uint64_t>(ours[i]) != std::bit_cast<std::uint64_t>(eigens[i]);
  }
  CHECK(differing == 0);
}

TEST_CASE("with no friction, open-circuit motors and no torque, T + V is kept", "[nonlinear]") {
  Parameters p = thesis_parameters(1.0);
  p.b1 = 0;
  p.bd = 0;
  // leaning, swinging and turning at once, so every velocity product is at work
  Vector6 x;
  x << 0.1, 0.2, 0.05, -0.3, 2.0, -1.0;
  const double start = mechanical_energy(p, x);
  const double dt = 1e-4;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {  // 2 s
    x = rk4_open_circuit(p, x, dt);
    worst = std::max(worst, std::abs(mechanical_energy(p, x) - start));
  }
  std::printf("T + V = %.12g J at the start; largest drift over 2 s: %.3g J (%.3g relative)\n", start, worst, worst / std::abs(start));
  CHECK(std::abs(x[2]) > 0.5);  // it fell a long way: the test covered large angles
  CHECK(worst <= 1e-9 * std::abs(start));
}

TEST_CASE("the Jacobian at rest equals finite differences of the nonlinear right-hand side", "[nonlinear]") {
  const double q = GENERATE(0.8, 1.0, 1.2);
  const double bd = GENERATE(bd_anexo_a, bd_anexo_b);
  const Parameters p = thesis_parameters(q, bd);
  const LinearModel m = linearise_at_rest(p);
  const double h = 1e-6;
  for (int j = 0; j < 9; ++j) {  // six states, two voltages, M1
    Vector6 dx = Vector6::Zero();
    std::array<double, 3> du{0, 0, 0};
    if (j < 6) dx[j] = h;
    else du[static_cast<std::size_t>(j - 6)] = h;
    const Vector6 plus = state_derivative(p, dx, du[0], du[1], du[2]);
    const Vector6 minus = state_derivative(p, -dx, -du[0], -du[1], -du[2]);
    const Vector6 numeric = (plus - minus) / (2 * h);
    const Vector6 analytic = j < 6 ? Vector6(m.A.col(j)) : j < 8 ? Vector6(m.B.col(j - 6)) : Vector6(m.N.col(0));
    for (int i = 0; i < 6; ++i) CHECK_THAT(analytic[i], WithinAbs(numeric[i], 1e-7 * (1 + std::abs(numeric[i]))));
  }
}

TEST_CASE("the corrected linear model differs from Anexo A where the thesis slipped", "[nonlinear]") {
  const Parameters p = thesis_parameters(1.0);
  const LinearModel corrected = linearise_at_rest(p), thesis = linearise(p);
  double unstable = 0;
  for (const auto& e : eigenvalues(corrected.A)) unstable = std::max(unstable, e.real());
  CHECK_THAT(unstable, WithinAbs(3.74, 0.01));  // Anexo A: 4.7221205
  CHECK(corrected.A(1, 3) * thesis.A(1, 3) < 0);  // A24 changes sign
  CHECK(corrected.A(4, 2) < 0);                   // A53: Anexo A prints +120.0
  CHECK(thesis.A(4, 2) > 100);
  // the same hip: the trunk's own rows agree within a few per cent
  CHECK_THAT(corrected.A(1, 0), WithinRel(thesis.A(1, 0), 0.02));
}

TEST_CASE("near rest the nonlinear plant moves as its Jacobian says", "[nonlinear]") {
  const Parameters p = thesis_parameters(1.0, bd_anexo_b);
  const LinearModel m = linearise_at_rest(p);
  Vector6 x;
  x << 1e-5, -2e-5, 3e-6, 1e-5, 4e-5, -3e-5;
  const Vector6 linear = m.A * x + m.B * Eigen::Vector2d(1e-4, -2e-4) + m.N.col(0) * 5e-5;
  const Vector6 nonlinear = state_derivative(p, x, 1e-4, -2e-4, 5e-5);
  CHECK((linear - nonlinear).cwiseAbs().maxCoeff() <= 1e-9 * linear.cwiseAbs().maxCoeff());
}
