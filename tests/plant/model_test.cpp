// The linearised plant and the LQR against the numbers Section 6.1 prints (digest §8).

#include <catch2/catch.hpp>

#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

#include "fuzzy/plant/discretise.hpp"
#include "fuzzy/plant/lqr.hpp"
#include "fuzzy/plant/model.hpp"
#include "fuzzy/plant/scenario.hpp"

using Catch::Matchers::WithinAbs;
using namespace fuzzy::plant;

namespace {

/// Sorted by real part, then imaginary part, so printed lists can be matched in order.
std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return v;
}

void check_printed(const std::vector<std::complex<double>>& got, std::vector<std::complex<double>> printed) {
  const auto g = sorted(got);
  printed = sorted(printed);
  REQUIRE(g.size() == printed.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    CHECK_THAT(g[i].real(), WithinAbs(printed[i].real(), 5e-8));  // the thesis prints 7 decimals
    CHECK_THAT(g[i].imag(), WithinAbs(printed[i].imag(), 5e-8));
  }
}

}  // namespace

TEST_CASE("open-loop eigenvalues and ranks are Section 6.1's", "[plant]") {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  check_printed(eigenvalues(m.A), {4.7221205, -6.6678176, -4.2753688, {-2.1288875, 0.8623239}, {-2.1288875, -0.8623239}, -0.7662054});
  CHECK(controllability_rank(m.A, m.B) == 6);
  CHECK(observability_rank(m.A, m.C) == 6);
}

TEST_CASE("the recomputed LQR places the printed closed-loop poles", "[plant][lqr]") {
  // The printed poles are those of the unrounded gain: the LQR recomputed here
  // matches all 7 printed decimals, while K_ot as printed (8 significant digits)
  // moves them by up to 2.4e-7.
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  const std::vector<std::complex<double>> printed{{-6.9416039, 2.8882099}, {-6.9416039, -2.8882099}, {-2.3152927, 1.4659498},
                                                  {-2.3152927, -1.4659498}, -2.9552677, -1.3534405};
  check_printed(lqr(m.A, m.B, thesis_Q(), thesis_R()).closed_loop_poles, printed);
  const auto published = sorted(eigenvalues(m.A + m.B * published_K()));
  const auto expected = sorted(printed);
  for (std::size_t i = 0; i < published.size(); ++i) CHECK(std::abs(published[i] - expected[i]) < 3e-7);
}

TEST_CASE("the LQR recomputed with Section 6.1's weights is K_ot", "[plant][lqr]") {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  const auto result = lqr(m.A, m.B, thesis_Q(), thesis_R());
  CHECK(result.residual <= 1e-9);
  const Matrix26 K = result.K;
  const double relative = ((K - published_K()).cwiseAbs().array() / published_K().cwiseAbs().array()).maxCoeff();
  CHECK(relative <= 1e-6);
  for (const auto& p : result.closed_loop_poles) CHECK(p.real() < 0);
}

TEST_CASE("Anexo B's friction does not reproduce Section 6.1", "[plant]") {
  // The digest's finding, kept as a fact: bd = 0.0035 moves the unstable eigenvalue.
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_b));
  const auto e = sorted(eigenvalues(m.A));
  CHECK(std::abs(e.back().real() - 4.7221205) > 1e-4);
}

TEST_CASE("the published observer places its poles at -18±3i, -19±4i, -21, -21", "[plant]") {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  const auto poles = sorted(eigenvalues(m.A - published_observer_gain() * m.C));
  // K_o is printed to 8 significant digits, and -21 is a double pole (sensitive), so the check is loose.
  const std::vector<std::complex<double>> printed = sorted({{-18, 3}, {-18, -3}, {-19, 4}, {-19, -4}, -21, -21});
  for (std::size_t i = 0; i < poles.size(); ++i) CHECK(std::abs(poles[i] - printed[i]) < 1e-2);
}

TEST_CASE("the zero- and first-order holds equal their series", "[plant][discretise]") {
  const auto m = linearise(thesis_parameters(1.2, bd_anexo_b));
  const double T = sample_time;
  Eigen::MatrixXd B(6, 3);
  B << m.B, m.N.col(0);
  // Φ = Σ (AT)^k / k!, ∫₀ᵀ e^{As} ds = Σ A^k T^{k+1}/(k+1)!, and for the ramp part Σ A^k T^{k+1}/(k+2)!.
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero(6, 6), integral = Phi, ramp = Phi, power = Eigen::MatrixXd::Identity(6, 6);
  double factorial = 1;  // k!
  for (int k = 0; k < 30; ++k) {
    Phi += power * std::pow(T, k) / factorial;
    integral += power * std::pow(T, k + 1) / (factorial * (k + 1));
    ramp += power * std::pow(T, k + 1) / (factorial * (k + 1) * (k + 2));
    power = power * m.A;
    factorial *= k + 1;
  }
  const auto zoh = zero_order_hold(m.A, B, T);
  CHECK((zoh.Phi - Phi).norm() <= 1e-13 * Phi.norm());
  CHECK((zoh.Gamma - integral * B).norm() <= 1e-13 * (integral * B).norm());
  const auto foh = first_order_hold(m.A, B, T);
  CHECK((foh.Phi - Phi).norm() <= 1e-13 * Phi.norm());
  CHECK((foh.Gamma1 - ramp * B).norm() <= 1e-13 * (ramp * B).norm());
  CHECK((foh.Gamma0 - (integral - ramp) * B).norm() <= 1e-13 * ((integral - ramp) * B).norm());
}

TEST_CASE("the 100 Hz LQR solves its Riccati equation and stabilises the sampled plant", "[plant][lqr]") {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  Eigen::MatrixXd B = m.B;
  const auto zoh = zero_order_hold(m.A, B, sample_time);
  const auto result = dlqr(zoh.Phi, zoh.Gamma, thesis_Q(), thesis_R());
  CHECK(result.residual <= 1e-9);
  for (const auto& p : result.closed_loop_poles) CHECK(std::abs(p) < 1);
  // Sampled fast, the discrete gain approaches the continuous one.
  const Matrix26 K = result.K;
  CHECK(((K - published_K()).cwiseAbs().array() / published_K().cwiseAbs().array()).maxCoeff() < 0.15);
}
