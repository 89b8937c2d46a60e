// A FIS means what MATLAB's evalfis computes. Each case is small enough to
// work out by hand; the expected values below are derived in the comments.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

using Catch::Matchers::WithinAbs;

fuzzy::System fis(const std::string& text) {
  const fuzzy::dsl::Source source{"test.fis", text};
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::read_fis(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());
  return std::move(*system);
}

std::vector<double> run(const fuzzy::System& system, std::vector<double> inputs) {
  auto state = fuzzy::initial_state(system);
  return fuzzy::evaluate(system, inputs, state);
}

/// One input x on [0, 1] with `x_mfs`; one Mamdani output y on `range` with `y_mfs`; `rules`.
std::string mamdani(const std::string& defuzz, const std::string& range, const std::string& y_mfs, const std::string& rules,
                    std::size_t y_count = 1) {
  return fmt::format(
      "[System]\nName='t'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules={}\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\n"
      "AggMethod='max'\nDefuzzMethod='{}'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 0.5]\nMF2='hi':'trimf',[0.5 1 1]\n\n"
      "[Output1]\nName='y'\nRange={}\nNumMFs={}\n{}\n[Rules]\n{}",
      std::count(rules.begin(), rules.end(), '\n'), defuzz, range, y_count, y_mfs, rules);
}

}  // namespace

TEST_CASE("a Mamdani centroid sums over 101 points, both ends included, as MATLAB does", "[fis][semantics]") {
  // x = 0 fires `lo` fully; y's set is 1 - y/10 at y_i = i/10, i = 0..100:
  // Σ y μ = (5050 - 338350/100)/10 = 166.65 and Σ μ = 101 - 50.5 = 50.5, so 3.3
  // (the continuous centroid, and Octave's trapz, give 10/3).
  const auto system = fis(mamdani("centroid", "[0 10]", "MF1='down':'trimf',[0 0 10]\n", "1, 1 (1) : 1\n"));
  CHECK_THAT(run(system, {0.0})[0], WithinAbs(3.3, 1e-12));
}

TEST_CASE("a Mamdani bisector is the first sample where the running sum reaches half", "[fis][semantics]") {
  // Same set: the sum up to sample k is (k + 1) - k(k + 1)/200; half of 50.5 is
  // 25.25, first reached at k = 29 (25.65; k = 28 gives 24.94): y = 2.9.
  const auto system = fis(mamdani("bisector", "[0 10]", "MF1='down':'trimf',[0 0 10]\n", "1, 1 (1) : 1\n"));
  CHECK_THAT(run(system, {0.0})[0], WithinAbs(2.9, 1e-12));
}

TEST_CASE("MATLAB's smallest and largest of maximum compare |y|, the first on a tie", "[fis][semantics]") {
  // A flat set over [-10, 10]: every sample is a maximum. The smallest |y| is
  // y = 0; the largest |y| is 10, at -10 first; the mean index is 50, y = 0.
  const std::string flat = "MF1='all':'trapmf',[-11 -10 10 11]\n";
  CHECK_THAT(run(fis(mamdani("som", "[-10 10]", flat, "1, 1 (1) : 1\n")), {0.0})[0], WithinAbs(0.0, 1e-12));
  CHECK(run(fis(mamdani("lom", "[-10 10]", flat, "1, 1 (1) : 1\n")), {0.0})[0] == -10.0);
  CHECK_THAT(run(fis(mamdani("mom", "[-10 10]", flat, "1, 1 (1) : 1\n")), {0.0})[0], WithinAbs(0.0, 1e-12));
}

TEST_CASE("when no rule fires, every output is the middle of its range", "[fis][semantics]") {
  // x = 0.25: `lo` is 0.5, `hi` is 0; the only rule tests `hi`.
  const auto system = fis(mamdani("centroid", "[2 10]", "MF1='down':'trimf',[0 0 10]\n", "2, 1 (1) : 1\n"));
  CHECK(run(system, {0.25})[0] == 6.0);
  CHECK(run(system, {1.0})[0] != 6.0);
}

TEST_CASE("NOT is 1 - μ and a rule's weight scales its firing", "[fis][semantics]") {
  // At x = 0.25 `hi` is 0, so NOT hi fires fully and the set is the one above.
  CHECK_THAT(run(fis(mamdani("centroid", "[0 10]", "MF1='down':'trimf',[0 0 10]\n", "-2, 1 (1) : 1\n")), {0.25})[0], WithinAbs(3.3, 1e-12));
  // At x = 0.75 only rule 2 fires: hi is 0.5, times the weight. With min
  // implication the set is min(cap, y/10), cap 0.25 with weight 0.5, 0.5 with 1.
  const std::string two = "MF1='low':'trimf',[0 0 10]\nMF2='high':'trimf',[0 10 10]\n";
  const double half = run(fis(mamdani("centroid", "[0 10]", two, "1, 1 (1) : 1\n2, 2 (0.5) : 1\n", 2)), {0.75})[0];
  const double full = run(fis(mamdani("centroid", "[0 10]", two, "1, 1 (1) : 1\n2, 2 (1) : 1\n", 2)), {0.75})[0];
  // Σ y·min(cap, y/10) / Σ min(cap, y/10) over y_i = i/10.
  const auto centroid = [](double cap) {
    double m = 0, a = 0;
    for (int i = 0; i <= 100; ++i) {
      const double y = i * 0.1, mu = std::min(cap, y / 10);
      m += y * mu, a += mu;
    }
    return m / a;
  };
  CHECK_THAT(half, WithinAbs(centroid(0.25), 1e-12));
  CHECK_THAT(full, WithinAbs(centroid(0.5), 1e-12));
}

TEST_CASE("a Sugeno average divides by every rule's firing, also the rules that do not conclude the output", "[fis][semantics]") {
  // At x = 0.5 both rules fire at 0.5 (lo and hi cross there).
  const auto system = fis(
      "[System]\nName='t'\nType='sugeno'\nNumInputs=1\nNumOutputs=2\nNumRules=2\nAndMethod='prod'\nOrMethod='max'\n"
      "ImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n"
      "[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 1]\nMF2='hi':'trimf',[0 1 1]\n\n"
      "[Output1]\nName='a'\nRange=[0 10]\nNumMFs=2\nMF1='two':'constant',[2]\nMF2='six':'constant',[6]\n\n"
      "[Output2]\nName='b'\nRange=[0 10]\nNumMFs=1\nMF1='four':'constant',[4]\n\n"
      "[Rules]\n1, 1 1 (1) : 1\n2, 2 0 (1) : 1\n");
  // a = (0.5·2 + 0.5·6) / (0.5 + 0.5) = 4; b = 0.5·4 / (0.5 + 0.5) = 2, not 4.
  const auto y = run(system, {0.5});
  CHECK_THAT(y[0], WithinAbs(4.0, 1e-15));
  CHECK_THAT(y[1], WithinAbs(2.0, 1e-15));
}

TEST_CASE("a linear consequent is Σ p_i·x_i + c", "[fis][semantics]") {
  const auto system = fis(
      "[System]\nName='t'\nType='sugeno'\nNumInputs=2\nNumOutputs=1\nNumRules=1\nAndMethod='min'\nOrMethod='max'\n"
      "ImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtsum'\n\n"
      "[Input1]\nName='x'\nRange=[0 10]\nNumMFs=1\nMF1='all':'trapmf',[-1 0 10 11]\n\n"
      "[Input2]\nName='z'\nRange=[0 10]\nNumMFs=1\nMF1='some':'trimf',[0 10 20]\n\n"
      "[Output1]\nName='y'\nRange=[0 100]\nNumMFs=1\nMF1='plane':'linear',[2 3 1]\n\n[Rules]\n1 1, 1 (1) : 1\n");
  // x = 4, z = 5: the rule fires at min(1, 0.5) = 0.5; wtsum = 0.5 · (2·4 + 3·5 + 1) = 12.
  CHECK_THAT(run(system, {4.0, 5.0})[0], WithinAbs(12.0, 1e-15));
}

TEST_CASE("Octave's fractional codes are hedges: μ^h in an antecedent, d^(1/h) in a Sugeno consequent, each from the firing", "[fis][semantics]") {
  const auto system = fis(
      "[System]\nName='t'\nType='sugeno'\nNumInputs=1\nNumOutputs=2\nNumRules=1\nAndMethod='min'\nOrMethod='max'\n"
      "ImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtsum'\n\n"
      "[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\n"
      "[Output1]\nName='a'\nRange=[0 10]\nNumMFs=1\nMF1='one':'constant',[1]\n\n"
      "[Output2]\nName='b'\nRange=[0 10]\nNumMFs=1\nMF1='one':'constant',[1]\n\n"
      "[Rules]\n1.3, 1.2 1.3 (1) : 1\n");
  // x = 0.5: up^3 = 0.125; a = 0.125^(1/2), b = 0.125^(1/3) = 0.5 (not (0.125^(1/2))^(1/3)).
  const auto y = run(system, {0.5});
  CHECK_THAT(y[0], WithinAbs(std::sqrt(0.125), 1e-15));
  CHECK_THAT(y[1], WithinAbs(0.5, 1e-15));
}

TEST_CASE("a rule that tests no input fires fully under AND and never under OR, as evalfis's folds of 1s and 0s do", "[fis][semantics]") {
  const std::string flat = "MF1='all':'trapmf',[-1 0 10 11]\n";
  CHECK_THAT(run(fis(mamdani("centroid", "[0 10]", "MF1='down':'trimf',[0 0 10]\n", "0, 1 (1) : 1\n")), {0.75})[0], WithinAbs(3.3, 1e-12));
  CHECK(run(fis(mamdani("centroid", "[2 10]", flat, "0, 1 (1) : 2\n")), {0.75})[0] == 6.0);
}

TEST_CASE("Octave's drastic product over three antecedents folds pairwise here, as fuzzylite's norms do", "[fis][semantics]") {
  const auto system = fis(
      "[System]\nName='t'\nType='sugeno'\nNumInputs=3\nNumOutputs=1\nNumRules=1\nAndMethod='drastic_product'\nOrMethod='max'\n"
      "ImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtsum'\n\n"
      "[Input1]\nName='a'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\n"
      "[Input2]\nName='b'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\n"
      "[Input3]\nName='c'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\n"
      "[Output1]\nName='y'\nRange=[0 10]\nNumMFs=1\nMF1='eight':'constant',[8]\n\n[Rules]\n1 1 1, 1 (1) : 1\n");
  // (1, 0.5, 0.5): drastic(drastic(1, 0.5), 0.5) = drastic(0.5, 0.5) = 0, so no
  // rule fires and y is the middle of its range; Octave's vector form (the
  // minimum when one is 1) would fire at 0.5 and give 4.
  CHECK(run(system, {1.0, 0.5, 0.5})[0] == 5.0);
  // (1, 1, 0.5): 0.5 either way, y = 0.5 · 8.
  CHECK_THAT(run(system, {1.0, 1.0, 0.5})[0], WithinAbs(4.0, 1e-15));
}
