#include "fuzzy/plant/lqr.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace fuzzy::plant {
namespace {

using Eigen::MatrixXd;

std::vector<std::complex<double>> poles(const MatrixXd& M) {
  const Eigen::EigenSolver<MatrixXd> solver(M, false);
  return {solver.eigenvalues().begin(), solver.eigenvalues().end()};
}

/// Solves Ac'X + X Ac = -W by the Kronecker form (fine for the sizes here).
MatrixXd lyapunov(const MatrixXd& Ac, const MatrixXd& W) {
  const auto n = Ac.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  // vec(Ac'X + X Ac) = (I ⊗ Ac' + Ac' ⊗ I) vec(X)
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      L.block(i * n, j * n, n, n) += I(i, j) * Ac.transpose();
      L.block(i * n, j * n, n, n) += Ac(j, i) * I;
    }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(W.data(), n * n);
  const Eigen::VectorXd x = L.partialPivLu().solve(-w);
  MatrixXd X = Eigen::Map<const MatrixXd>(x.data(), n, n);
  return (X + X.transpose()) / 2;
}

double care_residual(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& X) {
  const MatrixXd terms[] = {A.transpose() * X, X * A, X * G * X, Q};
  const double scale = terms[0].norm() + terms[1].norm() + terms[2].norm() + terms[3].norm();
  return (terms[0] + terms[1] - terms[2] + terms[3]).norm() / scale;
}

}  // namespace

LqrResult lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const auto n = A.rows();
  const MatrixXd G = B * R.llt().solve(B.transpose());
  MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();

  // Newton's iteration for sign(H) with determinant scaling.
  MatrixXd Z = H;
  for (int k = 0; k < 100; ++k) {
    const auto lu = Z.partialPivLu();
    const double c = std::pow(std::abs(lu.determinant()), -1.0 / static_cast<double>(2 * n));
    const MatrixXd next = (c * Z + lu.inverse() / c) / 2;
    const double change = (next - Z).norm() / next.norm();
    Z = next;
    if (change < 1e-14) break;
  }
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  MatrixXd X = lhs.colPivHouseholderQr().solve(-rhs);
  X = (X + X.transpose()) / 2;

  // Newton–Kleinman refinement: (A - G X)' X+ + X+ (A - G X) = -(Q + X G X).
  double residual = care_residual(A, G, Q, X);
  for (int k = 0; k < 5 && residual > 1e-15; ++k) {
    const MatrixXd next = lyapunov(A - G * X, Q + X * G * X);
    const double r = care_residual(A, G, Q, next);
    if (!(r < residual)) break;
    X = next;
    residual = r;
  }
  LqrResult out;
  out.X = X;
  out.K = -R.llt().solve(B.transpose() * X);
  out.closed_loop_poles = poles(A + B * out.K);
  out.residual = residual;
  return out;
}

LqrResult dlqr(const MatrixXd& Phi, const MatrixXd& Gamma, const MatrixXd& Q, const MatrixXd& R) {
  const auto n = Phi.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd Ak = Phi, Gk = Gamma * R.llt().solve(Gamma.transpose()), Hk = Q;
  for (int k = 0; k < 60; ++k) {
    const auto W = (I + Gk * Hk).partialPivLu();
    const MatrixXd WA = W.solve(Ak), WG = W.solve(Gk);
    const MatrixXd Hn = Hk + Ak.transpose() * Hk * WA;
    const MatrixXd Gn = Gk + Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    const double change = (Hn - Hk).norm() / Hn.norm();
    Hk = (Hn + Hn.transpose()) / 2;
    Gk = (Gn + Gn.transpose()) / 2;
    if (change < 1e-15) break;
  }
  const MatrixXd& X = Hk;
  const MatrixXd S = R + Gamma.transpose() * X * Gamma;
  LqrResult out;
  out.X = X;
  out.K = -S.llt().solve(Gamma.transpose() * X * Phi);
  out.closed_loop_poles = poles(Phi + Gamma * out.K);
  const MatrixXd terms[] = {Phi.transpose() * X * Phi, Phi.transpose() * X * Gamma * S.llt().solve(Gamma.transpose() * X * Phi), Q, X};
  out.residual = (terms[0] - terms[1] + terms[2] - terms[3]).norm() / (terms[0].norm() + terms[1].norm() + terms[2].norm() + terms[3].norm());
  return out;
}

MatrixXd thesis_Q() {
  const double wheel = 1 / (36 * std::numbers::pi * std::numbers::pi);
  Eigen::VectorXd d(6);
  d << std::pow(0.174, -2), 0.01, std::pow(1.74, -2), 0.01, wheel, wheel;
  return d.asDiagonal();
}

MatrixXd thesis_R() { return (Eigen::VectorXd(2) << 1.0 / 576, 1.0 / 576).finished().asDiagonal(); }

Matrix26 published_K() {
  Matrix26 K;
  K << 39.546733, 12.611844, 258.31482, 52.915847, 0.8744151, 1.5445843,  //
      39.546733, 12.611844, 258.31482, 52.915847, 1.5445843, 0.8744151;
  return K;
}

Eigen::Matrix<double, 6, 4> published_observer_gain() {
  Eigen::Matrix<double, 6, 4> Ko;
  Ko << -2.0200713, -299.86018, -73.920331, -100.4138,  //
      -20.079437, 519.62328, 129.11852, 172.82767,       //
      21, 1, 0.2481319, 0.3333333,                        //
      22.846204, -90.056564, -27.830491, -34.457389,      //
      120.17007, 149.34016, 49.963883, 41.098826,         //
      120.17007, 149.34016, 34.208581, 61.559755;
  return Ko;
}

}  // namespace fuzzy::plant
