// The fixed-point headers (`fuzzc compile --lang c --scalar q15|q31`) of the 18 examples
// whose input terms are piecewise linear and of an engine written with every construct
// fixed point computes (engines/fixed_point_all.fll) and of Octave's Mamdani tipper under
// MATLAB's bisector, mom, som and lom (written by CMake from it, in defuzzified/), against fuzzc's interpreter in double on points
// drawn inside their input ranges: at the 99th percentile every output within 5e-3 of its
// range in Q15 and 1e-5 in Q31 (the targets docs/embedded.md states), and the structure of
// arrays form the same integers as one evaluation at a time. Prints each figure, the table
// docs/embedded.md quotes.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "examples.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/engine/inference.hpp"
#include "header_cases.hpp"

namespace {

fuzzy::System example(const std::string& name) {
  if (name.rfind("written/", 0) == 0) return conformance::read_system(std::filesystem::path(FUZZC_WRITTEN_ENGINES_DIR) / name.substr(8));
  const bool fis = name.rfind("fis/", 0) == 0, defuzzified = name.rfind("defuzzified/", 0) == 0;
  if (!fis && !defuzzified) return conformance::read_system(std::filesystem::path(FUZZYLITE_EXAMPLES_DIR) / name);
  const std::filesystem::path path = fis ? std::filesystem::path(FUZZC_OCTAVE_TOOLKIT_DIR) / name.substr(4)
                                         : std::filesystem::path(FUZZC_DEFUZZIFIED_DIR) / name.substr(12);
  const fuzzy::dsl::Source source{path.string(), conformance::text_of(path)};
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::read_fis(source, diagnostics);
  REQUIRE(system.has_value());
  return std::move(*system);
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const auto at = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at), values.end());
  return values[at];
}

}  // namespace

TEST_CASE("each fixed-point header stays within its target of the interpreter in double at the 99th percentile",
          "[conformance][header][c][fixed]") {
  if (FUZZC_FIXED_HEADERS == 0) return;  // not built under the sanitizers
  std::size_t found = 0;
  for (const auto& [key, make] : conformance::header_runners()) {
    const bool q15 = key.rfind("c/q15/", 0) == 0;
    if (!q15 && key.rfind("c/q31/", 0) != 0) continue;
    ++found;
    SECTION(key) {
      const fuzzy::System system = example(key.substr(6));
      const std::unique_ptr<conformance::HeaderRunner> header = make();
      std::mt19937 rng(20261225);
      const std::size_t count = 20000;
      std::vector<std::vector<double>> columns(system.inputs.size(), std::vector<double>(count));
      for (std::size_t k = 0; k < count; ++k)
        for (std::size_t i = 0; i < system.inputs.size(); ++i)
          columns[i][k] = std::uniform_real_distribution<double>(system.inputs[i].low, system.inputs[i].high)(rng);
      std::vector<std::vector<double>> errors(system.outputs.size());
      std::vector<std::vector<double>> streamed(system.outputs.size(), std::vector<double>(count));
      std::size_t nothing_fired = 0;
      fuzzy::SystemState state = fuzzy::initial_state(system);
      std::vector<double> x(system.inputs.size()), y(system.outputs.size());
      for (std::size_t k = 0; k < count; ++k) {
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = columns[i][k];
        const auto expected = fuzzy::evaluate(system, x, state);
        header->evaluate(x.data(), y.data());
        for (std::size_t o = 0; o < y.size(); ++o) {
          streamed[o][k] = y[o];
          if (std::isnan(expected[o])) {  // fuzzylite's NaN default: the header gives the scale's centre
            ++nothing_fired;
            continue;
          }
          errors[o].push_back(std::abs(y[o] - expected[o]) / (system.outputs[o].high - system.outputs[o].low));
        }
      }
      const double target = q15 ? 5e-3 : 1e-5;
      for (std::size_t o = 0; o < y.size(); ++o) {
        const double p99 = percentile(errors[o], 0.99), worst = errors[o].empty() ? 0.0 : *std::max_element(errors[o].begin(), errors[o].end());
        fmt::print("{:<52} {:<14} p99 {:9.3g}  max {:9.3g}  of the range, {} points\n", key, system.outputs[o].name, p99, worst, errors[o].size());
        INFO(fmt::format("{}: |fixed - double| / range at the 99th percentile {:.3g}, at most {:.3g}", system.outputs[o].name, p99, worst));
        CHECK(p99 <= target);
        CHECK(errors[o].size() + nothing_fired >= count);
      }
      // The batch form computes the same integers.
      std::vector<const double*> in;
      for (const auto& c : columns) in.push_back(c.data());
      std::vector<std::vector<double>> batch(system.outputs.size(), std::vector<double>(count));
      std::vector<double*> out;
      for (auto& c : batch) out.push_back(c.data());
      header->batch(in.data(), out.data(), count);
      CHECK(batch == streamed);
    }
  }
  CHECK(found == static_cast<std::size_t>(FUZZC_FIXED_HEADERS));
}
