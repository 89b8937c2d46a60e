// Octave's fuzzy-logic-toolkit (Debian's octave-fuzzy-logic-toolkit) reading
// our FIS export with readfis and running evalfis gives fuzzc's outputs, and the
// thesis's (the Anexo B oracle). Skipped, with a message, where Octave or the
// toolkit is absent. evalfis takes about 0.15 s per point on the segway's 162
// rules, so the points are few and chosen: breakpoints, either side of them,
// inside and far outside the ranges (clipped to the FIS Range, as a FIS tool
// needs; fuzzc is evaluated at the unclipped point).

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "../points.hpp"
#include "../octave.hpp"
#include "../support.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "anexo_b.hpp"
#include "fuzzy/engine/export.hpp"

namespace {

namespace fs = std::filesystem;

/// evalfis on `points`, each clipped to its input's Range first.
std::vector<std::vector<double>> octave_evalfis(const fuzzy::System& model, const std::vector<std::vector<double>>& points) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("fuzzc_fis_{}_{}", ::getpid(), model.name);
  fs::create_directories(dir);
  std::ofstream(dir / "model.fis") << fuzzy::export_fis(model);
  std::vector<std::vector<double>> clipped = points;
  for (auto& x : clipped)
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto range = fuzzy::fuzzc_extent(model.inputs[i]);
      x[i] = std::clamp(x[i], range.low, range.high);
    }
  auto outputs = test::octave_evalfis(dir / "model.fis", clipped);
  fs::remove_all(dir);
  return outputs;
}

bool some_rule_fired(const fuzzy::SystemTrace& trace, std::size_t output) { return !trace.activated[output].empty(); }

}  // namespace

TEST_CASE("Octave's evalfis running the FIS export of the thesis's rules agrees with fuzzc and with Anexo B", "[export][fis]") {
  if (!test::octave_toolkit_installed()) {
    WARN("Octave's fuzzy-logic-toolkit is not installed (Debian: apt-get install octave-fuzzy-logic-toolkit): FIS interop not checked");
    return;
  }
  const auto model = test::segway_system();
  auto points = test::random_points(100, 47);
  // 60 points spread over the 15^5 grid of breakpoints, their neighbours and far values.
  test::for_each_probe_point([&, n = 0](const std::vector<double>& x) mutable {
    if (n++ % 12659 == 0) points.push_back(x);
  });
  REQUIRE(points.size() == 160);
  const auto fis = octave_evalfis(model, points);

  test::Reference reference(model);
  const auto& trace = reference.trace();
  double worst = 0, worst_thesis = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    reference(points[p]);
    const auto& x = points[p];
    const auto thesis = oracle::anexo_b({x[0], x[1], x[2], x[3], x[4]});
    REQUIRE(fis[p].size() == 2);
    worst = std::max({worst, std::abs(fis[p][0] - trace.outputs[0]), std::abs(fis[p][1] - trace.outputs[1])});
    worst_thesis = std::max({worst_thesis, std::abs(fis[p][0] - thesis.outputd), std::abs(fis[p][1] - thesis.outpute)});
  }
  INFO("largest difference from fuzzc " << worst << " V, from Anexo B " << worst_thesis << " V");
  CHECK(worst <= 1e-12);
  CHECK(worst_thesis <= 1e-12);
}

TEST_CASE("Octave's evalfis agrees with fuzzc on product, sum, weighted sum, trapezoids and two conclusions", "[export][fis]") {
  if (!test::octave_toolkit_installed()) {
    WARN("Octave's fuzzy-logic-toolkit is not installed: FIS interop not checked");
    return;
  }
  const auto source = fuzzy::dsl::read_source(test::repository_path("tests/dsl/cases/good/everything.fuzzy"));
  const auto model = test::system_from(source.text, source.name);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> temperature(-20, 50), humidity(0, 80);
  std::vector<std::vector<double>> candidates;
  for (int p = 0; p < 100; ++p) candidates.push_back({temperature(rng), humidity(rng), humidity(rng)});
  for (const double t : {-10.0, 0.0, 5.0, 10.0, 20.0, 30.0, 40.0, 40.5}) candidates.push_back({t, 20.0, 60.0});
  // The map leaves holes; where an output fires no rule, fuzzc gives its
  // default and Octave's toolkit stops with an error, so those points stay out.
  test::Reference reference(model);
  const auto& trace = reference.trace();
  std::vector<std::vector<double>> points;
  for (const auto& x : candidates) {
    reference(x);
    bool all_fired = true;
    for (std::size_t o = 0; o < model.outputs.size(); ++o) all_fired = all_fired && some_rule_fired(trace, o);
    if (all_fired) points.push_back(x);
  }
  REQUIRE(points.size() >= 40);
  const auto fis = octave_evalfis(model, points);

  double worst = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    reference(points[p]);
    REQUIRE(fis[p].size() == model.outputs.size());
    for (std::size_t o = 0; o < model.outputs.size(); ++o)
      worst = std::max(worst, std::abs(fis[p][o] - trace.outputs[o]) / std::max(1.0, std::abs(trace.outputs[o])));
  }
  INFO("largest relative difference " << worst << " over " << points.size() << " points");
  CHECK(worst <= 1e-12);
}

TEST_CASE("the FIS export refuses what a FIS would mean differently", "[export][fis]") {
  const auto shared = test::system_from(
      "system s\ninput x { lo = shoulder_left(0, 1)  hi = shoulder_right(0, 1) }\noutput y { a = 1  b = 1 }\n"
      "if x is lo then y is a\nif x is hi then y is b\n");
  CHECK_THROWS_WITH(fuzzy::export_fis(shared), Catch::Contains("output 'y': terms 'a' and 'b' are both 1"));
  // With aggregation sum, merging equal values changes nothing.
  const auto summed = test::system_from(
      "system s\naggregation sum\ninput x { lo = shoulder_left(0, 1)  hi = shoulder_right(0, 1) }\noutput y { a = 1  b = 1 }\n"
      "if x is lo then y is a\nif x is hi then y is b\n");
  CHECK_THAT(fuzzy::export_fis(summed), Catch::Contains("AggMethod='sum'"));
}

TEST_CASE("FIS shoulders reach past the Range, which holds the declared range and every breakpoint", "[export][fis]") {
  const auto model = test::system_from(
      "system s\ninput x range -5 .. 2 { lo = shoulder_left(-1, 0)  mid = trapezoid(-1, 0, 1, 3)  hi = shoulder_right(0, 1) }\n"
      "output y { a = 1  b = 2  c = 3 }\nif x is lo then y is a\nif x is mid then y is b\nif x is hi then y is c\n");
  const std::string fis = fuzzy::export_fis(model);
  CHECK_THAT(fis, Catch::Contains("Range=[-5 3]\nNumMFs=3\n"
                                  "MF1='lo':'trapmf',[-6 -5 -1 0]\n"
                                  "MF2='mid':'trapmf',[-1 0 1 3]\n"
                                  "MF3='hi':'trapmf',[0 1 3 4]\n"));
  CHECK_THAT(fis, Catch::Contains("[Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n3, 3 (1) : 1\n"));
}
