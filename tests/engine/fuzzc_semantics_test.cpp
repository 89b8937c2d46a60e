// fuzzc's semantics as a System (Semantics::fuzzc): the reference interpreter
// computes what the compiled IR (the in-process evaluator, which the generated
// headers equal) computes, bit for bit, on the thesis's controller and every
// catalogue file in fuzzc's own semantics, at every breakpoint, between them,
// beyond the ranges, and at NaN and ±inf.

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>

#include "../support.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/fuzzc_form.hpp"

namespace {

/// Each input's probe values: its breakpoints, the midpoints between them, values beyond, NaN and ±inf.
std::vector<std::vector<double>> probes(const fuzzy::System& model) {
  std::vector<std::vector<double>> out;
  for (const auto& input : model.inputs) {
    std::vector<double> v{std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY};
    std::vector<double> b;
    for (const auto& t : input.terms) b.insert(b.end(), t.parameters.begin(), t.parameters.end());
    std::sort(b.begin(), b.end());
    for (std::size_t k = 0; k < b.size(); ++k) {
      v.push_back(b[k]);
      v.push_back(std::nextafter(b[k], INFINITY));
      if (k + 1 < b.size()) v.push_back(b[k] + (b[k + 1] - b[k]) / 3), v.push_back(b[k] + (b[k + 1] - b[k]) * 0.7);
    }
    if (!b.empty()) v.push_back(b.front() - 1), v.push_back(b.back() + 1);
    out.push_back(std::move(v));
  }
  return out;
}

std::uint64_t bits(double x) { return std::isnan(x) ? 0x7ff8000000000000u : std::bit_cast<std::uint64_t>(x); }

void check_same(const fuzzy::System& model) {
  const fuzzy::System system = model;
  const auto values = probes(model);
  fuzzy::Evaluator evaluator(fuzzy::compile(model));
  std::mt19937_64 random(2011);
  fuzzy::SystemState state = fuzzy::initial_state(system);
  std::vector<double> x(model.inputs.size());
  for (int n = 0; n < 4000; ++n) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = values[i][random() % values[i].size()];
    const auto expected = evaluator.evaluate(x);
    const auto got = fuzzy::evaluate(system, x, state);
    for (std::size_t o = 0; o < expected.size(); ++o) {
      INFO(model.source << " output " << model.outputs[o].name << " at point " << n);
      REQUIRE(bits(got[o]) == bits(expected[o]));
    }
  }
}

}  // namespace

TEST_CASE("the thesis's controller as a System in fuzzc semantics equals the compiled IR", "[fuzzc-semantics][segway]") {
  check_same(test::segway_system());
}

TEST_CASE("every catalogue file in fuzzc semantics as a System equals the compiled IR", "[fuzzc-semantics]") {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(FUZZC_CASES_DIR) / "good"))
    if (entry.path().extension() == ".fuzzy") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 8);
  for (const auto& path : files) {
    const auto source = fuzzy::dsl::read_source(path);
    check_same(test::system_from(source.text, source.name));
  }
}

TEST_CASE("fuzzc semantics: the operators map onto the System's lists", "[fuzzc-semantics]") {
  const auto [operators, conjunction, aggregation, defuzzifier] = GENERATE(table<std::string, std::string, std::string, std::string>({
      {"", "Minimum", "Maximum", "WeightedAverage"},
      {"conjunction prod\naggregation sum\ndefuzzifier weighted_sum", "AlgebraicProduct", "", "WeightedSum"},
  }));
  const auto model = test::system_from("system s\ninput a { L = shoulder_left(0, 1)  H = shoulder_right(0, 1) }\noutput y { N = -1  P = 3 }\n" +
                                      operators + "\nif a is H then y is P\nif a is L then y is N\n");
  const fuzzy::System system = model;
  CHECK(system.semantics == fuzzy::Semantics::fuzzc);
  CHECK(system.tolerance.epsilon == 0.0);
  CHECK(fuzzy::tnorm_specs()[system.blocks.at(0).conjunction].keyword == conjunction);
  CHECK((system.outputs[0].aggregation == fuzzy::no_operator ? std::string() : std::string(fuzzy::snorm_specs()[system.outputs[0].aggregation].keyword)) ==
        aggregation);
  CHECK(fuzzy::weighted_defuzzifier_specs()[system.outputs[0].defuzzifier.spec].keyword == defuzzifier);
  CHECK(system.blocks[0].rules[0].text == "if a is H then y is P");
  CHECK(fuzzy::term_specs()[system.inputs[0].terms[0].spec].keyword == "Ramp");
  CHECK(system.inputs[0].terms[0].parameters == std::vector<double>{1, 0});  // shoulder_left(0, 1) falls: Ramp(1, 0)
}
