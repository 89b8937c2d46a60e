// fuzzc's reading of an FLL file against fuzzylite 6 itself (the library,
// linked here), bit for bit: the shipped examples on points their tables do
// not hold, and engines made up here with every feature an FLL file can have.
// Both read the same text and see the same inputs in the same order; fuzzc
// also reads it through `fuzzc import`, and fuzzylite also reads that .fuzzy
// file exported back to FLL.

#include <catch2/catch.hpp>
#include <fl/Headers.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "engines.hpp"
#include "examples.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

/// Runs both on `points` in order; returns how many outputs differ, describing the first.
/// `finite` counts the outputs that are numbers, so that agreeing on NaN alone does not pass.
std::size_t disagreements(const std::string& fll, const std::string& name, const std::vector<std::vector<double>>& points,
                          std::string& first, std::size_t& finite, std::size_t& total) {
  const fuzzy::dsl::Source source{name, fll};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto system = fuzzy::dsl::read_fll(source, diagnostics);
  INFO(fll);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());

  const auto engine_of = [](const std::string& text) {
    std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(text));
    for (std::size_t b = 0; b < engine->numberOfRuleBlocks(); ++b)
      for (std::size_t r = 0; r < engine->getRuleBlock(b)->numberOfRules(); ++r)
        REQUIRE(engine->getRuleBlock(b)->getRule(r)->isLoaded());
    return engine;
  };
  // fuzzylite on the file, fuzzc on it read directly and through `fuzzc import`,
  // and fuzzylite again on the imported file exported back to FLL.
  const std::unique_ptr<fl::Engine> engine = engine_of(fll);
  const fuzzy::System imported = conformance::imported(*system);
  const std::unique_ptr<fl::Engine> exported = engine_of(fuzzy::export_fll(imported));

  fuzzy::SystemState state = fuzzy::initial_state(*system), imported_state = fuzzy::initial_state(imported);
  std::size_t count = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (std::size_t i = 0; i < points[p].size(); ++i) engine->getInputVariable(i)->setValue(points[p][i]);
    for (std::size_t i = 0; i < points[p].size(); ++i) exported->getInputVariable(i)->setValue(points[p][i]);
    engine->process();
    exported->process();
    const auto ours = fuzzy::evaluate(*system, points[p], state);
    const auto via_import = fuzzy::evaluate(imported, points[p], imported_state);
    for (std::size_t o = 0; o < ours.size(); ++o) {
      const double theirs = engine->getOutputVariable(o)->getValue();
      const double round_trip = exported->getOutputVariable(o)->getValue();
      ++total;
      if (std::isfinite(ours[o])) ++finite;
      if (same(ours[o], theirs) && same(via_import[o], theirs) && same(round_trip, theirs)) continue;
      if (count++ == 0)
        first = fmt::format("{}: point {} ({}): {} = {:.17g}, through import {:.17g}; fuzzylite {:.17g}, on the export {:.17g}", name, p,
                            fmt::join(points[p], ", "), system->outputs[o].name, ours[o], via_import[o], theirs, round_trip);
    }
  }
  return count;
}

}  // namespace

TEST_CASE("fuzzylite itself agrees with fuzzc on its shipped examples, bit for bit, off their tables", "[conformance][fuzzylite]") {
  std::mt19937 rng(2026);
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const std::string text = conformance::text_of(fll);
      const auto points = conformance::probe_points(conformance::read_system(fll), 2000, rng);
      std::string first;
      std::size_t finite = 0, total = 0;
      const std::size_t n = disagreements(text, name, points, first, finite, total);
      INFO(first);
      CHECK(n == 0);
      CHECK(finite > total / 2);
    }
  }
}

TEST_CASE("fuzzylite itself agrees with fuzzc on made-up engines with every FLL feature, bit for bit", "[conformance][fuzzylite]") {
  conformance::EngineMaker maker(20261215);
  std::mt19937 rng(7);
  std::size_t engines = 0, outputs_differing = 0, finite = 0, total = 0;
  std::string first;
  for (int e = 0; e < 1000; ++e) {
    const std::string text = maker.make();
    const auto points = conformance::probe_points(conformance::read_system_text(text, fmt::format("made{}.fll", e)), 200, rng);
    std::string where;
    const std::size_t n = disagreements(text, fmt::format("made{}.fll", e), points, where, finite, total);
    if (n > 0 && first.empty()) first = where + "\n" + text;
    outputs_differing += n;
    ++engines;
  }
  INFO(first);
  CHECK(engines == 1000);
  CHECK(outputs_differing == 0);
  INFO(finite << " of " << total << " outputs are numbers");
  CHECK(finite > total / 2);
}

TEST_CASE("fuzzylite itself agrees with fuzzc on .fuzzy files under semantics fuzzylite, through their FLL export", "[conformance][fuzzylite]") {
  namespace fs = std::filesystem;
  std::mt19937 rng(11);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(FUZZC_FUZZYLITE_CASES_DIR)) {
    if (entry.path().extension() != ".fuzzy") continue;
    ++files;
    SECTION(entry.path().filename().string()) {
      const fuzzy::dsl::Source source{entry.path().string(), conformance::text_of(entry.path())};
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::load_system(source, diagnostics);
      INFO(fuzzy::dsl::format(source, diagnostics));
      REQUIRE(system.has_value());
      const auto points = conformance::probe_points(*system, 500, rng);
      std::string first;
      std::size_t finite = 0, total = 0;
      const std::size_t n = disagreements(fuzzy::export_fll(*system), source.name, points, first, finite, total);
      INFO(first);
      CHECK(n == 0);
      CHECK(finite > total / 2);
    }
  }
  CHECK(files >= 1);
}
