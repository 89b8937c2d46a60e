// segway-sim model: A, B, eigenvalues, ranks and the LQR recomputed beside the published gains.

#include <fmt/format.h>

#include <complex>

#include "sim.hpp"

namespace segway_sim {
namespace {

std::string matrix_text(const Eigen::MatrixXd& M) {
  std::string out;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out += "  ";
    for (Eigen::Index j = 0; j < M.cols(); ++j) out += fmt::format("{:>14.7g}", M(i, j));
    out += '\n';
  }
  return out;
}

std::string poles_text(const std::vector<std::complex<double>>& poles) {
  std::string out;
  for (const auto& p : poles) out += p.imag() == 0 ? fmt::format("  {:.7f}", p.real()) : fmt::format("  {:.7f}{:+.7f}i", p.real(), p.imag());
  return out;
}

}  // namespace

int model(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--q", "--bd", "--model"});
  if (o.plant.model == "nonlinear") throw Usage("model prints a linear model: --model thesis or linear");
  const double bd = o.bd.value_or(bd_anexo_a);
  const LinearModel m = linear_model(o.plant.model, thesis_parameters(o.q, bd));
  fmt::print("{}, q = {}, bd = {}\n\nA =\n{}\nB =\n{}\nN (M1) =\n{}\n",
             o.plant.model == "linear" ? "The nonlinear plant linearised at rest (docs/plant.md)" : "Linearised vehicle + user (Anexo A)", o.q, bd,
             matrix_text(m.A), matrix_text(m.B), matrix_text(m.N.col(0)));
  fmt::print("open-loop eigenvalues:{}\n", poles_text(eigenvalues(m.A)));
  fmt::print("rank of controllability {}, of observability {}\n\n", controllability_rank(m.A, m.B), observability_rank(m.A, m.C));
  const auto lqr_result = lqr(m.A, m.B, thesis_Q(), thesis_R());
  fmt::print("LQR with Section 6.1's Q and R (Riccati residual {:.1e}):\nK =\n{}published K_ot =\n{}", lqr_result.residual,
             matrix_text(lqr_result.K), matrix_text(published_K()));
  const double rel = ((lqr_result.K - published_K()).cwiseAbs().array() / published_K().cwiseAbs().array()).maxCoeff();
  fmt::print("largest relative difference {:.2e}\n", rel);
  fmt::print("closed-loop poles, recomputed K:{}\n", poles_text(lqr_result.closed_loop_poles));
  fmt::print("closed-loop poles, published K_ot:{}\n", poles_text(eigenvalues(m.A + m.B * published_K())));
  fmt::print("observer poles, published K_o:{}\n", poles_text(eigenvalues(m.A - published_observer_gain() * m.C)));
  const auto plant = sample(m);
  const auto d = dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R());
  fmt::print("\n100 Hz LQR (discrete Riccati residual {:.1e}):\nK =\n{}closed-loop poles (z):{}\n", d.residual, matrix_text(d.K),
             poles_text(d.closed_loop_poles));
  return exit_ok;
}

}  // namespace segway_sim
