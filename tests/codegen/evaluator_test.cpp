// The in-process evaluator on models built for the purpose.

#include "fuzzy/engine/evaluator.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <random>
#include <string>

#include "../support.hpp"

TEST_CASE("the evaluator equals the interpreter for each operator triple", "[evaluator]") {
  const auto [conjunction, aggregation, defuzzifier] = GENERATE(table<std::string, std::string, std::string>({
      {"min", "max", "weighted_average"},
      {"min", "sum", "weighted_average"},
      {"prod", "max", "weighted_average"},
      {"prod", "sum", "weighted_sum"},
      {"min", "max", "weighted_sum"},
  }));
  const auto model = test::system_from(fmt::format(R"(system ops
input a {{ L = shoulder_left(0, 1)  M = triangle(0, 0.5, 1)  H = shoulder_right(0, 1) }}
input b {{ L = shoulder_left(-2, 2)  H = trapezoid(-1, 1, 2, 3) }}
input c {{ X = triangle(-1, 0, 1) }}
output y {{ N = -3  Z = 0  P = 5  default = 0.25 }}
output w {{ Q = 2 }}
conjunction {}
aggregation {}
defuzzifier {}
if a is H and b is H then y is P
if a is L then y is N
if b is L and c is X then y is N and w is Q
if a is M and b is H and c is X then y is Z
if a is M then y is P
)",
                                                  conjunction, aggregation, defuzzifier));
  fuzzy::Evaluator evaluator(fuzzy::compile(model));
  // The IR itself, run instruction by instruction, as lowered and after its passes.
  const fuzzy::SystemProgram lowered = fuzzy::lower(model), compiled = fuzzy::compile(model);
  fuzzy::ProgramState lowered_state = fuzzy::initial_state(lowered), compiled_state = fuzzy::initial_state(compiled);
  std::vector<double> slots;
  test::Reference reference(model);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int n = 0; n < 20'000; ++n) {
    const std::vector<double> x{u(rng), u(rng), n % 97 == 0 ? std::nan("") : u(rng)};
    const auto expected = reference(x);
    const auto got = evaluator.evaluate(x);
    fuzzy::evaluate(lowered, x, lowered_state, slots);
    fuzzy::evaluate(compiled, x, compiled_state, slots);
    for (std::size_t o = 0; o < 2; ++o) {
      INFO(conjunction << "/" << aggregation << "/" << defuzzifier << " output " << o << " at " << x[0] << ", " << x[1] << ", " << x[2]);
      REQUIRE(std::bit_cast<std::uint64_t>(got[o]) == std::bit_cast<std::uint64_t>(expected[o]));
      REQUIRE(std::bit_cast<std::uint64_t>(lowered_state.values[o]) == std::bit_cast<std::uint64_t>(expected[o]));
      REQUIRE(std::bit_cast<std::uint64_t>(compiled_state.values[o]) == std::bit_cast<std::uint64_t>(expected[o]));
    }
  }
}

TEST_CASE("the evaluator refuses a wrong number of inputs", "[evaluator]") {
  const auto model = test::system_from("system s\ninput a { X = triangle(0, 1, 2) }\noutput y { P = 1 }\nif a is X then y is P\n");
  fuzzy::Evaluator evaluator(fuzzy::compile(model));
  CHECK_THROWS_AS(evaluator.evaluate(std::vector{1.0, 2.0}), std::invalid_argument);
}

TEST_CASE("SystemEvaluator runs any system on its IR: the interpreter's outputs, bit for bit, the state carried", "[evaluator]") {
  const auto system = GENERATE(as<std::string>{}, "rules/segway.fuzzy", "tests/golden/approximation.fuzzy", "tests/golden/investment_portfolio.fuzzy",
                               "tests/conformance/engines/tsukamoto_not_monotonic.fll");
  const auto source = fuzzy::dsl::read_source(test::repository_path(system));
  const auto loaded = test::system_from(source.text, source.name);
  fuzzy::SystemEvaluator evaluator(loaded);
  REQUIRE(evaluator.input_count() == loaded.inputs.size());
  REQUIRE(evaluator.output_count() == loaded.outputs.size());
  test::Reference reference(loaded);
  std::mt19937_64 rng(11);
  std::vector<double> x(loaded.inputs.size()), y(loaded.outputs.size());
  for (int n = 0; n < 2'000; ++n) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& in = loaded.inputs[i];
      const double low = std::isfinite(in.low) ? in.low : -1, high = std::isfinite(in.high) ? in.high : 1;
      x[i] = std::uniform_real_distribution<double>(low - (high - low) / 4, high + (high - low) / 4)(rng);
    }
    evaluator.evaluate(x, y);
    const auto& expected = reference(x);
    for (std::size_t o = 0; o < y.size(); ++o) {
      INFO(system << " output " << o << " at evaluation " << n);
      REQUIRE(std::bit_cast<std::uint64_t>(y[o]) == std::bit_cast<std::uint64_t>(expected[o]));
    }
  }
}

TEST_CASE("SystemEvaluator says whether a system keeps state between evaluations", "[evaluator]") {
  const auto stateless = test::system_from("system s\ninput a { X = triangle(0, 1, 2) }\noutput y { P = 1 }\nif a is X then y is P\n");
  CHECK_FALSE(fuzzy::SystemEvaluator(stateless).stateful());
  const auto locked = test::system_from(
      "system s\nsemantics fuzzylite\ninput a range 0 .. 2 { X = triangle(0, 1, 2) }\n"
      "output y range 0 .. 1 lock_previous { P = 1\n  defuzzifier weighted_average takagi_sugeno\n}\nconjunction minimum\nactivation general\n"
      "if a is X then y is P\n");
  fuzzy::SystemEvaluator evaluator(locked);
  CHECK(evaluator.stateful());
  std::vector<double> y(1);
  evaluator.evaluate(std::vector{1.0}, y);
  CHECK(y[0] == 1.0);
  evaluator.evaluate(std::vector{5.0}, y);  // no rule fires: the last value is kept
  CHECK(y[0] == 1.0);
}
