#include "fuzzy/plant/model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace fuzzy::plant {

Parameters thesis_parameters(double q, double bd) {
  Parameters p;
  p.q = q;
  // As the listings write them: 55.5*propo^2, ... The square as a product, which is what the
  // optimising compiler made of std::pow(q, 2) when the goldens were written, at every
  // optimisation level (unoptimised, the call is the C library's pow, which can differ in the
  // last bit); q^3 and q^4 are the C library's pow at every level.
  const double q2 = q * q, q3 = std::pow(q, 3), q4 = std::pow(q, 4);
  p.m1 = 55.5 * q2;
  p.Lcm1 = 0.304 * q;
  p.L1 = 0.806 * q;
  p.Iy1 = 2.19 * q4;
  p.Iz1 = 3.465 * q4;
  p.Kt = 165 * q3;
  p.b1 = 18 * q3;
  p.m2 = 23.4 * q2;
  p.L2 = 0.887 * q;
  p.Lcm2 = 0.525 * q;
  p.Iy2 = 1.458 * q4;
  p.Iz2 = 0.552 * q4;
  p.bd = bd;
  return p;
}

LinearModel linearise(const Parameters& p) {
  // Anexo A's auxiliary terms, statement by statement (the OCR's ly1, ls2, lap,
  // lmL4 ... are Iy1, Is2, Iap, ImL4).
  const double m1 = p.m1, Lcm1 = p.Lcm1, L2 = p.L2, m2 = p.m2, Lcm2 = p.Lcm2, m3 = p.m3, md = p.md, D = p.D;
  const double Iy1 = p.Iy1, Iy2 = p.Iy2, Iy3 = p.Iy3, Iyd = p.Iyd, Im = p.Im, r = p.r;
  const double Iz1 = p.Iz1, Iz2 = p.Iz2, Iz3 = p.Iz3, Izd = p.Izd, Bw = p.B;
  const double Kt = p.Kt, b1 = p.b1, bd = p.bd, K = p.K, Rd = p.Rd, g = p.g;

  const double den = (m3 + m2 + m1 + 3 * md) * D * D + 4 * (Iyd + Im * r * r);
  const double mL12 = m1 * Lcm1 + m1 * L2 + m2 * Lcm2;
  const double Is1 = m1 * Lcm1 * Lcm1 + Iy1 - (m1 * D * Lcm1) * (m1 * D * Lcm1) / den;
  const double Is2 = Iy1 + m1 * Lcm1 * (Lcm1 + L2 - mL12 * D * D / den);
  const double Is3 = Iy3 + Iy2 + Iy1 + m2 * Lcm2 * Lcm2 + m1 * (L2 + Lcm1) * (L2 + Lcm1) - mL12 * mL12 * D * D / den;
  const double Is4sq = Is1 * Is3 - Is2 * Is2;  // Is4^2
  const double Iap = (m1 + m2 + m3 + 3 * md) * D * D / 4 + Iyd + r * r * Im;
  const double Iam = (Iz1 + Iz2 + Iz3 + 2 * Izd + md * Bw * Bw / 4) * (D / Bw) * (D / Bw) + Iyd + r * r * Im;
  const double Ir3 = 4 * Is2 / Is3 + D * r * mL12 * Is2 / (Is3 * Iap) - D * r * m1 * Lcm1 / Iap;
  const double Ir1 = 4 * Is1 / Is2 + D * r * mL12 * Is1 / (Is2 * Iap) - D * r * m1 * Lcm1 / Iap;
  const double ImL4 = Is2 * Ir1 * mL12 - Is3 * Ir3 * m1 * Lcm1;

  LinearModel m;
  Matrix6& A = m.A;
  A.setZero();
  A(0, 1) = 1;
  A(2, 3) = 1;
  A(1, 0) = Is3 / Is4sq * (m1 * g * Lcm1 * (1 - Is2 / Is3) - Kt);
  A(1, 1) = -Is3 / Is4sq * b1;
  A(1, 2) = Is3 / Is4sq * (m1 * Lcm1 - mL12 * Is2 / Is3) * g;
  A(1, 3) = Is3 / Is4sq * (bd / 2 - K * K / (2 * Rd)) * Ir3;
  A(1, 4) = A(1, 5) = -Is3 / Is4sq * (bd / 4 + K * K / (4 * Rd)) * r * Ir3;
  A(3, 0) = -Is2 / Is4sq * (m1 * g * Lcm1 * (1 - Is1 / Is2) - Kt);
  A(3, 1) = Is2 / Is4sq * b1;
  A(3, 2) = -Is2 / Is4sq * (m1 * Lcm1 - mL12 * Is1 / Is2) * g;
  A(3, 3) = Is2 / Is4sq * (-bd / 2 + K * K / (2 * Rd)) * Ir1;
  A(3, 4) = A(3, 5) = Is2 / Is4sq * (bd / 4 + K * K / (4 * Rd)) * r * Ir1;
  A(4, 0) = D / (2 * Iap * Is4sq) * (g * m1 * Lcm1 * (m1 * Lcm1 * (Is2 - Is3) + mL12 * (Is2 - Is1)) + Kt * (Is3 * m1 * Lcm1 - Is2 * mL12));
  A(4, 1) = b1 * D / (2 * Iap * Is4sq) * (Is3 * m1 * Lcm1 - Is2 * mL12);
  A(4, 2) = g * D / (2 * Iap * Is4sq) * (m1 * Lcm1 * (Is3 * mL12 - Is2 * m1 * Lcm1) + mL12 * (Is2 * m1 * Lcm1 - Is1 * mL12));
  A(4, 3) = (bd - K * K / Rd) / Iap * (r + D * ImL4 / (4 * Is4sq));
  A(4, 4) = -r / 2 * (r / Iam + r / Iap + ImL4 * D / (4 * Iap * Is4sq)) * (bd + K * K / Rd);
  A(4, 5) = r / 2 * (r / Iam - r / Iap - ImL4 * D / (4 * Iap * Is4sq)) * (bd + K * K / Rd);
  for (int j = 0; j < 4; ++j) A(5, j) = A(4, j);
  A(5, 4) = A(4, 5);
  A(5, 5) = A(4, 4);

  Matrix62& B = m.B;
  B.setZero();
  B(1, 0) = B(1, 1) = Is3 * K * Ir3 / (4 * Rd * Is4sq);
  B(3, 0) = B(3, 1) = -Is2 * K * Ir1 / (4 * Rd * Is4sq);
  B(4, 0) = B(5, 1) = K / (2 * Rd) * (r / Iam + r / Iap + ImL4 * D / (4 * Iap * Is4sq));
  B(4, 1) = B(5, 0) = K / (2 * Rd) * (-r / Iam + r / Iap + ImL4 * D / (4 * Iap * Is4sq));

  m.N.setZero();
  m.N(1, 0) = Is3 / Is4sq;
  m.N(3, 0) = -Is2 / Is4sq;
  m.N(4, 0) = m.N(5, 0) = D * (mL12 * Is2 - m1 * Lcm1 * Is3) / (2 * Iap * Is4sq);

  m.C.setZero();
  m.C(0, 2) = 1;
  m.C(1, 3) = 1;
  m.C(2, 3) = -1;
  m.C(2, 4) = 1;
  m.C(3, 3) = -1;
  m.C(3, 5) = 1;
  return m;
}

Matrix62 command_offsets() {
  Matrix62 S = Matrix62::Zero();
  S(4, 0) = -1;  // h
  S(4, 1) = -1;  // f
  S(5, 0) = 1;
  S(5, 1) = -1;
  return S;
}

Matrix63 with_commands(const LinearModel& m, const Matrix26& K) {
  Matrix63 N = m.N;
  N.rightCols<2>() = m.B * K * command_offsets();
  return N;
}

std::vector<std::complex<double>> eigenvalues(const Matrix6& A) {
  const Eigen::EigenSolver<Matrix6> solver(A, false);
  std::vector<std::complex<double>> out(solver.eigenvalues().begin(), solver.eigenvalues().end());
  return out;
}

namespace {
int rank(const Eigen::MatrixXd& M) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  svd.setThreshold(1e-10);
  return static_cast<int>(svd.rank());
}
}  // namespace

int controllability_rank(const Matrix6& A, const Matrix62& B) {
  Eigen::MatrixXd M(6, 12);
  Eigen::MatrixXd block = B;
  for (int k = 0; k < 6; ++k, block = A * block) M.middleCols(2 * k, 2) = block;
  return rank(M);
}

int observability_rank(const Matrix6& A, const Matrix46& C) {
  Eigen::MatrixXd M(24, 6);
  Eigen::MatrixXd block = C;
  for (int k = 0; k < 6; ++k, block = block * A) M.middleRows(4 * k, 4) = block;
  return rank(M);
}

}  // namespace fuzzy::plant
