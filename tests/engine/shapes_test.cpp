#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/spec_list.hpp"

using Catch::Matchers::WithinAbs;

namespace {

double mu(std::string_view shape, std::vector<double> breakpoints, double x) {
  const auto& spec = fuzzy::shape_specs.at(*fuzzy::find_spec(fuzzy::shape_specs, shape));
  REQUIRE(spec.arity == breakpoints.size());
  REQUIRE(spec.ordered(breakpoints));
  return fuzzy::membership(spec.ramps(breakpoints), x);
}

constexpr double eps = 1e-9;  // "just either side" of a breakpoint
constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("each shape at and around its breakpoints", "[shapes]") {
  // Expected values are the shapes' definitions worked by hand.
  const auto [shape, x, expected] = GENERATE(table<std::string_view, double, double>({
      // triangle(-1, 0, 2): 0 at a and c, 1 at b, linear between
      {"triangle", -1 - eps, 0.0},
      {"triangle", -1.0, 0.0},
      {"triangle", -1 + eps, eps},
      {"triangle", -0.5, 0.5},
      {"triangle", -eps, 1 - eps},
      {"triangle", 0.0, 1.0},
      {"triangle", eps, 1 - eps / 2},
      {"triangle", 1.0, 0.5},
      {"triangle", 2 - eps, eps / 2},
      {"triangle", 2.0, 0.0},
      {"triangle", 2 + eps, 0.0},
      {"triangle", 1e300, 0.0},
      {"triangle", -1e300, 0.0},
  }));
  CHECK_THAT(mu(shape, {-1, 0, 2}, x), WithinAbs(expected, 1e-15));
}

TEST_CASE("trapezoid is flat on [b, c]", "[shapes]") {
  const auto [x, expected] = GENERATE(table<double, double>({
      {-2 - eps, 0.0}, {-2.0, 0.0}, {-1.5, 0.5}, {-1 - eps, 1 - eps}, {-1.0, 1.0}, {0.0, 1.0},
      {1.0, 1.0}, {1 + eps, 1 - eps / 3}, {2.5, 0.5}, {4.0, 0.0}, {4 + eps, 0.0},
  }));
  CHECK_THAT(mu("trapezoid", {-2, -1, 1, 4}, x), WithinAbs(expected, 1e-15));
}

TEST_CASE("a trapezoid with b == c is a triangle", "[shapes]") {
  for (const double x : {-1.5, -1.0, -0.25, 0.0, 0.3, 1.0, 2.0})
    CHECK(mu("trapezoid", {-1, 0, 0, 1}, x) == mu("triangle", {-1, 0, 1}, x));
}

TEST_CASE("shoulders saturate beyond their breakpoints", "[shapes]") {
  const auto [shape, x, expected] = GENERATE(table<std::string_view, double, double>({
      {"shoulder_left", -infinity, 1.0},
      {"shoulder_left", -1e6, 1.0},
      {"shoulder_left", -0.011 - eps, 1.0},
      {"shoulder_left", -0.011, 1.0},
      {"shoulder_left", -0.0055, 0.5},
      {"shoulder_left", -eps, eps / 0.011},
      {"shoulder_left", 0.0, 0.0},
      {"shoulder_left", eps, 0.0},
      {"shoulder_left", infinity, 0.0},
      {"shoulder_right", -infinity, 0.0},
      {"shoulder_right", -eps, 0.0},
      {"shoulder_right", 0.0, 0.0},
      {"shoulder_right", eps, eps / 0.011},
      {"shoulder_right", 0.0055, 0.5},
      {"shoulder_right", 0.011, 1.0},
      {"shoulder_right", 0.011 + eps, 1.0},
      {"shoulder_right", infinity, 1.0},
  }));
  CHECK_THAT(mu(shape, {shape == "shoulder_left" ? -0.011 : 0.0, shape == "shoulder_left" ? 0.0 : 0.011}, x),
             WithinAbs(expected, 1e-12));
}

TEST_CASE("memberships stay in [0, 1], exactly 1 at a peak", "[shapes]") {
  // (b - a) * (1 / (b - a)) can round above 1; the clamp keeps the peak at 1.
  for (const double limit : {0.011, 0.08, 0.9, 0.3, 0.1, 1.0 / 3}) {
    CHECK(mu("triangle", {-limit, 0, limit}, 0.0) == 1.0);
    CHECK(mu("shoulder_right", {0, limit}, limit) == 1.0);
    CHECK(mu("shoulder_left", {-limit, 0}, -limit) == 1.0);
  }
}

TEST_CASE("a NaN input belongs to no term and infinities saturate", "[shapes]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& spec : fuzzy::shape_specs) {
    std::vector<double> p;
    for (std::size_t i = 0; i < spec.arity; ++i) p.push_back(static_cast<double>(i));
    CHECK(fuzzy::membership(spec.ramps(p), nan) == 0.0);
    for (const double x : {infinity, -infinity}) {
      const double m = fuzzy::membership(spec.ramps(p), x);
      CHECK((m == 0.0 || m == 1.0));
    }
  }
}

TEST_CASE("ordering rules reject what the shapes cannot draw", "[shapes]") {
  const auto [shape, breakpoints, ok] = GENERATE(table<std::string_view, std::vector<double>, bool>({
      {"triangle", {0, 1, 2}, true},
      {"triangle", {0, 0, 1}, false},
      {"triangle", {0, 1, 1}, false},
      {"triangle", {2, 1, 0}, false},
      {"trapezoid", {0, 1, 1, 2}, true},
      {"trapezoid", {0, 0, 1, 2}, false},
      {"trapezoid", {0, 2, 1, 3}, false},
      {"shoulder_left", {0, 1}, true},
      {"shoulder_left", {1, 1}, false},
      {"shoulder_right", {1, 0}, false},
  }));
  CHECK(fuzzy::shape_specs.at(*fuzzy::find_spec(fuzzy::shape_specs, shape)).ordered(breakpoints) == ok);
}
