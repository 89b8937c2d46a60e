#include "fuzzy/plant/nonlinear.hpp"

#include <cmath>

namespace fuzzy::plant {
namespace {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

/// The sines and cosines every term needs, each computed once per evaluation.
struct Angles {
  double s3, c3, s13, c13, c1;  ///< of φ3, φ1 + φ3 and φ1
  explicit Angles(const Vector6& x)
      : s3(std::sin(x[2])), c3(std::cos(x[2])), s13(std::sin(x[0] + x[2])), c13(std::cos(x[0] + x[2])), c1(std::cos(x[0])) {}
};

/// Partial velocities and velocity-product accelerations of the two links'
/// centres of mass; the platform's and the wheels' centres move along the
/// heading only and their partial velocities are constant (see mass_matrix).
struct LinkKinematics {
  Matrix34 J1, J2;           ///< rows: forward, left, up; columns: φ̇1, φ̇3, α̇D, α̇E
  Eigen::Vector3d c1, c2;    ///< acceleration minus J s̈
};

LinkKinematics link_kinematics(const Parameters& p, const Vector6& x, const Angles& a) {
  const double w1 = x[1], w3 = x[3], aD = x[4], aE = x[5];
  const double s3 = a.s3, c3 = a.c3, s13 = a.s13, c13 = a.c13;
  const double k = p.D / (2 * p.B);           // ψ̇ per unit of α̇D − α̇E
  const double v3 = p.D / 4 * (aD + aE);      // forward speed of the axle's midpoint
  const double psi_dot = k * (aD - aE);
  const double w13 = w1 + w3;
  // reach of each centre of mass forward of the axle, and its rate
  const double h1 = p.L2 * s3 + p.Lcm1 * s13, h1_dot = p.L2 * c3 * w3 + p.Lcm1 * c13 * w13;
  const double h2 = p.Lcm2 * s3, h2_dot = p.Lcm2 * c3 * w3;

  LinkKinematics lk;
  lk.J1 << p.Lcm1 * c13, p.L2 * c3 + p.Lcm1 * c13, p.D / 4, p.D / 4,  //
      0, 0, h1 * k, -h1 * k,                                          //
      -p.Lcm1 * s13, -p.L2 * s3 - p.Lcm1 * s13, 0, 0;
  lk.J2 << 0, p.Lcm2 * c3, p.D / 4, p.D / 4,  //
      0, 0, h2 * k, -h2 * k,                  //
      0, -p.Lcm2 * s3, 0, 0;
  // d/dt(J) ṡ plus ψ̇ e3 × v (the frame turns with the heading)
  lk.c1 << -p.L2 * s3 * w3 * w3 - p.Lcm1 * s13 * w13 * w13 - h1 * psi_dot * psi_dot,  //
      2 * h1_dot * psi_dot + v3 * psi_dot,                                            //
      -p.L2 * c3 * w3 * w3 - p.Lcm1 * c13 * w13 * w13;
  lk.c2 << -p.Lcm2 * s3 * w3 * w3 - h2 * psi_dot * psi_dot,  //
      2 * h2_dot * psi_dot + v3 * psi_dot,                    //
      -p.Lcm2 * c3 * w3 * w3;
  return lk;
}

/// Σ m Jᵀ J + M_rot, multiplied out (docs/plant.md): the platform (m3) and
/// the wheels' centres move along the heading at D/4 (α̇D + α̇E) and D/2 α̇.
Matrix4 mass_matrix(const Parameters& p, const Angles& a) {
  const double s3 = a.s3, c3 = a.c3, s13 = a.s13, c13 = a.c13;
  const double k = p.D / (2 * p.B);
  const double h1 = p.L2 * s3 + p.Lcm1 * s13, h2 = p.Lcm2 * s3;
  const double forward = (p.m1 + p.m2 + p.m3) * p.D * p.D / 16;  // ½ Σ m (D/4)² (α̇D + α̇E)²
  // ½ Σ m h² ψ̇² and ½ Σ Iz ψ̇², ψ̇ = k (α̇D − α̇E)
  const double turn = (p.m1 * h1 * h1 + p.m2 * h2 * h2 + p.Iz1 + p.Iz2 + p.Iz3 + 2 * p.Izd) * k * k;
  const double wheel = p.md * p.D * p.D / 4 + p.Iyd + p.r * p.r * p.Im;  // each wheel's own translation and spin
  const double trunk = p.m1 * p.L2 * p.Lcm1 * a.c1;
  Matrix4 M;
  M(0, 0) = p.m1 * p.Lcm1 * p.Lcm1 + p.Iy1;
  M(0, 1) = p.m1 * p.Lcm1 * p.Lcm1 + trunk + p.Iy1;
  M(1, 1) = p.m1 * (p.L2 * p.L2 + p.Lcm1 * p.Lcm1) + 2 * trunk + p.m2 * p.Lcm2 * p.Lcm2 + p.Iy1 + p.Iy2 + p.Iy3;
  M(0, 2) = M(0, 3) = p.m1 * p.Lcm1 * c13 * p.D / 4;
  M(1, 2) = M(1, 3) = (p.m1 * (p.L2 * c3 + p.Lcm1 * c13) + p.m2 * p.Lcm2 * c3) * p.D / 4;
  M(2, 2) = M(3, 3) = forward + turn + wheel;
  M(2, 3) = forward - turn;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
  return M;
}

}  // namespace

std::array<double, 2> motor_currents(const Parameters& p, const Vector6& x, double eD, double eE) {
  return {(eD - p.K * (p.r * x[4] - x[3])) / p.Rd, (eE - p.K * (p.r * x[5] - x[3])) / p.Rd};
}

EquationsOfMotion equations_of_motion(const Parameters& p, const Vector6& x, double iD, double iE, double M1) {
  const Angles a(x);
  const LinkKinematics lk = link_kinematics(p, x, a);
  const double phi1 = x[0], w1 = x[1], w3 = x[3], aD = x[4], aE = x[5];
  const double s3 = a.s3, s13 = a.s13;
  const double slip_D = p.r * aD - w3, slip_E = p.r * aE - w3;  // the motors' relative speeds
  Vector4 Q;
  Q << p.m1 * p.g * p.Lcm1 * s13 - p.Kt * phi1 - p.b1 * w1 + M1,
      p.m1 * p.g * (p.L2 * s3 + p.Lcm1 * s13) + p.m2 * p.g * p.Lcm2 * s3 + p.bd * (slip_D + slip_E) - p.K * (iD + iE),
      -p.bd * p.r * slip_D + p.K * p.r * iD,  //
      -p.bd * p.r * slip_E + p.K * p.r * iE;
  return {mass_matrix(p, a), Q - p.m1 * lk.J1.transpose() * lk.c1 - p.m2 * lk.J2.transpose() * lk.c2};
}

Vector6 state_derivative_with_currents(const Parameters& p, const Vector6& x, double iD, double iE, double M1) {
  const EquationsOfMotion e = equations_of_motion(p, x, iD, iE, M1);
  // In σ = (αD + αE)/2, δ = (αD − αE)/2 the mass matrix splits: M(0,2) = M(0,3),
  // M(1,2) = M(1,3), M(2,2) = M(3,3), so the turn δ is alone and the rest is 3 × 3.
  const double turn = (e.rhs[2] - e.rhs[3]) / (2 * (e.M(2, 2) - e.M(2, 3)));
  Eigen::Matrix3d A;
  A << e.M(0, 0), e.M(0, 1), 2 * e.M(0, 2),  //
      e.M(0, 1), e.M(1, 1), 2 * e.M(1, 2),   //
      2 * e.M(0, 2), 2 * e.M(1, 2), 2 * (e.M(2, 2) + e.M(2, 3));
  const Eigen::Vector3d z = solve_positive_definite(A, Eigen::Vector3d(e.rhs[0], e.rhs[1], e.rhs[2] + e.rhs[3]));
  Vector6 dx;
  dx << x[1], z[0], x[3], z[1], z[2] + turn, z[2] - turn;
  return dx;
}

Vector6 state_derivative(const Parameters& p, const Vector6& x, double eD, double eE, double M1) {
  const auto i = motor_currents(p, x, eD, eE);
  return state_derivative_with_currents(p, x, i[0], i[1], M1);
}

double mechanical_energy(const Parameters& p, const Vector6& x) {
  const Vector4 u(x[1], x[3], x[4], x[5]);
  const double kinetic = 0.5 * u.dot(mass_matrix(p, Angles(x)) * u);
  const double potential = p.m1 * p.g * (p.L2 * (std::cos(x[2]) - 1) + p.Lcm1 * (std::cos(x[0] + x[2]) - 1)) +
                           p.m2 * p.g * p.Lcm2 * (std::cos(x[2]) - 1) + p.Kt * x[0] * x[0] / 2;
  return kinetic + potential;
}

LinearModel linearise_at_rest(const Parameters& p) {
  // The generalised forces' linear parts at rest: Q ≈ S [φ1; φ3] + V ṡ + E [eD; eE] + n M1
  // (the velocity products of f are of second order and drop out).
  Eigen::Matrix<double, 4, 2> S = Eigen::Matrix<double, 4, 2>::Zero();
  S << p.m1 * p.g * p.Lcm1 - p.Kt, p.m1 * p.g * p.Lcm1,  //
      p.m1 * p.g * p.Lcm1, p.m1 * p.g * (p.L2 + p.Lcm1) + p.m2 * p.g * p.Lcm2,  //
      0, 0,  //
      0, 0;
  const double electric = p.K * p.K / p.Rd;  // back-emf through the armature: K² / Rd per unit of relative speed
  const double friction = p.bd + electric;
  Matrix4 V = Matrix4::Zero();
  V(0, 0) = -p.b1;
  V(1, 1) = -2 * friction;
  V(1, 2) = V(1, 3) = V(2, 1) = V(3, 1) = p.r * friction;
  V(2, 2) = V(3, 3) = -p.r * p.r * friction;
  Eigen::Matrix<double, 4, 2> E;
  E << 0, 0, -p.K / p.Rd, -p.K / p.Rd, p.K * p.r / p.Rd, 0, 0, p.K * p.r / p.Rd;
  const Vector4 n(1, 0, 0, 0);

  const Matrix4 M0 = mass_matrix(p, Angles(Vector6::Zero()));
  const auto solve = M0.llt();
  const Eigen::Matrix<double, 4, 2> MS = solve.solve(S), ME = solve.solve(E);
  const Matrix4 MV = solve.solve(V);
  const Vector4 Mn = solve.solve(n);

  LinearModel m;
  m.A.setZero();
  m.B.setZero();
  m.N.setZero();
  m.A(0, 1) = 1;
  m.A(2, 3) = 1;
  constexpr std::array<int, 4> row{1, 3, 4, 5};          // φ̈1, φ̈3, α̈D, α̈E in x_dot
  constexpr std::array<int, 4> velocity{1, 3, 4, 5};     // φ̇1, φ̇3, α̇D, α̇E in x
  for (int i = 0; i < 4; ++i) {
    m.A(row[i], 0) = MS(i, 0);
    m.A(row[i], 2) = MS(i, 1);
    for (int j = 0; j < 4; ++j) m.A(row[i], velocity[j]) = MV(i, j);
    m.B(row[i], 0) = ME(i, 0);
    m.B(row[i], 1) = ME(i, 1);
    m.N(row[i], 0) = Mn[i];
  }
  m.C = linearise(p).C;
  return m;
}

}  // namespace fuzzy::plant
