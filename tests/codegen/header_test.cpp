// The generated headers against the interpreter and the in-process evaluator.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <limits>

#include "../points.hpp"
#include "../support.hpp"
#include "everything.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "mirrored.hpp"
#include "partial.hpp"
#include "segway.hpp"
#include "segway_float.hpp"
#include "thesis_like.hpp"

namespace {

constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// Runs `visit` on the probe grid, the random points, and points with a NaN input.
template <class F>
void for_each_segway_point(F&& visit) {
  test::for_each_probe_point(visit);
  for (const auto& x : test::random_points(20'000)) visit(x);
  for (std::size_t i = 0; i < 5; ++i) {
    std::vector<double> x{0.003, -0.01, 0.2, -0.3, 0.05};
    x[i] = quiet_nan;
    visit(x);
  }
}

}  // namespace

TEST_CASE("generated header == interpreter == evaluator, bit for bit, on the thesis's controller", "[codegen][segway]") {
  const auto model = test::segway_system();
  fuzzy::Evaluator evaluator(fuzzy::compile(model));
  test::Reference reference(model);
  const auto& trace = reference.trace();
  std::vector<double> in_process(2);
  std::size_t points = 0, mismatches = 0;
  for_each_segway_point([&](const std::vector<double>& x) {
    reference(x);
    evaluator.evaluate(x, in_process);
    const auto header = segway::evaluate(segway::Inputs{x[0], x[1], x[2], x[3], x[4]});
    const bool ok = same_bits(header.e_right, trace.outputs[0]) && same_bits(header.e_left, trace.outputs[1]) &&
                    same_bits(in_process[0], trace.outputs[0]) && same_bits(in_process[1], trace.outputs[1]);
    if (!ok && mismatches++ < 5)
      FAIL_CHECK(fmt::format("at ({}): interpreter ({}, {}), header ({}, {}), evaluator ({}, {})", fmt::join(x, ", "),
                             trace.outputs[0], trace.outputs[1], header.e_right, header.e_left, in_process[0], in_process[1]));
    ++points;
  });
  CHECK(mismatches == 0);
  CHECK(points >= 10'000);
}

TEST_CASE("the float header stays within 2e-5 V of the interpreter", "[codegen][segway]") {
  // Float memberships carry ~6e-8 relative error, which the 48 V span of the
  // singletons scales to a few microvolts: 5.0e-6 V was the largest seen.
  const auto model = test::segway_system();
  test::Reference reference(model);
  const auto& trace = reference.trace();
  double worst = 0.0;
  for_each_segway_point([&](const std::vector<double>& x) {
    reference(x);
    const auto f = segway_float::evaluate(segway_float::Inputs{static_cast<float>(x[0]), static_cast<float>(x[1]),
                                                               static_cast<float>(x[2]), static_cast<float>(x[3]),
                                                               static_cast<float>(x[4])});
    for (const auto& [ours, expected] : {std::pair{f.e_right, trace.outputs[0]}, std::pair{f.e_left, trace.outputs[1]}}) {
      if (std::isnan(expected)) {
        CHECK(std::isnan(ours));
        continue;
      }
      worst = std::max(worst, std::abs(static_cast<double>(ours) - expected));
    }
  });
  INFO("largest difference " << worst << " V");
  CHECK(worst <= 2e-5);
}

TEST_CASE("the batch forms equal the scalar evaluate", "[codegen][segway]") {
  const auto points = test::random_points(4096, 7);
  std::vector<segway::Inputs> states;
  for (const auto& x : points) states.push_back({x[0], x[1], x[2], x[3], x[4]});
  std::vector<segway::Outputs> aos(states.size());
  segway::evaluate(states.data(), aos.data(), states.size());

  std::vector<double> columns[5], right(states.size()), left(states.size());
  for (const auto& s : states)
    for (std::size_t i = 0; i < 5; ++i) columns[i].push_back((&s.phi3)[i]);
  segway::evaluate(segway::InputArrays{columns[0].data(), columns[1].data(), columns[2].data(), columns[3].data(), columns[4].data()},
                   segway::OutputArrays{right.data(), left.data()}, states.size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto one = segway::evaluate(states[k]);
    REQUIRE(same_bits(aos[k].e_right, one.e_right));
    REQUIRE(same_bits(aos[k].e_left, one.e_left));
    REQUIRE(same_bits(right[k], one.e_right));
    REQUIRE(same_bits(left[k], one.e_left));
  }
}

namespace {

/// Random inputs over each input's range (widened by half on each side).
std::vector<std::vector<double>> random_inputs(const fuzzy::System& model, std::size_t count) {
  std::mt19937_64 rng(99);
  std::vector<std::vector<double>> points(count);
  for (auto& x : points)
    for (const auto& input : model.inputs) {
      const auto range = fuzzy::fuzzc_extent(input);
      const double span = range.high - range.low;
      x.push_back(std::uniform_real_distribution<double>(range.low - span / 2, range.high + span / 2)(rng));
    }
  return points;
}

template <class Evaluate>
void check_model(const std::string& file, Evaluate&& header) {
  const auto source = fuzzy::dsl::read_source(test::repository_path("tests/dsl/cases/good/" + file));
  const auto model = test::system_from(source.text, file);
  fuzzy::Evaluator evaluator(fuzzy::compile(model));
  test::Reference reference(model);
  for (const auto& x : random_inputs(model, 5000)) {
    const auto expected = reference(x);
    const auto generated = header(x);
    const auto in_process = evaluator.evaluate(x);
    for (std::size_t o = 0; o < expected.size(); ++o) {
      INFO(file << " output " << o << " at (" << fmt::format("{}", fmt::join(x, ", ")) << ")");
      REQUIRE(same_bits(generated[o], expected[o]));
      REQUIRE(same_bits(in_process[o], expected[o]));
    }
  }
}

}  // namespace

TEST_CASE("generated headers equal the interpreter for every operator choice", "[codegen]") {
  SECTION("prod, sum, weighted_sum, a default, a two-output map with holes") {
    check_model("everything.fuzzy", [](const std::vector<double>& x) {
      const auto y = everything::evaluate(everything::Inputs{x[0], x[1], x[2]});
      return std::vector{y.fan, y.heater, y.vent};
    });
  }
  SECTION("a map with a when clause and a plain rule") {
    check_model("thesis_like.fuzzy", [](const std::vector<double>& x) {
      return std::vector{thesis_like::evaluate(thesis_like::Inputs{x[0], x[1], x[2]}).u};
    });
  }
  SECTION("mirrored outputs, one a lane of the other's evaluation, with holes in each, and a third beside them") {
    (void)&mirrored::detail::evaluate_mirrored;  // fuzzc found the mirror: this compiles only if so
    check_model("mirrored.fuzzy", [](const std::vector<double>& x) {
      const auto y = mirrored::evaluate(mirrored::Inputs{x[0], x[1], x[2], x[3]});
      return std::vector{y.u_right, y.u_left, y.brake};
    });
  }
  SECTION("uncovered combinations: no rule fires, NaN") {
    check_model("partial.fuzzy", [](const std::vector<double>& x) { return std::vector{partial::evaluate(partial::Inputs{x[0], x[1]}).y}; });
  }
}
