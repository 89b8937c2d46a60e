// The .fis examples Octave's fuzzy-logic-toolkit ships, read by fuzzc (MATLAB's
// evalfis semantics) and by the toolkit's own readfis/evalfis, on points inside
// the ranges and at and either side of every breakpoint. Where Octave's toolkit computes what MATLAB
// does, the two agree to rounding; where it does not, Octave's value is
// rebuilt from fuzzc's own intermediate values the way the toolkit computes
// it, so each known difference is tested rather than tolerated:
//
//  1. Mamdani centroid: Octave integrates with trapz(x, x·μ) / trapz(x, μ);
//     MATLAB sums Σ x·μ / Σ μ over the same 101 points.
//  2. Sugeno: Octave first merges the fired rules whose consequents stand at
//     the same value with the AggMethod (max: the largest degree only); MATLAB
//     averages over every fired rule and ignores AggMethod.
//  3. No rule fired: Octave's 0/0 is NaN; MATLAB gives the middle of the range.
//  4. An input beyond its Range: Octave's evalfis refuses it; MATLAB warns and
//     evaluates the memberships there, as fuzzc does (not comparable here).
//
// Octave's own extensions (its norms by name, fractional hedge codes) have no
// MATLAB meaning; fuzzc follows Octave there and the values must agree.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "../octave.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/dsl/import.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path toolkit = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";

fuzzy::System read(const fs::path& path) {
  const auto source = fuzzy::dsl::read_source(path.string());
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::read_fis(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());
  return std::move(*system);
}

/// Each input's range ends, and every parameter of its terms and 1e-9 either
/// side, all within the range (the toolkit refuses an input beyond it).
std::vector<double> interesting_values(const fuzzy::SystemInput& in) {
  std::set<double> values{in.low, in.high};
  for (const auto& t : in.terms)
    for (const double p : t.parameters)
      for (const double d : {-1e-9, 0.0, 1e-9})
        if (const double x = p + d * std::max(1.0, std::abs(p)); x >= in.low && x <= in.high) values.insert(x);
  return {values.begin(), values.end()};
}

std::vector<std::vector<double>> points_for(const fuzzy::System& system) {
  std::mt19937_64 rng(2011);
  std::vector<std::vector<double>> points;
  std::vector<std::vector<double>> values;
  for (const auto& in : system.inputs) values.push_back(interesting_values(in));
  // Every value of one input with random values of the others, then random points.
  for (std::size_t i = 0; i < system.inputs.size(); ++i)
    for (const double v : values[i]) {
      std::vector<double> x;
      for (std::size_t j = 0; j < system.inputs.size(); ++j)
        x.push_back(j == i ? v : std::uniform_real_distribution<double>(system.inputs[j].low, system.inputs[j].high)(rng));
      points.push_back(x);
    }
  for (int k = 0; k < 150; ++k) {
    std::vector<double> x;
    for (const auto& in : system.inputs) x.push_back(std::uniform_real_distribution<double>(in.low, in.high)(rng));
    points.push_back(x);
  }
  return points;
}

double trapz_centroid(const std::vector<double>& x, const std::vector<double>& y) {
  double moment = 0, area = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    moment += (x[i] - x[i - 1]) * (x[i] * y[i] + x[i - 1] * y[i - 1]) / 2;
    area += (x[i] - x[i - 1]) * (y[i] + y[i - 1]) / 2;
  }
  return moment / area;
}

/// What the toolkit computes for a Mamdani output: fuzzc's aggregated set on
/// Octave's linspace grid, integrated by trapz.
double octave_mamdani(const fuzzy::System& system, const fuzzy::SystemTrace& trace, const fuzzy::SystemState& state, std::size_t o) {
  const auto& out = system.outputs[o];
  const fuzzy::TermContext context{system.tolerance, trace.inputs, state.values, system.semantics};
  const fuzzy::AggregatedSet set{trace.activated[o], out.aggregation, &context};
  std::vector<double> x, y;
  const int n = fuzzy::dsl::fis_sample_points;
  for (int i = 0; i < n; ++i) {
    x.push_back(i == n - 1 ? out.high : out.low + i * ((out.high - out.low) / (n - 1)));
    y.push_back(set.membership(x.back()));
  }
  return trapz_centroid(x, y);
}

/// What the toolkit computes for a Sugeno output: fuzzc's fired conclusions,
/// those at the same value merged by the AggMethod (which the System keeps
/// for that, though MATLAB ignores it), then Σ w·z / Σ w.
double octave_sugeno(const fuzzy::System& system, const fuzzy::SystemTrace& trace, const fuzzy::SystemState& state, std::size_t o, bool& merged) {
  const auto& out = system.outputs[o];
  REQUIRE(out.aggregation != fuzzy::no_operator);  // the examples all give an AggMethod
  const fuzzy::TermContext context{system.tolerance, trace.inputs, state.values, system.semantics};
  std::map<double, double> at;  // value -> merged degree
  merged = false;
  for (const auto& a : trace.activated[o]) {
    const double z = a.term->membership(0, context);
    const auto [it, fresh] = at.emplace(z, a.degree);
    if (fresh) continue;
    merged = true;
    it->second = fuzzy::snorm_specs()[out.aggregation].apply(it->second, a.degree, system.tolerance);
  }
  double sum = 0, weights = 0;
  for (const auto& [z, w] : at) sum += w * z, weights += w;
  return sum / weights;
}

bool is_mamdani(const fuzzy::System& system) { return fuzzy::fis_defuzzifier_specs()[system.outputs[0].defuzzifier.spec].defuzzify != nullptr; }

}  // namespace

TEST_CASE("Octave's toolkit examples: fuzzc agrees with evalfis, and each known difference is exactly the one listed", "[fis][octave]") {
  if (!test::octave_toolkit_installed()) {
    WARN("Octave's fuzzy-logic-toolkit is not installed (Debian: apt-get install octave-fuzzy-logic-toolkit): its examples not checked");
    return;
  }
  const std::string example = GENERATE("cubic_approximator", "heart_disease_risk", "investment_portfolio", "linear_tip_calculator",
                                       "mamdani_tip_calculator", "sugeno_tip_calculator");
  const fs::path path = toolkit / (example + ".fis");
  REQUIRE(fs::exists(path));
  const auto system = read(path);
  const auto points = points_for(system);
  const auto octave = test::octave_evalfis(path, points);

  int equal = 0, trapz = 0, merged = 0, no_rule = 0;
  double worst = 0, worst_difference = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    auto state = fuzzy::initial_state(system);
    fuzzy::SystemTrace trace;
    fuzzy::evaluate(system, points[p], state, trace);
    REQUIRE(octave[p].size() == system.outputs.size());
    const bool fired = std::any_of(trace.fired.begin(), trace.fired.end(), [](const auto& f) { return !f.empty(); });
    for (std::size_t o = 0; o < system.outputs.size(); ++o) {
      const auto& out = system.outputs[o];
      const double ours = trace.outputs[o], theirs = octave[p][o];
      INFO(example << " at (" << fmt::format("{}", fmt::join(points[p], ", ")) << "), output " << out.name << ": fuzzc " << ours << ", Octave "
                   << theirs);
      if (!fired) {  // difference 3
        CHECK(std::isnan(theirs));
        CHECK(ours == (out.low + out.high) / 2);
        ++no_rule;
        continue;
      }
      bool had_merge = false;
      const double rebuilt = is_mamdani(system) ? octave_mamdani(system, trace, state, o) : octave_sugeno(system, trace, state, o, had_merge);
      const double scale = std::max(1.0, std::abs(theirs));
      worst = std::max(worst, std::abs(rebuilt - theirs) / scale);
      CHECK_THAT(rebuilt, Catch::Matchers::WithinAbs(theirs, 1e-12 * scale));
      if (is_mamdani(system)) {
        ++trapz;  // difference 1: the rebuilt value is Octave's; fuzzc's is the sum form
      } else if (had_merge) {
        ++merged;  // difference 2
      } else {
        CHECK_THAT(ours, Catch::Matchers::WithinAbs(theirs, 1e-12 * scale));
        ++equal;
      }
      worst_difference = std::max(worst_difference, std::abs(ours - theirs) / scale);
    }
  }
  WARN(fmt::format("{}: {} points; {} outputs equal, {} by trapz, {} merged, {} with no rule fired; rebuilt within {:.1e} of Octave, "
                   "fuzzc (MATLAB's meaning) within {:.1e}",
                   example, points.size(), equal, trapz, merged, no_rule, worst, worst_difference));
  CHECK(equal + trapz + merged + no_rule == static_cast<int>(points.size() * system.outputs.size()));
}

TEST_CASE("Octave's toolkit examples round-trip: import gives the same outputs bit for bit, the FIS export reads back to the same system "
          "and evalfis computes the same from it",
          "[fis][octave][import]") {
  const std::string example = GENERATE("cubic_approximator", "heart_disease_risk", "investment_portfolio", "linear_tip_calculator",
                                       "mamdani_tip_calculator", "sugeno_tip_calculator");
  const fs::path path = toolkit / (example + ".fis");
  if (!fs::exists(path)) {
    WARN("Octave's fuzzy-logic-toolkit is not installed: " << path << " not checked");
    return;
  }
  const auto system = read(path);
  const auto points = points_for(system);

  // .fis -> .fuzzy (semantics matlab) -> System: the same outputs at every point, bit for bit.
  const fuzzy::dsl::Source imported{example + ".fuzzy", fuzzy::dsl::to_fuzzy(system)};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto back = fuzzy::dsl::load_system(imported, diagnostics);
  INFO(fuzzy::dsl::format(imported, diagnostics) << imported.text);
  REQUIRE(back.has_value());
  for (const auto& x : points) {
    auto a = fuzzy::initial_state(system), b = fuzzy::initial_state(*back);
    const auto ours = fuzzy::evaluate(system, x, a), theirs = fuzzy::evaluate(*back, x, b);
    REQUIRE(ours.size() == theirs.size());
    for (std::size_t o = 0; o < ours.size(); ++o) CHECK(std::memcmp(&ours[o], &theirs[o], sizeof(double)) == 0);
  }

  // System -> FIS -> System: the same system.
  const std::string exported = fuzzy::export_fis(system);
  const fuzzy::dsl::Source fis{example + ".fis", exported};
  fuzzy::dsl::Diagnostics fis_diagnostics;
  const auto reread = fuzzy::dsl::read_fis(fis, fis_diagnostics);
  INFO(fuzzy::dsl::format(fis, fis_diagnostics) << exported);
  REQUIRE(reread.has_value());
  CHECK(fuzzy::same_meaning(*reread, system));

  // And Octave's evalfis on fuzzc's FIS computes exactly what it does on the original.
  if (!test::octave_toolkit_installed()) return;
  const auto dir = fs::temp_directory_path() / fmt::format("fuzzc_export_{}_{}", ::getpid(), example);
  fs::create_directories(dir);
  std::ofstream(dir / "exported.fis") << exported;
  const auto original = test::octave_evalfis(path, points), ours = test::octave_evalfis(dir / "exported.fis", points);
  fs::remove_all(dir);
  for (std::size_t p = 0; p < points.size(); ++p) CHECK(original[p] == ours[p]);
}
