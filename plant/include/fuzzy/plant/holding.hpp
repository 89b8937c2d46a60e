#pragma once
// How much constant hip torque a controller holds on the vehicle as it moves.
//
// A run starts upright at rest, M1 constant from t = 0 and h = f = 0, on the
// nonlinear loop of nonlinear_loop.hpp; it holds when the user has not fallen
// and no state has passed ±divergence_bound after `seconds`. Long runs matter:
// above its limit the thesis's controller has no equilibrium, the wheels keep
// accelerating and the user goes down minutes later, which a 24 s run misses.
// A run whose state moves by less than `equilibrium_drift` over a second has
// reached its equilibrium and, with a noiseless plant, stays there: it stops
// early and counts as held.

#include <functional>
#include <vector>

#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/nonlinear_loop.hpp"

namespace fuzzy::plant {

struct HoldingTest {
  double seconds = 300.0;    ///< how long a torque must be held
  double upper = 40.0;       ///< N·m: the largest torque tried
  double step = 0.25;        ///< N·m: the ladder of torques every one of which must hold
  double tolerance = 0.01;   ///< N·m: how closely the limit is found above the ladder's last rung
  int rungs_at_once = 8;     ///< rungs of each user's ladder run together in one batch
  Conditions conditions;     ///< the plant's limits; noise and encoders are not allowed here
};

/// Largest change (rad, rad/s) over one second of a run at its equilibrium.
inline constexpr double equilibrium_drift = 1e-9;

/// One run of a holding test: a user and the torque they lean with.
struct HoldingRun {
  const Parameters* user = nullptr;
  double M1 = 0.0;
};

/// Whether each run holds, all advanced together: one call of `controller` a
/// sample for every run still going (the batch form; its inputs in
/// WheelInputs order, h = f = 0). Each verdict equals run_nonlinear on
/// constant_torque(M1, seconds) with the same controller. Throws
/// std::invalid_argument for noisy or quantised conditions.
[[nodiscard]] std::vector<char> holds(const std::vector<HoldingRun>& runs, const BatchFuzzyController& controller, const HoldingTest& test);

/// Runs a batch of holding runs and returns their verdicts (holds(), or the
/// same spread over threads).
using HoldingRunner = std::function<std::vector<char>(const std::vector<HoldingRun>&)>;

/// For each user, the largest constant torque held with every smaller one, in
/// [0, test.upper]: the ladder step, 2 step, ... climbed (test.rungs_at_once
/// rungs a round, all users' rungs in one batch) up to the first rung not
/// held, then bisection between it and the rung below, to test.tolerance.
/// Near its limit a controller may hold a torque and drop a smaller one (the
/// step's transient decides), so a bisection from above alone can land on an
/// island; the ladder keeps the answer to what holds all the way up, to
/// within one step.
/// With `smallest_only`, a user stops climbing at a rung that failed for
/// another: that user's value is then a lower bound, above the smallest limit
/// (all an objective of the smallest limit needs, for less work).
[[nodiscard]] std::vector<double> held_torques(const std::vector<Parameters>& users, const HoldingTest& test, const HoldingRunner& run,
                                               bool smallest_only = false);

}  // namespace fuzzy::plant
