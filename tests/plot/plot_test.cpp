// The pictures of a rule file: what each one must show.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "../support.hpp"
#include "fuzzy/plot/plots.hpp"
#include "png.hpp"
#include "png_reader.hpp"

namespace {
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("a heatmap's PNG reads back to the pixels written", "[plot]") {
  const std::size_t width = 7, height = 5;
  std::vector<std::uint8_t> rgb;
  for (std::size_t i = 0; i < width * height * 3; ++i) rgb.push_back(static_cast<std::uint8_t>(i * 37 % 256));
  const auto image = fuzzc_test::read_png(fuzzy::plot::png_rgb(width, height, rgb));
  REQUIRE(image.width == width);
  REQUIRE(image.height == height);
  for (std::size_t p = 0; p < width * height; ++p)
    for (std::size_t c = 0; c < 3; ++c) CHECK(image.pixels[p][c] == rgb[p * 3 + c]);
  CHECK(fuzzy::plot::base64("fuzzc") == "ZnV6emM=");
  CHECK(fuzzy::plot::base64("ab") == "YWI=");
}

TEST_CASE("a surface holds the interpreter's outputs at its samples", "[plot]") {
  const auto model = test::segway_system();
  fuzzy::plot::SurfaceRequest request{0, 1, {}, {0, 0, 0.3, -0.2, 0.1}, 41};
  const auto maps = fuzzy::plot::surfaces(model, request);
  REQUIRE(maps.size() == 2);
  test::Reference reference(model);
  for (const auto& [i, j] : {std::pair<std::size_t, std::size_t>{0, 0}, {20, 20}, {7, 33}, {40, 3}}) {
    std::vector<double> x = request.inputs;
    x[0] = maps[0].x.low + (maps[0].x.high - maps[0].x.low) * static_cast<double>(i) / 40;
    x[1] = maps[0].y.low + (maps[0].y.high - maps[0].y.low) * static_cast<double>(j) / 40;
    const auto y = reference(x);
    CHECK(maps[0].values[j * 41 + i] == y[0]);
    CHECK(maps[1].values[j * 41 + i] == y[1]);
  }
  // The swept inputs cover every breakpoint and beyond: phi3's limits are ±0.011.
  CHECK(maps[0].x.low < -0.011);
  CHECK(maps[0].x.high > 0.011);
  CHECK_FALSE(maps[0].contours.empty());
}

TEST_CASE("the membership plot names every term and draws each singleton", "[plot]") {
  const auto model = test::segway_system();
  const std::string svg = fuzzy::plot::memberships_svg(model);
  for (const auto& input : model.inputs)
    for (const auto& term : input.terms) CHECK(contains(svg, ">" + term.name + "</text>"));
  for (const auto& term : model.outputs[0].terms) CHECK(contains(svg, ">" + term.name + "</text>"));
  CHECK(contains(svg, ">phi3_dot [rad/s]</text>"));
  CHECK(contains(svg, ">e_right [V]</text>"));
}

TEST_CASE("a rule map's cells take the colour of their term's value", "[plot]") {
  const auto model = test::segway_system();
  const fuzzy::plot::RuleMap map{"Table 9", "vel_right", "phi3", {"N", "Z", "P"}, {"N", "Z", "P"},
                                 {"NS", "PSZ", "PS", "Z", "PS", "PM", "PS", "PM", "PB"}, 0};
  const std::string svg = fuzzy::plot::maps_svg(model, {map});
  CHECK(fuzzy::plot::diverging_colour(24, 24) == "#b2182b");
  CHECK(fuzzy::plot::diverging_colour(-24, 24) == "#2166ac");
  CHECK(fuzzy::plot::diverging_colour(0, 24) == "#f7f7f7");
  CHECK(contains(svg, R"(fill="#b2182b")"));  // PB
  CHECK(contains(svg, R"(fill="#f7f7f7")"));  // Z
  CHECK_FALSE(contains(svg, R"(fill="#2166ac")"));  // no NB in Table 9
}

TEST_CASE("the rule viewer draws the rules that fired and the result", "[plot]") {
  const auto model = test::segway_system();
  const std::string svg = fuzzy::plot::explain_svg(model, {0.0055, 0, 0, 0, 0});
  CHECK(contains(svg, "4 of 162 rules fired"));
  CHECK(contains(svg, ">e_right = 6</text>"));
  CHECK(contains(svg, ">phi3 is P: 0.5</text>"));
}

namespace {
fuzzy::System laundry() {
  const auto source = fuzzy::dsl::read_source("/usr/share/doc/fuzzylite/examples/mamdani/Laundry.fll");
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::load_system(source, diagnostics);
  REQUIRE(system);
  return std::move(*system);
}
}  // namespace

TEST_CASE("a fuzzylite Mamdani system: every term drawn over its range, the surface the interpreter's", "[plot][fuzzylite]") {
  const auto system = laundry();
  const std::string svg = fuzzy::plot::memberships_svg(system);
  for (const auto& v : system.inputs)
    for (const auto& term : v.terms) CHECK(contains(svg, ">" + term.name + "</text>"));
  for (const auto& v : system.outputs)
    for (const auto& term : v.terms) CHECK(contains(svg, ">" + term.name + "</text>"));

  fuzzy::plot::SurfaceRequest request{0, 1, {}, {0, 0}, 21};
  const auto maps = fuzzy::plot::surfaces(system, request);
  REQUIRE(maps.size() == 2);
  CHECK(maps[0].x.low == system.inputs[0].low);  // a fuzzylite input is drawn over its range
  CHECK(maps[0].x.high == system.inputs[0].high);
  for (const auto& [i, j] : {std::pair<std::size_t, std::size_t>{0, 0}, {10, 10}, {3, 17}, {20, 5}}) {
    const std::vector<double> x{maps[0].x.low + (maps[0].x.high - maps[0].x.low) * static_cast<double>(i) / 20,
                                maps[0].y.low + (maps[0].y.high - maps[0].y.low) * static_cast<double>(j) / 20};
    fuzzy::SystemState state = fuzzy::initial_state(system);
    const auto y = fuzzy::evaluate(system, x, state);
    const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };  // no rule fires at 0, 0: NaN
    CHECK(same(maps[0].values[j * 21 + i], y[0]));
    CHECK(same(maps[1].values[j * 21 + i], y[1]));
  }
}

TEST_CASE("the rule viewer of a Mamdani system draws the implied and the aggregated sets", "[plot][fuzzylite]") {
  const auto system = laundry();
  const std::string svg = fuzzy::plot::explain_svg(system, {1.5, 3});
  CHECK(contains(svg, "3 of 6 rules fired"));  // two for Detergent, and Cycle's chained on them
  CHECK(contains(svg, ">Load is small: 0.9</text>"));
  CHECK(contains(svg, ">Dirt is not high: 0.5</text>"));  // the proposition's degree, after its hedge
  CHECK(contains(svg, ">Detergent = 47.52</text>"));
  CHECK(contains(svg, R"(fill="#1e8449")"));  // the implied and aggregated sets are filled
}

namespace {

/// An FLL engine with inputs a, b (terms lo, hi) and output y (terms z, o), `rules` its rule lines.
fuzzy::System two_by_two(const std::string& rules) {
  const std::string text =
      "Engine: grid\nInputVariable: a\n  range: 0 1\n  term: lo Triangle 0 0 1\n  term: hi Triangle 0 1 1\n"
      "InputVariable: b\n  range: 0 1\n  term: lo Triangle 0 0 1\n  term: hi Triangle 0 1 1\n"
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage TakagiSugeno\n  term: z Constant 0\n  term: o Constant 1\n"
      "RuleBlock: r\n  conjunction: Minimum\n  activation: General\n" + rules;
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::load_system({"grid.fll", text}, diagnostics);
  REQUIRE(system);
  return std::move(*system);
}

}  // namespace

TEST_CASE("rules on the same two inputs form a grid where they fill half of it and no cell twice", "[plot][maps]") {
  const std::string full = "  rule: if a is lo and b is lo then y is z\n  rule: if a is lo and b is hi then y is o\n"
                           "  rule: if a is hi and b is lo then y is o\n  rule: if b is hi and a is hi then y is z\n";
  const auto grids = fuzzy::plot::rule_grids(two_by_two(full));
  REQUIRE(grids.size() == 1);
  CHECK(grids[0].title == "y, block r (rules of a and b, from line 18)");
  CHECK(std::tie(grids[0].row_axis, grids[0].column_axis) == std::tie("a", "b"));
  CHECK(grids[0].cells == std::vector<std::string>{"z", "o", "o", "z"});  // written in any order of the propositions

  CHECK(fuzzy::plot::rule_grids(two_by_two(full + "  rule: if a is lo and b is lo then y is o\n")).empty());  // a cell twice
  CHECK(fuzzy::plot::rule_grids(two_by_two("  rule: if a is lo and b is lo then y is z\n  rule: if a is lo and b is hi then y is o\n"
                                           "  rule: if a is hi and b is lo then y is o\n")).empty());  // fewer than 4 rules
  CHECK(fuzzy::plot::rule_grids(two_by_two("  rule: if a is lo and b is lo then y is z\n  rule: if a is lo and b is hi then y is o\n"
                                           "  rule: if a is hi and b is lo then y is o\n  rule: if a is hi and b is not hi then y is z\n"))
            .empty());  // a hedged rule is no cell: 3 plain rules
}
