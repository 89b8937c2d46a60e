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

/// A z = b for a symmetric positive definite A by Cholesky, A = L Lᵀ: what
/// A.llt().solve(b) gives, to the bit (tested), several times faster.
[[nodiscard]] Eigen::Vector3d solve_positive_definite(const Eigen::Matrix3d& A, const Eigen::Vector3d& b);

/// T + V (kinetic and potential energy, J), V = 0 upright at rest.
[[nodiscard]] double mechanical_energy(const Parameters& p, const Vector6& x);

/// The Jacobian of the nonlinear plant at upright rest, from the linear part
/// of each generalised force and M(0): ẋ ≈ A x + B u + N₁ M1 (N's first column;
/// C as the thesis's). This is the corrected linearisation (docs/plant.md).
[[nodiscard]] LinearModel linearise_at_rest(const Parameters& p);

}  // namespace fuzzy::plant
