// rules/segway_tuned.fuzzy (fuzzc tune) on the vehicle as it moves, checked
// through the generated header and the plain loop (not the tuner's evaluator
// or its early stops): what the tuning claims, and what it must not lose.

#include <catch2/catch.hpp>

#include <utility>

#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/holding.hpp"
#include "segway.hpp"
#include "segway_tuned.hpp"

using namespace fuzzy::plant;

namespace {

Conditions at_24_volts() {
  Conditions c;
  c.voltage_limit = 24;
  return c;
}

template <class Inputs>
Trajectory run(double q, const Scenario& s) {
  Trajectory t;
  run_nonlinear(thesis_parameters(q, bd_anexo_b), s, [](const Vector6& x, double h, double f) { return generated_voltages<Inputs>(wheel_inputs(x, h, f)); },
                at_24_volts(), t);
  return t;
}

/// The trunk's largest angle from vertical (|phi1 + phi3|) and against the frame (|phi1|).
std::pair<double, double> peak_leans(const Trajectory& t) {
  double vertical = 0, frame = 0;
  for (const auto& x : t.x) {
    vertical = std::max(vertical, std::abs(x[0] + x[2]));
    frame = std::max(frame, std::abs(x[0]));
  }
  return {vertical, frame};
}

}  // namespace

TEST_CASE("the tuned controller holds the thesis's 7.2 N·m for 300 s at every q, and every smaller torque", "[tuned]") {
  const double q = GENERATE(0.8, 1.0, 1.2);
  CAPTURE(q);
  const Scenario leaning = constant_torque(7.2, 300);
  const Trajectory t = run<segway_tuned::Inputs>(q, leaning);
  CHECK_FALSE(t.fell_at.has_value());
  CHECK_FALSE(t.diverged_at.has_value());
  CHECK(t.x.size() == leaning.samples());
  // Every rung of 0.25 N·m up to it, through the header's batch form.
  const Parameters p = thesis_parameters(q, bd_anexo_b);
  std::vector<HoldingRun> rungs;
  for (int k = 1; k <= 29; ++k) rungs.push_back({&p, 0.25 * k});
  HoldingTest test;
  test.conditions = at_24_volts();
  const auto verdict = holds(rungs, generated_batch<segway_tuned::InputArrays, segway_tuned::OutputArrays>(), test);
  CHECK(std::count(verdict.begin(), verdict.end(), 1) == 29);
  // The thesis's numbers drop the user well below it.
  CHECK(run<segway::Inputs>(q, constant_torque(7.2, 300)).fell_at.has_value());
}

TEST_CASE("through the thesis scenario the tuned controller keeps every user standing, leaning no more", "[tuned]") {
  const double q = GENERATE(0.8, 1.0, 1.2);
  CAPTURE(q);
  const Trajectory tuned = run<segway_tuned::Inputs>(q, thesis_scenario(q)), thesis = run<segway::Inputs>(q, thesis_scenario(q));
  REQUIRE_FALSE(tuned.fell_at.has_value());
  REQUIRE(tuned.x.size() == thesis.x.size());
  CHECK(peak_leans(tuned).first <= peak_leans(thesis).first);
  CHECK(peak_leans(tuned).second <= peak_leans(thesis).second);
  double peak_voltage = 0;
  for (const auto& u : tuned.u) peak_voltage = std::max({peak_voltage, std::abs(u[0]), std::abs(u[1])});
  CHECK(peak_voltage <= 24);
}
