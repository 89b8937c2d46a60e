// Inputs no one writes by hand: huge, long-lined or odd-byted files load, or
// fail with a located error, without crashing or taking long.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace {

struct Outcome {
  bool loaded;
  std::vector<fuzzy::dsl::Diagnostic> errors;
};

Outcome load(const std::string& text) {
  fuzzy::dsl::Diagnostics diagnostics;
  const auto model = fuzzy::dsl::load_system({"stress.fuzzy", text}, diagnostics);
  std::vector<fuzzy::dsl::Diagnostic> errors;
  for (const auto& d : diagnostics.items())
    if (d.severity == fuzzy::dsl::Severity::error) errors.push_back(d);
  return {model.has_value(), errors};
}

/// A square rule map of n x n cells (n² rules) on two inputs of n triangles.
std::string square_map(int n) {
  std::string text = "system big\n";
  for (const char* v : {"a", "b"}) {
    text += fmt::format("input {} {{\n", v);
    for (int i = 0; i < n; ++i) text += fmt::format("  T{} = triangle({}, {}, {})\n", i, i - 1, i, i + 1);
    text += "}\n";
  }
  text += "output y { LO = -1  HI = 1 }\nmap y {\n  a \\ b :";
  for (int i = 0; i < n; ++i) text += fmt::format(" T{}", i);
  text += "\n";
  for (int r = 0; r < n; ++r) {
    text += fmt::format("  T{} :", r);
    for (int c = 0; c < n; ++c) text += (r + c) % 3 ? " HI" : " LO";
    text += "\n";
  }
  return text + "}\n";
}

}  // namespace

TEST_CASE("a map of 10^5 rules loads, and formats to itself", "[dsl][stress]") {
  const std::string text = square_map(317);  // 100,489 rules
  const auto outcome = load(text);
  CHECK(outcome.loaded);
  CHECK(outcome.errors.empty());

  const fuzzy::dsl::Source source{"stress.fuzzy", text};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto file = fuzzy::dsl::parse(source, diagnostics);
  REQUIRE(file.has_value());
  const fuzzy::dsl::Source once{"stress.fuzzy", fuzzy::dsl::formatted(*file, source)};
  const auto again = fuzzy::dsl::parse(once, diagnostics);
  REQUIRE(again.has_value());
  CHECK(fuzzy::dsl::formatted(*again, once) == once.text);
}

TEST_CASE("10^5 nested brackets are one located error: the grammar does not recurse", "[dsl][stress]") {
  const auto parentheses = load("system s\ninput a { X = triangle" + std::string(100'000, '(') + "\n");
  REQUIRE(parentheses.errors.size() == 1);
  CHECK(parentheses.errors[0].position.line == 2);
  CHECK(parentheses.errors[0].position.column == 24);
  CHECK(parentheses.errors[0].message == "expected a breakpoint (a number) or ')' after '('");
  const auto braces = load("system s\ninput a " + std::string(100'000, '{') + "\n");
  REQUIRE(braces.errors.size() == 1);
  CHECK(braces.errors[0].position.column == 10);
}

TEST_CASE("a row of 10^5 cells is one located error", "[dsl][stress]") {
  std::string text = "system s\ninput a { X = triangle(0, 1, 2) }\ninput b { X = triangle(0, 1, 2) }\noutput y { P = 1 }\nmap y {\n  a \\ b : X\n  X :";
  for (int i = 0; i < 100'000; ++i) text += " P";
  text += "\n}\n";
  const auto outcome = load(text);
  CHECK_FALSE(outcome.loaded);
  REQUIRE(outcome.errors.size() == 1);
  CHECK(outcome.errors[0].position.line == 7);
  CHECK(outcome.errors[0].position.column == 9);  // the second cell, where the row outgrows the header
  CHECK(outcome.errors[0].message == "row 'X' has 100000 cells but the header has 1 column");
}

TEST_CASE("a megabyte-long comment line and non-UTF-8 bytes in comments are fine", "[dsl][stress]") {
  const std::string text = "# " + std::string(1 << 20, 'x') + "\nsystem s  # caf\xe9 \xff\xfe\ninput a { X = triangle(0, 1, 2) }\noutput y { P = 1 }\nif a is X then y is P\n";
  const auto outcome = load(text);
  CHECK(outcome.loaded);
}

TEST_CASE("non-UTF-8 bytes in a name are a syntax error at that byte", "[dsl][stress]") {
  const auto outcome = load("system s\ninput caf\xe9 { X = triangle(0, 1, 2) }\n");
  CHECK_FALSE(outcome.loaded);
  REQUIRE(outcome.errors.size() == 1);
  CHECK(outcome.errors[0].position.line == 2);
  CHECK(outcome.errors[0].position.column == 10);
}

TEST_CASE("a name of 10^5 characters is just a long name", "[dsl][stress]") {
  const std::string name(100'000, 'n');
  const auto outcome = load(fmt::format("system s\ninput {0} {{ X = triangle(0, 1, 2) }}\noutput y {{ P = 1 }}\nif {0} is X then y is P\n", name));
  CHECK(outcome.loaded);
}
