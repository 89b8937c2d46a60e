#pragma once
// Exact discretisation of x_dot = A x + B u over a sample time T, from the
// matrix exponential of an augmented matrix (Van Loan's construction).

#include <Eigen/Dense>

namespace fuzzy::plant {

/// u held constant over each sample:
///   expm([A B; 0 0] T) = [Phi Gamma; 0 I],   x[k+1] = Phi x[k] + Gamma u[k].
struct ZeroOrderHold {
  Eigen::MatrixXd Phi;
  Eigen::MatrixXd Gamma;
};

/// u linear between samples (what Scilab's csim does with sampled inputs). In
/// s = t / T, with u = u[k] + s (u[k+1] - u[k]):
///   expm([A T, B T, 0; 0 0 I; 0 0 0]) = [Phi G1 G2; 0 I I; 0 0 I],
///   x[k+1] = Phi x[k] + (G1 - G2) u[k] + G2 u[k+1].
struct FirstOrderHold {
  Eigen::MatrixXd Phi;
  Eigen::MatrixXd Gamma0;  ///< multiplies u[k]
  Eigen::MatrixXd Gamma1;  ///< multiplies u[k+1]
};

[[nodiscard]] ZeroOrderHold zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);
[[nodiscard]] FirstOrderHold first_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);

}  // namespace fuzzy::plant
