#pragma once
// The vehicle + user as it moves: the equations of motion derived from the
// thesis's own energies, T (18) and V (19), and dissipation R (4), with its
// modelling choices kept (no slip, flat floor, the vehicle body's centre of
// mass on the axle, rotational energies ½ Iy (pitch rate)² + ½ Iz ψ̇² with Iz
// constant, the motor term K i (r α − φ3) of (2), inductance neglected, M1 a
// generalised force on φ1) and the rolling constraint kept nonholonomic:
// Kane's method, so the contact forces never appear (docs/plant.md derives
// every term).
//
//   M(s) s̈ = f(s, ṡ, i, M1),   s = [φ1, φ3, αD, αE]
//
//   M = Σ_bodies m J_bᵀ J_b + M_rot,   f = Q(s, ṡ, i, M1) − Σ_bodies m J_bᵀ c_b(s, ṡ)
//
// with J_b the partial velocities of each centre of mass (in the frame that
// turns with the heading: forward, left, up), c_b the part of its
// acceleration that does not depend on s̈ (including the heading's turn,
// ψ̇ e3 × v), and Q the generalised active forces (gravity, hip spring and
// damper, motor friction and torques, M1). The wheel angles do not enter M or
// f, so the state stays the linear model's: x = [φ1, φ̇1, φ3, φ̇3, α̇D, α̇E].

#include <array>
#include <cmath>

#include "fuzzy/plant/model.hpp"

namespace fuzzy::plant {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// M(s) s̈ = rhs at one state.
struct EquationsOfMotion {
  Matrix4 M;
  Vector4 rhs;
};

/// With the armature currents given (0 and 0: both motors open-circuit).
[[nodiscard]] EquationsOfMotion equations_of_motion(const Parameters& p, const Vector6& x, double iD, double iE, double M1);

/// The currents with inductance neglected: i = (e − K (r α̇ − φ̇3)) / Rd for each motor.
[[nodiscard]] std::array<double, 2> motor_currents(const Parameters& p, const Vector6& x, double eD, double eE);

/// ẋ of the nonlinear plant driven by the armature voltages and the hip torque
/// M1 (physical, N·m: not scaled by q³ here).
[[nodiscard]] Vector6 state_derivative(const Parameters& p, const Vector6& x, double eD, double eE, double M1);

/// ẋ with the currents given instead of the voltages.
[[nodiscard]] Vector6 state_derivative_with_currents(const Parameters& p, const Vector6& x, double iD, double iE, double M1);

/// A z = b for a symmetric positive definite 3 × 3 A by Cholesky, A = L Lᵀ:
/// what A.llt().solve(b) gives, to the bit (tested). It is Eigen's
/// LLT::compute (unblocked below 32 × 32) and its two triangular solves
/// (completely unrolled below 9 unknowns, as dot products), one operation
/// each in their order, without their loops and the L1 norm kept for rcond(),
/// which took a fifth of a nonlinear run's time.
[[nodiscard]] inline Eigen::Vector3d solve_positive_definite(const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  const double l00 = std::sqrt(A(0, 0));
  const double l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
  const double l11 = std::sqrt(A(1, 1) - l10 * l10);
  const double l21 = (A(2, 1) - l20 * l10) / l11;
  const double l22 = std::sqrt(A(2, 2) - (l20 * l20 + l21 * l21));
  const double y0 = b[0] / l00;  // L y = b
  const double y1 = (b[1] - l10 * y0) / l11;
  const double y2 = (b[2] - (l20 * y0 + l21 * y1)) / l22;
  const double x2 = y2 / l22;  // Lᵀ x = y
  const double x1 = (y1 - l21 * x2) / l11;
  const double x0 = (y0 - (l10 * x1 + l20 * x2)) / l00;
  return {x0, x1, x2};
}

/// T + V (kinetic and potential energy, J), V = 0 upright at rest.
[[nodiscard]] double mechanical_energy(const Parameters& p, const Vector6& x);

/// The Jacobian of the nonlinear plant at upright rest, from the linear part
/// of each generalised force and M(0): ẋ ≈ A x + B u + N₁ M1 (N's first column;
/// C as the thesis's). This is the corrected linearisation (docs/plant.md).
[[nodiscard]] LinearModel linearise_at_rest(const Parameters& p);

}  // namespace fuzzy::plant
