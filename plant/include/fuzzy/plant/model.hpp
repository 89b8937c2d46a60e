#pragma once
// The thesis's linearised vehicle + user (Kiyohara 2011, Section 5, Anexo A;
// digest §1-3). State x = [phi1, phi1_dot, phi3, phi3_dot, alphaD_dot, alphaE_dot]:
// trunk angle relative to the legs, frame inclination from vertical, right and
// left wheel speeds. Inputs u = [eD, eE] (armature voltages, V); user inputs
// w = [M1, h, f] (hip torque N·m, turn and forward commands rad/s).
//
//   x_dot = A x + B u + N w,   y = C x
//
// C reads phi3 (accelerometers), phi3_dot (gyro) and the two wheels relative to
// the frame (encoders): y3 = alphaD_dot - phi3_dot, y4 = alphaE_dot - phi3_dot.

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace fuzzy::plant {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix62 = Eigen::Matrix<double, 6, 2>;
using Matrix63 = Eigen::Matrix<double, 6, 3>;
using Matrix26 = Eigen::Matrix<double, 2, 6>;
using Matrix46 = Eigen::Matrix<double, 4, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// Table 1 of the thesis with the user scale q of Section 6.3 (Table 21):
/// lengths x q, masses x q^2, Kt, b1 (and M1) x q^3, inertias x q^4; the
/// vehicle does not scale. SI units.
struct Parameters {
  double q = 1.0;
  double m1, Lcm1, L1, Iy1, Iz1, Kt, b1;  // link 1: trunk, head, arms
  double m2, L2, Lcm2, Iy2, Iz2;           // link 2: legs, rigid with the frame
  double m3 = 40, md = 2, B = 0.59, D = 0.6, Iyd = 0.16, Izd = 0.08, Iy3 = 3.33, Iz3 = 0.84;
  double Im = 0.0013, r = 20, Rd = 0.16, K = 0.0424;
  double bd = 0.00035;  ///< motor viscous friction: Anexo A's value; Anexo B (the fuzzy runs) used 0.0035
  double g = 9.8;
};

/// Anexo A's friction, which reproduces every number of Section 6.1.
inline constexpr double bd_anexo_a = 0.00035;
/// Anexo B's friction, with which the thesis ran its fuzzy controller.
inline constexpr double bd_anexo_b = 0.0035;

/// The thesis's parameters for a user of scale q.
[[nodiscard]] Parameters thesis_parameters(double q = 1.0, double bd = bd_anexo_a);

struct LinearModel {
  Matrix6 A;
  Matrix62 B;
  Matrix63 N;  ///< column 1: M1; columns 2-3 (h, f) are zero here: they depend on the loop's gain (with_commands)
  Matrix46 C;
};

/// A, B, the M1 column of N and C from Anexo A's expressions (digest §3).
[[nodiscard]] LinearModel linearise(const Parameters& p);

/// S of Eq. 42: the commands enter as offsets on the wheel-speed states,
/// alphaD_dot - f - h and alphaE_dot - f + h.
[[nodiscard]] Matrix62 command_offsets();

/// N with its h and f columns for the state feedback u = K x + K S [h; f] of
/// Anexo A: [N_h N_f] = B K S (Eq. 42).
[[nodiscard]] Matrix63 with_commands(const LinearModel& m, const Matrix26& K);

[[nodiscard]] std::vector<std::complex<double>> eigenvalues(const Matrix6& A);
/// Rank of [B, AB, ..., A^5 B], by SVD with a relative tolerance.
[[nodiscard]] int controllability_rank(const Matrix6& A, const Matrix62& B);
/// Rank of [C; CA; ...; CA^5].
[[nodiscard]] int observability_rank(const Matrix6& A, const Matrix46& C);

}  // namespace fuzzy::plant
