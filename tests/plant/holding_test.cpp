// How much constant hip torque a controller holds: the batched holding test
// against single runs of the nonlinear loop, and the search for the limit.

#include <catch2/catch.hpp>

#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/holding.hpp"
#include "segway.hpp"  // rules/segway.fuzzy, generated at build time

using Catch::Matchers::WithinAbs;
using namespace fuzzy::plant;

namespace {

const auto thesis_fuzzy = generated_voltages<segway::Inputs>;
const BatchFuzzyController batch = generated_batch<segway::InputArrays, segway::OutputArrays>();

HoldingTest saturated(double seconds) {
  HoldingTest test;
  test.seconds = seconds;
  test.conditions.voltage_limit = 24;
  return test;
}

/// The plain verdict: one run_nonlinear of the whole scenario, no early stop.
bool holds_alone(const Parameters& p, double M1, const HoldingTest& test) {
  Trajectory t;
  run_nonlinear(p, constant_torque(M1, test.seconds), [](const Vector6& x, double h, double f) { return thesis_fuzzy(wheel_inputs(x, h, f)); },
                test.conditions, t);
  return !t.fell_at && !t.diverged_at;
}

}  // namespace

TEST_CASE("the batched holding test gives each run's verdict of the nonlinear loop", "[holding]") {
  const auto test = saturated(300);
  const Parameters small = thesis_parameters(0.8, bd_anexo_b), large = thesis_parameters(1.2, bd_anexo_b);
  // Around both users' limits (0.84 and 2.85 N·m over 300 s), and far past them.
  const std::vector<HoldingRun> runs{{&small, 0.5}, {&small, 0.83}, {&small, 0.86}, {&large, 2.8}, {&large, 2.9}, {&large, 30}};
  const auto verdict = holds(runs, batch, test);
  REQUIRE(verdict.size() == runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    CAPTURE(r, runs[r].M1);
    CHECK(static_cast<bool>(verdict[r]) == holds_alone(*runs[r].user, runs[r].M1, test));
  }
  CHECK(std::count(verdict.begin(), verdict.end(), 1) == 3);  // the test can tell the two apart
}

TEST_CASE("a 24 s run misses what 300 s show: the thesis's controller holds a third as much", "[holding]") {
  const Parameters p = thesis_parameters(1.0, bd_anexo_b);
  const auto run_all = [](const HoldingTest& test) {
    return [test](const std::vector<HoldingRun>& runs) { return holds(runs, batch, test); };
  };
  const auto long_test = saturated(300), short_test = saturated(24);
  const double held_long = held_torques({p}, long_test, run_all(long_test))[0];
  const double held_short = held_torques({p}, short_test, run_all(short_test))[0];
  // The same limit as bisecting single full-length runs.
  const double bisected = largest_bounded_torque([&](double m) { return holds_alone(p, m, long_test); }, long_test.upper, long_test.tolerance);
  CHECK_THAT(held_long, WithinAbs(bisected, 2 * long_test.tolerance));
  CHECK_THAT(held_long, WithinAbs(1.65, 0.02));
  CHECK(held_short > 2 * held_long);
}

TEST_CASE("a noisy plant cannot be tested for holding", "[holding]") {
  HoldingTest test = saturated(1);
  test.conditions.noise[2] = 1e-3;
  const Parameters p = thesis_parameters();
  CHECK_THROWS_AS(holds({{&p, 1.0}}, batch, test), std::invalid_argument);
}

TEST_CASE("the ladder finds every user's limit, or only the weakest's when that is all that is asked", "[holding]") {
  auto test = saturated(60);
  test.step = 0.5;
  test.rungs_at_once = 2;
  const std::vector<Parameters> users{thesis_parameters(1.2, bd_anexo_b), thesis_parameters(0.8, bd_anexo_b)};
  const HoldingRunner run = [&](const std::vector<HoldingRun>& runs) { return holds(runs, batch, test); };
  const auto every = held_torques(users, test, run);
  const auto weakest = held_torques(users, test, run, true);
  REQUIRE(every[1] < every[0]);
  CHECK(weakest[1] == every[1]);
  CHECK(weakest[0] >= every[1]);
  CHECK(weakest[0] < every[0]);  // it stopped climbing
  for (std::size_t u = 0; u < users.size(); ++u) {
    CAPTURE(u);
    CHECK(holds_alone(users[u], every[u], test));
    CHECK_FALSE(holds_alone(users[u], every[u] + test.tolerance, test));
    for (double M1 = test.step; M1 < every[u]; M1 += test.step) CHECK(holds_alone(users[u], M1, test));
  }
}
