#pragma once
// Linear-quadratic regulators (Section 6.1 of the thesis) and the published gains.

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "fuzzy/plant/model.hpp"

namespace fuzzy::plant {

struct LqrResult {
  Eigen::MatrixXd K;  ///< u = K x (the sign embedded, as the thesis writes K_ot)
  Eigen::MatrixXd X;  ///< the stabilising solution of the Riccati equation
  std::vector<std::complex<double>> closed_loop_poles;  ///< of A + B K (continuous) or Phi + Gamma K (discrete)
  double residual = 0.0;  ///< ||Riccati residual||_F / (sum of the terms' norms)
};

/// Continuous-time LQR: minimises ∫ x'Qx + u'Ru dt. X solves
///   A'X + XA - X B R⁻¹ B' X + Q = 0,   K = -R⁻¹ B' X.
/// X comes from the matrix sign function of the Hamiltonian
/// H = [A, -BR⁻¹B'; -Q, -A'] (its stable invariant subspace is range [I; X]),
/// refined by Newton–Kleinman steps until the residual stops falling.
[[nodiscard]] LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// Discrete-time LQR: minimises Σ x'Qx + u'Ru. X solves
///   X = Phi'XPhi - Phi'XGamma (R + Gamma'XGamma)⁻¹ Gamma'XPhi + Q,   K = -(R + Gamma'XGamma)⁻¹ Gamma'XPhi,
/// by the structure-preserving doubling algorithm.
[[nodiscard]] LqrResult dlqr(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// Section 6.1's weights: Q = diag(0.174⁻², 0.01, 1.74⁻², 0.01, 1/(36π²), 1/(36π²)), R = diag(1/576, 1/576).
[[nodiscard]] Eigen::MatrixXd thesis_Q();
[[nodiscard]] Eigen::MatrixXd thesis_R();

/// K_ot as printed (Anexo A), designed once for q = 1 and kept for every user.
[[nodiscard]] Matrix26 published_K();
/// The observer gain K_o as printed (poles -18±3i, -19±4i, -21, -21).
[[nodiscard]] Eigen::Matrix<double, 6, 4> published_observer_gain();

}  // namespace fuzzy::plant
