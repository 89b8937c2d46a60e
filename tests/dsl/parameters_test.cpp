// A file's numbers as parameters: what each literal sets, which a target
// names, and the file rewritten with new numbers and nothing else changed.

#include <catch2/catch.hpp>

#include "fuzzy/dsl/parameters.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "../support.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"

using fuzzy::dsl::NumberSite;

namespace {

const std::string text = R"(system s

input a range -1 .. 1 {  # the range counts
  N = shoulder_left(-1, 0)
  P = shoulder_right(0, 1)
}

output y { lo = -2  hi = 2.5 }

if a is N then y is lo
if a is P then y is hi
)";

const fuzzy::dsl::Source source{"s.fuzzy", text};

std::vector<NumberSite> sites() {
  fuzzy::dsl::Diagnostics diagnostics;
  const auto file = fuzzy::dsl::parse(source, diagnostics);
  REQUIRE(file.has_value());
  return fuzzy::dsl::number_sites(*file);
}

}  // namespace

TEST_CASE("every range end, breakpoint and singleton is a site, in source order", "[parameters]") {
  const auto s = sites();
  REQUIRE(s.size() == 8);
  using K = NumberSite::Kind;
  CHECK((s[0].kind == K::range_end && s[0].variable == "a" && s[0].number.text == "-1"));
  CHECK((s[2].kind == K::breakpoint && s[2].term == "N" && s[2].number.text == "-1"));
  CHECK((s[7].kind == K::singleton && s[7].variable == "y" && s[7].term == "hi" && s[7].number.value == 2.5));
  for (std::size_t i = 1; i < s.size(); ++i) CHECK(s[i - 1].number.position.byte < s[i].number.position.byte);
}

TEST_CASE("a target names a variable's numbers or one term's", "[parameters]") {
  const auto s = sites();
  using Named = std::vector<std::size_t>;
  CHECK(fuzzy::dsl::sites_named(s, "a") == Named{0, 1, 2, 3, 4, 5});
  CHECK(fuzzy::dsl::sites_named(s, "a.P") == Named{4, 5});
  CHECK(fuzzy::dsl::sites_named(s, "y.lo") == Named{6});
  CHECK(fuzzy::dsl::sites_named(s, "?.*") == Named{2, 3, 4, 5, 6, 7});  // range ends belong to no term
  CHECK(fuzzy::dsl::sites_named(s, "y.?o") == Named{6});
  CHECK(fuzzy::dsl::sites_named(s, "b").empty());
  CHECK(fuzzy::dsl::sites_named(s, "a.Z").empty());
}

TEST_CASE("numbers are written rounded, as the shortest text that reads back", "[parameters]") {
  using row = std::tuple<double, int, std::string>;
  const auto [value, digits, written] = GENERATE(table<double, int, std::string>({
      row{0.011 * 11.606, 3, "0.128"}, row{-0.9 * 4.0032, 3, "-3.6"}, row{24.0, 3, "24"}, row{0.0, 3, "0"}, row{1.0 / 3, 17, "0.3333333333333333"},
  }));
  CHECK(fuzzy::dsl::rounded_text(value, digits) == written);
}

TEST_CASE("the file rewritten with new numbers keeps every other byte", "[parameters]") {
  const auto s = sites();
  std::vector<std::string> texts;
  for (const auto& site : s) texts.push_back(site.number.text);
  CHECK(fuzzy::dsl::with_numbers(source, s, texts) == text);

  for (const std::size_t i : fuzzy::dsl::sites_named(s, "a")) texts[i] = fuzzy::dsl::rounded_text(s[i].number.value * 0.25, 3);
  texts[7] = std::string("3");  // (not the char*: GCC 12 warns, wrongly, in its replace)
  const std::string tuned = fuzzy::dsl::with_numbers(source, s, texts);
  CHECK(tuned.find("input a range -0.25 .. 0.25 {  # the range counts\n  N = shoulder_left(-0.25, 0)\n") != std::string::npos);
  CHECK(tuned.find("output y { lo = -2  hi = 3 }") != std::string::npos);
  const auto model = test::system_from(tuned);
  CHECK(fuzzy::fuzzc_shape(model.inputs[0].terms[1]).breakpoints == std::vector<double>{0, 0.25});
  CHECK(model.outputs[0].terms[1].parameters == std::vector<double>{3});
}
