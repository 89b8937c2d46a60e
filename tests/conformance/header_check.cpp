// The check every generated header in these tests passes: its outputs against
// the interpreter's and fuzzylite 6's, in a stream and in the batch form.

#include "header_check.hpp"

#include <catch2/catch.hpp>
#include <fl/Headers.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "fuzzy/engine/inference.hpp"

namespace conformance {

std::map<std::string, RunnerFactory>& header_runners() {
  static std::map<std::string, RunnerFactory> runners;
  return runners;
}

namespace {
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

std::pair<std::size_t, std::size_t> check_header(const fuzzy::System& system, const std::string& fll, HeaderRunner& header,
                                                 const std::vector<std::vector<double>>& points) {
  REQUIRE(header.inputs() == system.inputs.size());
  REQUIRE(header.outputs() == system.outputs.size());
  const std::unique_ptr<fl::Engine> engine(fll.empty() ? nullptr : fl::FllImporter().fromString(fll));

  // One stream through all three, in order: lock-previous carries the same state.
  fuzzy::SystemState state = fuzzy::initial_state(system);
  std::vector<double> y(system.outputs.size());
  std::size_t outputs = 0, finite = 0, differing = 0, from_fuzzylite = 0;
  std::string first, first_fuzzylite;
  std::vector<std::vector<double>> fresh(system.outputs.size());  // each point from a new state: what the batch computes
  for (const auto& x : points) {
    const auto expected = fuzzy::evaluate(system, x, state);
    header.evaluate(x.data(), y.data());
    if (engine) {
      for (std::size_t i = 0; i < x.size(); ++i) engine->getInputVariable(i)->setValue(x[i]);
      engine->process();
    }
    fuzzy::SystemState new_state = fuzzy::initial_state(system);
    const auto alone = fuzzy::evaluate(system, x, new_state);
    for (std::size_t o = 0; o < y.size(); ++o) {
      fresh[o].push_back(alone[o]);
      ++outputs;
      if (std::isfinite(expected[o])) ++finite;
      if (!same(expected[o], y[o]) && differing++ == 0)
        first = fmt::format("at ({}): {} = {:.17g}, header {:.17g}", fmt::join(x, ", "), system.outputs[o].name, expected[o], y[o]);
      if (!engine) continue;
      const double theirs = engine->getOutputVariable(o)->getValue();
      if (!same(theirs, y[o]) && from_fuzzylite++ == 0)
        first_fuzzylite = fmt::format("at ({}): {}: fuzzylite {:.17g}, header {:.17g}", fmt::join(x, ", "), system.outputs[o].name, theirs, y[o]);
    }
  }
  INFO(first);
  CHECK(differing == 0);
  INFO(first_fuzzylite);
  CHECK(from_fuzzylite == 0);

  // The batch, on every point at once (a length no vector width divides).
  const std::size_t n = points.size() - (points.size() % 8 == 0 ? 1 : 0);
  std::vector<std::vector<double>> in(system.inputs.size(), std::vector<double>(n)), out(system.outputs.size(), std::vector<double>(n));
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t i = 0; i < in.size(); ++i) in[i][p] = points[p][i];
  std::vector<const double*> in_arrays;
  std::vector<double*> out_arrays;
  for (auto& v : in) in_arrays.push_back(v.data());
  for (auto& v : out) out_arrays.push_back(v.data());
  header.batch(in_arrays.data(), out_arrays.data(), n);
  std::size_t batch_differing = 0;
  for (std::size_t o = 0; o < out.size(); ++o)
    for (std::size_t p = 0; p < n; ++p)
      if (!same(out[o][p], fresh[o][p])) ++batch_differing;
  CHECK(batch_differing == 0);
  return {finite, outputs};
}

HeaderRunner& runner(const std::string& name, std::unique_ptr<HeaderRunner>& holder) {
  const auto found = header_runners().find(name);
  REQUIRE(found != header_runners().end());
  holder = found->second();
  return *holder;
}

}  // namespace conformance
