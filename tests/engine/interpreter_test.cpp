#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "../support.hpp"

using Catch::Matchers::WithinAbs;

namespace {

constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

// Two inputs with complementary shoulders on [0, 1]; three rules.
std::string two_input_model(std::string_view operators, std::string_view default_line = "") {
  return fmt::format(R"(system demo
input a {{ L = shoulder_left(0, 1)  H = shoulder_right(0, 1) }}
input b {{ L = shoulder_left(0, 1)  H = shoulder_right(0, 1) }}
output y {{ NEG = -1  POS = 3 {} }}
{}
if a is H and b is H then y is POS
if a is L then y is NEG
if b is L then y is NEG
)",
                     default_line, operators);
}

}  // namespace

TEST_CASE("each operator combination, worked by hand", "[interpreter]") {
  // At a = 0.8, b = 0.4: a is H 0.8, a is L 0.2, b is H 0.4, b is L 0.6.
  // min: strengths 0.4, 0.2, 0.6; prod: 0.32, 0.2, 0.6.
  // max: POS = s1, NEG = 0.6; sum: NEG = 0.8.
  const auto [operators, expected] = GENERATE(table<std::string, double>({
      {"", (-0.6 + 3 * 0.4) / (0.6 + 0.4)},  // the defaults: min, max, weighted_average
      {"conjunction prod", (-0.6 + 3 * 0.32) / (0.6 + 0.32)},
      {"aggregation sum", (-0.8 + 3 * 0.4) / (0.8 + 0.4)},
      {"defuzzifier weighted_sum", -0.6 + 3 * 0.4},
      {"conjunction prod\naggregation sum\ndefuzzifier weighted_sum", -0.8 + 3 * 0.32},
      {"conjunction prod\naggregation sum", (-0.8 + 3 * 0.32) / (0.8 + 0.32)},
  }));
  INFO(operators);
  const auto model = test::system_from(two_input_model(operators));
  const auto y = test::Reference(model)(std::vector{0.8, 0.4});
  CHECK_THAT(y.at(0), WithinAbs(expected, 1e-15));
}

TEST_CASE("the trace holds every intermediate value", "[interpreter]") {
  test::Reference reference(test::system_from(two_input_model("")));
  reference(std::vector{0.8, 0.4});
  const auto& trace = reference.trace();
  REQUIRE(trace.degrees.at(0).size() == 3);
  CHECK_THAT(trace.degrees[0][0], WithinAbs(0.4, 1e-15));  // min(a is H 0.8, b is H 0.4)
  CHECK_THAT(trace.degrees[0][1], WithinAbs(0.2, 1e-15));  // a is L
  CHECK_THAT(trace.degrees[0][2], WithinAbs(0.6, 1e-15));  // b is L
  const auto& y = reference.system().outputs[0];
  CHECK_THAT(fuzzy::term_activation(y, trace.activated[0], 0, {}), WithinAbs(0.6, 1e-15));  // NEG
  CHECK_THAT(fuzzy::term_activation(y, trace.activated[0], 1, {}), WithinAbs(0.4, 1e-15));  // POS
}

TEST_CASE("when no rule fires the output takes its default, NaN if none", "[interpreter]") {
  // a = b = 1: only rule 1 can fire; make a = -1 instead so a is H = 0 and b is L = 0 at b = 1.
  const std::vector inputs{-1.0, 1.0};
  SECTION("no default: NaN") {
    const auto model = test::system_from("system s\ninput a { H = shoulder_right(0, 1) }\ninput b { H = shoulder_right(0, 1) }\n"
                                        "output y { POS = 3 }\nif a is H and b is H then y is POS\n");
    CHECK(std::isnan(test::Reference(model)(inputs).at(0)));
  }
  SECTION("a default") {
    const auto model = test::system_from("system s\ninput a { H = shoulder_right(0, 1) }\ninput b { H = shoulder_right(0, 1) }\n"
                                        "output y { POS = 3 default = 7.5 }\nif a is H and b is H then y is POS\n");
    CHECK(test::Reference(model)(inputs).at(0) == 7.5);
  }
}

TEST_CASE("a NaN input fires none of the rules that test it", "[interpreter]") {
  const auto model = test::system_from(two_input_model("", "default = 100"));
  SECTION("the other input's rules still fire") {
    // Only 'b is L' (0.6) can fire: y = NEG.
    CHECK_THAT(test::Reference(model)(std::vector{quiet_nan, 0.4}).at(0), WithinAbs(-1.0, 1e-15));
  }
  SECTION("nothing fires: the default") { CHECK(test::Reference(model)(std::vector{quiet_nan, quiet_nan}).at(0) == 100.0); }
}

TEST_CASE("infinite inputs saturate the shoulders", "[interpreter]") {
  const auto model = test::system_from(two_input_model(""));
  CHECK(test::Reference(model)(std::vector{infinity, infinity}).at(0) == 3.0);
  CHECK(test::Reference(model)(std::vector{-infinity, infinity}).at(0) == -1.0);
  CHECK(test::Reference(model)(std::vector{1e300, 1e300}) == test::Reference(model)(std::vector{infinity, infinity}));
}

TEST_CASE("the thesis's weighted average counts Z in the denominator", "[interpreter][segway]") {
  // phi3 = L/2: phi3 is Z 0.5 and P 0.5; all else 0, so Z. Table 6, row Z: phi3 Z -> Z, phi3 P -> PS.
  // (0.5 * 0 + 0.5 * 12) / (0.5 + 0.5) = 6; without Z in the denominator it would be 12.
  const auto model = test::segway_system();
  const auto y = test::Reference(model)(std::vector{0.0055, 0.0, 0.0, 0.0, 0.0});
  CHECK_THAT(y.at(0), WithinAbs(6.0, 1e-12));
  CHECK_THAT(y.at(1), WithinAbs(6.0, 1e-12));
}

TEST_CASE("a wrong number of inputs is refused", "[interpreter]") {
  const auto model = test::system_from(two_input_model(""));
  CHECK_THROWS_AS(test::Reference(model)(std::vector{1.0}), std::invalid_argument);
}
