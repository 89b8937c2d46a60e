// fuzzc fmt's layout: what each construct becomes, that comments survive, and,
// over every .fuzzy file in the repository, that formatting is idempotent and
// changes nothing a file means.

#include <catch2/catch.hpp>

#include <filesystem>
#include <tuple>

#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "../support.hpp"

namespace {

namespace fs = std::filesystem;

std::string format_text(const std::string& text, const std::string& name = "test.fuzzy") {
  const fuzzy::dsl::Source source{name, text};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto file = fuzzy::dsl::parse(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(file.has_value());
  return fuzzy::dsl::formatted(*file, source);
}

/// Everything a system means (fuzzy::same_meaning), and its names and units, leaving out where its rules were written.
void require_same_meaning(const fuzzy::System& a, const fuzzy::System& b) {
  REQUIRE(a.name == b.name);
  REQUIRE(a.inputs.size() == b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) REQUIRE(a.inputs[i].unit == b.inputs[i].unit);
  REQUIRE(a.outputs.size() == b.outputs.size());
  for (std::size_t o = 0; o < a.outputs.size(); ++o) REQUIRE(a.outputs[o].unit == b.outputs[o].unit);
  REQUIRE(fuzzy::same_meaning(a, b));
}

std::vector<std::string> comment_texts(const fuzzy::dsl::ast::File& file) {
  std::vector<std::string> out;
  for (const auto& c : file.comments) out.push_back(c.text);
  return out;
}

/// Every .fuzzy file under the folders that hold them.
std::vector<std::string> repository_files() {
  std::vector<std::string> files;
  for (const char* folder : {"rules", "tests", "docs"})
    for (const auto& entry : fs::recursive_directory_iterator(test::repository_path(folder)))
      if (entry.path().extension() == ".fuzzy") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("fmt writes each construct in one layout", "[fmt]") {
  const auto [written, canonical] = GENERATE(table<std::string, std::string>({
      {"system   s", "system s\n"},
      {"system s\ninput x[ V ]range 0..1{a=triangle(0,0.5,1)}",
       "system s\ninput x [V] range 0 .. 1 { a = triangle(0, 0.5, 1) }\n"},
      // a block written over several lines: a line per source line of terms, '=' aligned when one per line
      {"system s\ninput x {\n long = shoulder_left(0, 1)\n    s = shoulder_right(0, 1) }",
       "system s\ninput x {\n  long = shoulder_left(0, 1)\n  s    = shoulder_right(0, 1)\n}\n"},
      {"system s\noutput y { a = 1 b = 2\n c = 3 }", "system s\noutput y {\n  a = 1  b = 2\n  c = 3\n}\n"},
      {"system s\noutput y {}", "system s\noutput y {}\n"},
      // the default keeps its place among the terms
      {"system s\noutput y { a = 1  default = -0.5  b = +2e3 }", "system s\noutput y { a = 1  default = -0.5  b = +2e3 }\n"},
      {"system s\nconjunction    prod", "system s\nconjunction prod\n"},
      {"system s\nif a is X\n   and b is Y then\n y is Z and w is V", "system s\nif a is X and b is Y then y is Z and w is V\n"},
      // grids: labels padded to one width, cells to the widest term of the map's outputs
      {"system s\noutput y { A = 1  LONGEST = 2 }\nmap y when c is Z { a,b\\x:N P\nN:A -\nlonger_label: - A }",
       "system s\noutput y { A = 1  LONGEST = 2 }\n"
       "map y when c is Z {\n"
       "  a, b \\ x     :  N        P\n"
       "  N            :  A        -\n"
       "  longer_label :  -        A\n"
       "}\n"},
      // blank lines: a run becomes one, none just inside braces, none at the top
      {"\n\nsystem s\n\n\n\nconjunction min\naggregation max\n\noutput y {\n\n  a = 1\n\n  b = 2\n\n}",
       "system s\n\nconjunction min\naggregation max\n\noutput y {\n  a = 1\n\n  b = 2\n}\n"},
      // a byte-order mark, CRLF line ends and trailing blanks go
      {"\xEF\xBB\xBFsystem s  \r\n# note\r\nconjunction min\r\n", "system s\n# note\nconjunction min\n"},
  }));
  CAPTURE(written);
  CHECK(format_text(written) == canonical);
}

TEST_CASE("the blanks inside a unit's brackets are layout, not unit", "[fmt]") {
  const std::string written = "system s\ninput x [ rad/s ] { a = shoulder_left(0, 1) }\noutput y [\tV] { b = 1 }\nif x is a then y is b\n";
  const auto model = test::system_from(written);
  CHECK(model.inputs[0].unit == "rad/s");
  CHECK(model.outputs[0].unit == "V");
  CHECK_THAT(format_text(written), Catch::Contains("input x [rad/s] {") && Catch::Contains("output y [V] {"));
}

TEST_CASE("fmt keeps every comment where it belongs", "[fmt]") {
  const std::string written =
      "  # leading, indented\n"
      "\n"
      "system   messy#no space\n"
      "input a[ V ]range 0..1{lo=shoulder_left(0,1) # lo\n"
      "    hi   =  shoulder_right( 0 ,\n"
      "  1 )   # hi\n"
      "  # inside, before the brace\n"
      "}\n"
      "output y{\n"
      "  neg=-1 zero=0  # two on a line\n"
      "   pos = 1\n"
      "}\n"
      "if a is lo   # first\n"
      "  # inside a rule\n"
      "  then y is neg # last of the rule\n"
      "map y when a is hi{ a\\b:lo hi  # header\n"
      "lo:neg - # row\n"
      "  hi : pos zero\n"
      "# before the brace\n"
      "}\n"
      "# last";
  // Trailing comments of adjacent lines line up; the rule, written over three
  // lines, keeps its first trailing comment and the others follow it.
  const std::string canonical =
      "# leading, indented\n"
      "\n"
      "system messy  #no space\n"
      "input a [V] range 0 .. 1 {\n"
      "  lo = shoulder_left(0, 1)   # lo\n"
      "  hi = shoulder_right(0, 1)  # hi\n"
      "  # inside, before the brace\n"
      "}\n"
      "output y {\n"
      "  neg = -1  zero = 0  # two on a line\n"
      "  pos = 1\n"
      "}\n"
      "if a is lo then y is neg  # first\n"
      "# inside a rule\n"
      "# last of the rule\n"
      "map y when a is hi {\n"
      "  a \\ b :  lo    hi  # header\n"
      "  lo    :  neg   -   # row\n"
      "  hi    :  pos   zero\n"
      "  # before the brace\n"
      "}\n"
      "# last\n";
  CHECK(format_text(written) == canonical);
  CHECK(format_text(canonical) == canonical);
}

TEST_CASE("rules/segway.fuzzy is in the canonical layout", "[fmt]") {
  const auto source = fuzzy::dsl::read_source(test::repository_path("rules/segway.fuzzy"));
  CHECK(format_text(source.text, source.name) == source.text);
}

TEST_CASE("fmt is idempotent on every .fuzzy file in the repository and keeps its meaning", "[fmt]") {
  const auto files = repository_files();
  REQUIRE(files.size() > 50);
  std::size_t formatted_files = 0;
  for (const auto& path : files) {
    CAPTURE(path);
    const auto source = fuzzy::dsl::read_source(path);
    fuzzy::dsl::Diagnostics diagnostics;
    const auto file = fuzzy::dsl::parse(source, diagnostics);
    if (!file) continue;  // syntax errors: fmt refuses, as the CLI tests check
    ++formatted_files;

    const fuzzy::dsl::Source once{path, fuzzy::dsl::formatted(*file, source)};
    fuzzy::dsl::Diagnostics again;
    const auto reparsed = fuzzy::dsl::parse(once, again);
    INFO(once.text);
    REQUIRE(reparsed.has_value());
    CHECK(fuzzy::dsl::formatted(*reparsed, once) == once.text);
    CHECK(comment_texts(*reparsed) == comment_texts(*file));

    // Same meaning: the same model, or the same errors.
    fuzzy::dsl::Diagnostics original_lowering, formatted_lowering;
    const auto original = fuzzy::dsl::lower(*file, source, original_lowering);
    const auto reformatted = fuzzy::dsl::lower(*reparsed, once, formatted_lowering);
    REQUIRE(original.has_value() == reformatted.has_value());
    CHECK(original_lowering.error_count() == formatted_lowering.error_count());
    CHECK(original_lowering.items().size() == formatted_lowering.items().size());
    if (original) require_same_meaning(*original, *reformatted);
  }
  CHECK(formatted_files >= 20);
}
