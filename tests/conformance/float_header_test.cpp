// The float headers (`fuzzc compile --scalar float`, C++ and C99) of fuzzylite's 18 shipped
// examples against fuzzc's interpreter in double: on each example's .fld grid
// and on points drawn inside its inputs' ranges, every output within the bound
// stated for it (README, "In float") of the double output, and NaN exactly
// where that is NaN.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "examples.hpp"
#include "fld_grid.hpp"
#include "fuzzy/engine/inference.hpp"
#include "header_cases.hpp"

namespace {

/// Points drawn uniformly inside every input's range.
std::vector<std::vector<double>> inside(const fuzzy::System& system, std::size_t count, std::mt19937& rng) {
  std::vector<std::vector<double>> points(count, std::vector<double>(system.inputs.size()));
  for (auto& x : points)
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::uniform_real_distribution<double>(system.inputs[i].low, system.inputs[i].high)(rng);
  return points;
}

/// The bound on |float - double| / (high - low). Float's own rounding (2^-24 relative) of the
/// inputs, terms and sums stays within 1e-5 of the range on every example (4.4e-6 the most);
/// Tsukamoto inverts a Sigmoid through log(1 / w - 1) and an S or Z shape through
/// sqrt(1 - w)-like terms, which lose float's digits as w nears 1 (1.2e-3 the most).
double bound(const fuzzy::SystemOutput& out) {
  if (out.defuzzifier.family == fuzzy::Defuzzifier::Family::weighted)
    for (const auto& t : out.terms)
      if (const auto k = fuzzy::term_specs()[t.spec].keyword; k == "Sigmoid" || k == "SShape" || k == "ZShape") return 2e-3;
  return 1e-5;
}

}  // namespace

TEST_CASE("the float header of each of fuzzylite's examples stays within its stated bound of the interpreter in double",
          "[conformance][header][float]") {
  if (FUZZC_FLOAT_HEADERS == 0) return;  // not built under the sanitizers
  std::mt19937 rng(11);
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    for (const std::string language : {"", "c/"})  // the C++ header, and the C99 header (--lang c)
    SECTION(language + name) {
      const fuzzy::System system = conformance::read_system(fll);
      const auto found = conformance::header_runners().find(language + "float/" + name);
      REQUIRE(found != conformance::header_runners().end());
      const std::unique_ptr<conformance::HeaderRunner> header = found->second();
      auto points = conformance::fld_grid(system);
      const auto drawn = inside(system, 2000, rng);
      points.insert(points.end(), drawn.begin(), drawn.end());
      fuzzy::SystemState state = fuzzy::initial_state(system);
      std::vector<double> y(system.outputs.size());
      std::vector<double> worst(system.outputs.size(), 0.0);
      std::size_t nan_differs = 0;
      for (const auto& x : points) {
        const auto expected = fuzzy::evaluate(system, x, state);
        header->evaluate(x.data(), y.data());
        for (std::size_t o = 0; o < y.size(); ++o) {
          if (std::isnan(expected[o]) || std::isnan(y[o])) {
            nan_differs += std::isnan(expected[o]) != std::isnan(y[o]);
            continue;
          }
          const double range = system.outputs[o].high - system.outputs[o].low;
          worst[o] = std::max(worst[o], std::abs(y[o] - expected[o]) / range);
        }
      }
      for (std::size_t o = 0; o < y.size(); ++o) {
        INFO(fmt::format("{}: largest |float - double| / range {:.3g} over {} points", system.outputs[o].name, worst[o], points.size()));
        CHECK(worst[o] <= bound(system.outputs[o]));
      }
      CHECK(nan_differs == 0);
    }
  }
}
