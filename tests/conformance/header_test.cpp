// The headers `fuzzc compile` writes for fuzzylite's 18 shipped examples
// (generated at build time, tests/conformance/CMakeLists.txt) give the
// interpreter's outputs bit for bit, one evaluation at a time in a stream and
// in the batch form, on each example's .fld grid and on probe points around
// every number of its terms.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "engines.hpp"
#include "examples.hpp"
#include "fuzzy/engine/inference.hpp"
#include "header_cases.hpp"

namespace conformance {
std::map<std::string, RunnerFactory>& header_runners() {
  static std::map<std::string, RunnerFactory> runners;
  return runners;
}
}  // namespace conformance

namespace {

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<std::vector<double>> fld_grid(const fuzzy::System& system) {
  const std::size_t n = system.inputs.size();
  const int steps = n == 1 ? 1023 : static_cast<int>(std::pow(1024.0, 1.0 / static_cast<double>(n))) - 1;
  std::vector<int> k(n, 0);
  std::vector<std::vector<double>> out;
  for (;;) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = system.inputs[i].low + k[i] * (system.inputs[i].high - system.inputs[i].low) / steps;
    out.push_back(std::move(x));
    std::size_t i = n;
    while (i > 0 && k[i - 1] == steps) k[--i] = 0;
    if (i == 0) break;
    ++k[i - 1];
  }
  return out;
}

}  // namespace

TEST_CASE("the header fuzzc compiles from each of fuzzylite's examples gives the interpreter's outputs bit for bit", "[conformance][header]") {
  std::mt19937 rng(4);
  const auto examples = conformance::shipped_examples();
  CHECK(conformance::header_runners().size() == examples.size());
  for (const auto& fll : examples) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(fll);
      const auto found = conformance::header_runners().find(name);
      REQUIRE(found != conformance::header_runners().end());
      const auto header = found->second();
      REQUIRE(header->inputs() == system.inputs.size());
      REQUIRE(header->outputs() == system.outputs.size());
      auto points = fld_grid(system);
      const auto probes = conformance::probe_points(system, 2000, rng);
      points.insert(points.end(), probes.begin(), probes.end());

      // One stream through both, in order: lock-previous carries the same state.
      fuzzy::SystemState state = fuzzy::initial_state(system);
      std::vector<double> y(system.outputs.size());
      std::size_t outputs = 0, finite = 0, differing = 0;
      std::string first;
      std::vector<std::vector<double>> fresh(system.outputs.size());  // each point from a new state: what the batch computes
      for (const auto& x : points) {
        const auto expected = fuzzy::evaluate(system, x, state);
        header->evaluate(x.data(), y.data());
        fuzzy::SystemState new_state = fuzzy::initial_state(system);
        const auto alone = fuzzy::evaluate(system, x, new_state);
        for (std::size_t o = 0; o < y.size(); ++o) {
          fresh[o].push_back(alone[o]);
          ++outputs;
          if (std::isfinite(expected[o])) ++finite;
          if (same(expected[o], y[o])) continue;
          if (differing++ == 0)
            first = fmt::format("at ({}): {} = {:.17g}, header {:.17g}", fmt::join(x, ", "), system.outputs[o].name, expected[o], y[o]);
        }
      }
      INFO(first);
      CHECK(differing == 0);
      CHECK(finite > outputs / 2);

      // The batch, on every point at once (a length no vector width divides).
      const std::size_t n = points.size() - (points.size() % 8 == 0 ? 1 : 0);
      std::vector<std::vector<double>> in(system.inputs.size(), std::vector<double>(n)), out(system.outputs.size(), std::vector<double>(n));
      for (std::size_t p = 0; p < n; ++p)
        for (std::size_t i = 0; i < in.size(); ++i) in[i][p] = points[p][i];
      std::vector<const double*> in_arrays;
      std::vector<double*> out_arrays;
      for (auto& v : in) in_arrays.push_back(v.data());
      for (auto& v : out) out_arrays.push_back(v.data());
      header->batch(in_arrays.data(), out_arrays.data(), n);
      std::size_t batch_differing = 0;
      for (std::size_t o = 0; o < out.size(); ++o)
        for (std::size_t p = 0; p < n; ++p)
          if (!same(out[o][p], fresh[o][p])) ++batch_differing;
      CHECK(batch_differing == 0);
    }
  }
}
