// What a fuzzylite system means, point by point: each case is one of
// fuzzylite 6's rules (../shared/spec/fuzzylite6-semantics.md, checked there
// against the library; the conformance suite checks everything against it
// again, live), with the value worked out by hand from fuzzylite's formulas.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

fuzzy::System system_from(const std::string& fll) {
  const fuzzy::dsl::Source source{"test.fll", fll};
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::read_fll(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());
  return std::move(*system);
}

/// One input x on [0, 2] with `term`, one Takagi–Sugeno output y whose value
/// is the rule's degree, or -1 (its default) when the rule does not fire.
std::string one_rule(const std::string& term, const std::string& hedges = "") {
  return "Engine: t\nInputVariable: x\n  range: 0 2\n  term: A " + term +
         "\nOutputVariable: y\n  range: 0 1\n  default: -1\n  defuzzifier: WeightedSum TakagiSugeno\n  term: one Constant 1\n"
         "RuleBlock:\n  activation: General\n  rule: if x is " + hedges + "A then y is one\n";
}

double run(const fuzzy::System& system, std::vector<double> x) {
  fuzzy::SystemState state = fuzzy::initial_state(system);
  return fuzzy::evaluate(system, x, state).front();
}

}  // namespace

TEST_CASE("every comparison goes through fuzzylite's tolerance of 1e-6", "[inference][tolerance]") {
  const auto [term, x, expected] = GENERATE(table<std::string, double, double>({
      {"Triangle 0 1 2", 1 - 5e-7, 1.0},    // within the tolerance of the peak: the peak
      {"Triangle 0 1 2", 1 - 2e-6, 1 - 2e-6},
      {"Ramp 0 1", 0.5, 0.5},
      {"Rectangle 0.5 1", 0.5 - 5e-7, 1.0},  // the edges widen by the tolerance
      {"Rectangle 0.5 1", 0.5 - 2e-6, -1.0},  // 0: the rule does not fire
  }));
  const double y = run(system_from(one_rule(term)), {x});
  CHECK_THAT(y, Catch::Matchers::WithinAbs(expected, 1e-15));
}

TEST_CASE("a rule fires only when its degree exceeds the tolerance", "[inference][tolerance]") {
  // Ramp 0 1 at 1.5e-6 is 1.5e-6 > 1e-6: fires; at 5e-7 the ramp is 0 (within the tolerance of its start).
  const auto system = system_from(one_rule("Ramp 0 1"));
  CHECK_THAT(run(system, {1.5e-6}), Catch::Matchers::WithinRel(1.5e-6, 1e-12));
  CHECK(run(system, {5e-7}) == -1.0);  // nothing fired: the default
}

TEST_CASE("hedges apply from the last written to the first", "[inference][hedges]") {
  // Triangle 0 1 2 at 0.5 is 0.5.
  const auto [hedges, expected] = GENERATE(table<std::string, double>({
      {"very ", 0.25},
      {"not very ", 0.75},       // 1 - 0.5²
      {"very not ", 0.25},       // (1 - 0.5)²
      {"somewhat ", std::sqrt(0.5)},
      {"extremely ", 0.5},       // 2 · 0.5² at μ ≤ 0.5
      {"seldom ", 0.5},          // √(0.5 / 2)
      {"very very ", 0.0625},
  }));
  CHECK_THAT(run(system_from(one_rule("Triangle 0 1 2", hedges)), {0.5}), Catch::Matchers::WithinAbs(expected, 1e-15));
}

TEST_CASE("Takagi–Sugeno averages over the fired conclusions, not over terms", "[inference][weighted]") {
  // At x = 1 all three rules fire with degree 1: lo twice, hi once. Over fired
  // conclusions (1 + 1 + 3) / 3; a per-term average would give (1 + 3) / 2.
  const auto system = system_from(
      "Engine: t\nInputVariable: x\n  range: 0 2\n  term: A Triangle 0 1 2\n  term: B Triangle 0 1 2\n"
      "OutputVariable: y\n  range: 0 4\n  aggregation: Maximum\n  defuzzifier: WeightedAverage TakagiSugeno\n"
      "  term: lo Constant 1\n  term: hi Constant 3\n"
      "RuleBlock:\n  rule: if x is A then y is lo\n  rule: if x is B then y is lo\n  rule: if x is A then y is hi\n");
  CHECK_THAT(run(system, {1.0}), Catch::Matchers::WithinAbs(5.0 / 3.0, 1e-15));
}

TEST_CASE("lock-previous keeps the last finite value through rows where nothing fires; a fired NaN stays NaN", "[inference][state]") {
  const auto system = system_from(
      "Engine: t\nInputVariable: x\n  range: 0 10\n  term: near1 Triangle 0 1 2\n"
      "OutputVariable: y\n  range: -1 1\n  defuzzifier: WeightedAverage TakagiSugeno\n  lock-previous: true\n  term: c Constant 0.84\n"
      "OutputVariable: f\n  range: -1 1\n  defuzzifier: WeightedAverage TakagiSugeno\n  term: ratio Function sin(x)/x\n"
      "RuleBlock:\n  rule: if x is near1 then y is c\n  rule: if x is any then f is ratio\n");
  fuzzy::SystemState state = fuzzy::initial_state(system);
  const auto first = fuzzy::evaluate(system, std::vector{1.0}, state);
  CHECK_THAT(first[0], Catch::Matchers::WithinAbs(0.84, 1e-15));
  const auto second = fuzzy::evaluate(system, std::vector{5.0}, state);  // near1 is 0 at 5
  CHECK_THAT(second[0], Catch::Matchers::WithinAbs(0.84, 1e-15));
  // In a Function term x is the activation degree (1 for `any`), not the input.
  CHECK_THAT(second[1], Catch::Matchers::WithinAbs(std::sin(1.0) / 1.0, 1e-15));
  const auto fresh = fuzzy::evaluate(system, std::vector{5.0}, *std::make_unique<fuzzy::SystemState>(fuzzy::initial_state(system)));
  CHECK(std::isnan(fresh[0]));  // a fresh state has no last value: the default
}

TEST_CASE("a consequent hedge changes the degree for the conclusions after it too", "[inference][hedges]") {
  const auto system = system_from(
      "Engine: t\nInputVariable: x\n  range: 0 2\n  term: A Triangle 0 1 2\n"
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedSum TakagiSugeno\n  term: one Constant 1\n"
      "OutputVariable: z\n  range: 0 1\n  defuzzifier: WeightedSum TakagiSugeno\n  term: one Constant 1\n"
      "RuleBlock:\n  rule: if x is A then y is very one and z is one\n");
  fuzzy::SystemState state = fuzzy::initial_state(system);
  const auto out = fuzzy::evaluate(system, std::vector{0.5}, state);
  CHECK_THAT(out[0], Catch::Matchers::WithinAbs(0.25, 1e-15));
  CHECK_THAT(out[1], Catch::Matchers::WithinAbs(0.25, 1e-15));  // not 0.5: the hedge carried over
}

TEST_CASE("and binds more tightly than or", "[inference][rules]") {
  // A = 1, B = 0, C = 0 at x = 1 (B and C are elsewhere): A or (B and C) = 1, (A or B) and C = 0.
  const auto system = system_from(
      "Engine: t\nInputVariable: x\n  range: 0 10\n  term: A Triangle 0 1 2\n  term: B Triangle 4 5 6\n  term: C Triangle 7 8 9\n"
      "OutputVariable: y\n  range: 0 1\n  default: 0\n  defuzzifier: WeightedSum TakagiSugeno\n  term: one Constant 1\n"
      "RuleBlock:\n  conjunction: Minimum\n  disjunction: Maximum\n  rule: if x is A or x is B and x is C then y is one\n");
  CHECK_THAT(run(system, {1.0}), Catch::Matchers::WithinAbs(1.0, 1e-15));
}

TEST_CASE("a piecewise-linear term's polyline is its membership: at every point, between them and beyond", "[inference][polyline]") {
  // term, then x values where fuzzylite's membership and the polyline must agree
  // (the breakpoints, between them, a step's own x, beyond both ends).
  const std::vector<std::pair<std::string, std::vector<double>>> cases{
      {"Triangle 0.2 0.8 1.4", {0, 0.2, 0.5, 0.8, 1.1, 1.4, 2}},
      {"Triangle 0.5 0.5 1.5", {0.4, 0.5, 0.6, 1.5, 1.6}},  // a vertical left edge: 1 at 0.5 itself
      {"Triangle -inf 0.5 1.5", {0, 0.5, 1, 2}},
      {"Trapezoid 0.2 0.6 1.0 1.8 0.5", {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.4, 1.8, 2}},
      {"Trapezoid 0.2 0.6 1.0 inf", {0, 0.4, 1.2, 2}},
      {"Rectangle 0.5 1.5", {0.4, 0.5, 1, 1.5, 1.6}},
      {"Ramp 0.5 1.5", {0, 0.5, 1, 1.5, 2}},
      {"Ramp 1.5 0.5", {0, 0.5, 1, 1.5, 2}},
      {"Binary 1 inf", {0.5, 1, 1.5}},
      {"Binary 1 -inf", {0.5, 1, 1.5}},
      {"Discrete 0.2 0.1 0.6 0.9 1.0 0.9 1.6 0.3", {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.3, 1.6, 2}},
      {"Constant 0.25", {0, 1, 2}},
  };
  for (const auto& [term, xs] : cases) {
    SECTION(term) {
      const fuzzy::System system = system_from(one_rule(term));
      const fuzzy::Term& t = system.inputs[0].terms[0];
      const fuzzy::Polyline line = fuzzy::term_specs()[t.spec].polyline(t);
      REQUIRE_FALSE(line.empty());
      const fuzzy::TermContext context{system.tolerance, {}, {}};
      for (const double x : xs) {
        double expected = -1;  // the polyline at x: linear between points, a step's x the larger y
        if (x < line.front().first) expected = line.front().second;
        if (x > line.back().first) expected = line.back().second;
        for (std::size_t k = 0; k < line.size(); ++k) {
          if (line[k].first == x) expected = std::max(expected, line[k].second);
          if (k + 1 < line.size() && line[k].first < x && x < line[k + 1].first)
            expected = line[k].second + (line[k + 1].second - line[k].second) * (x - line[k].first) / (line[k + 1].first - line[k].first);
        }
        INFO("x = " << x);
        CHECK(t.membership(x, context) == Approx(expected).margin(1e-12));
      }
    }
  }
}

TEST_CASE("a curved term has no polyline, and a Discrete term out of order an empty one", "[inference][polyline]") {
  CHECK(fuzzy::term_specs()[system_from(one_rule("Gaussian 1 0.2")).inputs[0].terms[0].spec].polyline == nullptr);
  fuzzy::Term unsorted = system_from(one_rule("Discrete 0.5 1.0 1.0 0.5")).inputs[0].terms[0];
  unsorted.parameters = {1.0, 0.5, 0.5, 1.0};  // the reader refuses such a term; one made in code may hold it
  CHECK(fuzzy::term_specs()[unsorted.spec].polyline(unsorted).empty());
}
