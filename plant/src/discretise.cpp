#include "fuzzy/plant/discretise.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace fuzzy::plant {

ZeroOrderHold zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  const auto n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

FirstOrderHold first_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  const auto n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.topLeftCorner(n, n) = A * T;
  M.block(0, n, n, m) = B * T;
  M.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m);  // d(u)/d(s) = du, with s = t / T
  const Eigen::MatrixXd E = M.exp();
  // With s = t/T the third block integrates u's increment per sample, so G2 multiplies (u[k+1] - u[k]).
  const Eigen::MatrixXd G1 = E.block(0, n, n, m);
  const Eigen::MatrixXd G2 = E.block(0, n + m, n, m);
  return {E.topLeftCorner(n, n), G1 - G2, G2};
}

}  // namespace fuzzy::plant
