// The parser's catalogue: every file under cases/good must load, every file
// under cases/bad must not, and each file lists, in '# expect: ' comments, the
// errors and warnings it must produce (line:column: severity: message), in order.
// cases/fll_bad holds the same for FLL files read by fuzzc's FLL reader,
// cases/fis_bad for FIS files read by its FIS reader.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fmt/format.h>

#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/import.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/export.hpp"

namespace {

namespace fs = std::filesystem;
using fuzzy::dsl::Severity;

std::vector<std::string> cases(const std::string& folder, const std::string& extension = ".fuzzy") {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(FUZZC_CASES_DIR) / folder))
    if (entry.path().extension() == extension) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> expected_in(const std::string& text) {
  static constexpr std::string_view marker = "# expect: ";
  std::vector<std::string> out;
  for (std::size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    const auto begin = at + marker.size();
    auto end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    if (text[end - 1] == '\r') --end;
    out.push_back(text.substr(begin, end - begin));
  }
  return out;
}

std::vector<std::string> reported(const fuzzy::dsl::Diagnostics& diagnostics) {
  static constexpr std::string_view names[] = {"error", "warning", "note"};
  std::vector<std::string> out;
  for (const auto& d : diagnostics.items()) {
    if (d.severity == Severity::note) continue;
    const auto severity = names[static_cast<std::size_t>(d.severity)];
    out.push_back(d.position.line == 0 ? fmt::format("{}: {}", severity, d.message)
                                       : fmt::format("{}:{}: {}: {}", d.position.line, d.position.column, severity, d.message));
  }
  return out;
}

void check_case(const std::string& path, bool must_load) {
  const auto source = fuzzy::dsl::read_source(path);
  fuzzy::dsl::Diagnostics diagnostics;
  const auto model = fuzzy::dsl::load_system(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  CHECK(model.has_value() == must_load);
  CHECK(reported(diagnostics) == expected_in(source.text));
}

/// A broken file `load` must refuse, with exactly the errors its '# expect: ' lines list.
template <class Load>
void check_refused(const std::string& path, Load load) {
  const auto source = fuzzy::dsl::read_source(path);
  REQUIRE_FALSE(expected_in(source.text).empty());
  fuzzy::dsl::Diagnostics diagnostics;
  const auto loaded = load(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  CHECK_FALSE(loaded.has_value());
  CHECK(reported(diagnostics) == expected_in(source.text));
}

/// The system's export (FIS or FLL) reads back, with the format's own reader, to the same system.
template <class Export, class Read>
void check_exports_to_same(const fuzzy::System& system, const std::string& name, Export write, Read read) {
  const fuzzy::dsl::Source exported{name, write(system)};
  fuzzy::dsl::Diagnostics again;
  const auto back = read(exported, again);
  INFO(fuzzy::dsl::format(exported, again) << exported.text);
  REQUIRE(back.has_value());
  CHECK(fuzzy::same_meaning(*back, system));
}

void check_exports_to_same_fis(const fuzzy::System& system) { check_exports_to_same(
    system, "exported.fis", [](const fuzzy::System& s) { return fuzzy::export_fis(s); }, fuzzy::dsl::read_fis); }

}  // namespace

TEST_CASE("valid files load, with exactly the warnings they list", "[dsl][cases]") {
  const auto files = cases("good");
  REQUIRE(files.size() >= 5);
  for (const auto& path : files) {
    DYNAMIC_SECTION(fs::path(path).filename().string()) { check_case(path, true); }
  }
}

TEST_CASE("broken files are refused, each with its message, line and column", "[dsl][cases]") {
  const auto files = cases("bad");
  REQUIRE(files.size() >= 25);
  for (const auto& path : files) {
    DYNAMIC_SECTION(fs::path(path).filename().string()) {
      REQUIRE_FALSE(expected_in(fuzzy::dsl::read_source(path).text).empty());
      check_case(path, false);
    }
  }
}

TEST_CASE("broken FLL files are refused, each with its message, line and column", "[dsl][cases][fll]") {
  const auto files = cases("fll_bad", ".fll");
  REQUIRE(files.size() >= 30);
  for (const auto& path : files)
    DYNAMIC_SECTION(fs::path(path).filename().string()) { check_refused(path, fuzzy::dsl::read_fll); }
}

TEST_CASE("broken FIS files are refused, each with its message, line and column", "[dsl][cases][fis]") {
  const auto files = cases("fis_bad", ".fis");
  REQUIRE(files.size() >= 30);
  for (const auto& path : files)
    DYNAMIC_SECTION(fs::path(path).filename().string()) { check_refused(path, fuzzy::dsl::read_fis); }
}

TEST_CASE("broken files under semantics fuzzylite are refused, each with its message, line and column", "[dsl][cases][fuzzylite]") {
  const auto files = cases("fuzzylite_bad");
  REQUIRE(files.size() >= 10);
  for (const auto& path : files)
    DYNAMIC_SECTION(fs::path(path).filename().string()) { check_refused(path, fuzzy::dsl::load_system); }
}

TEST_CASE("files under semantics matlab refuse what a FIS cannot hold, each at its place", "[dsl][cases][matlab]") {
  const auto files = cases("matlab_bad");
  REQUIRE(files.size() >= 15);
  for (const auto& path : files)
    DYNAMIC_SECTION(fs::path(path).filename().string()) { check_refused(path, fuzzy::dsl::load_system); }
}

TEST_CASE("files under semantics matlab read, and export to a FIS that reads back to the same system", "[dsl][cases][matlab]") {
  for (const auto& path : cases("matlab_good")) {
    DYNAMIC_SECTION(fs::path(path).filename().string()) {
      const auto source = fuzzy::dsl::read_source(path);
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::load_system(source, diagnostics);
      INFO(fuzzy::dsl::format(source, diagnostics));
      REQUIRE(system.has_value());
      CHECK(reported(diagnostics) == expected_in(source.text));  // its warnings, as its '# expect: ' lines list them
      check_exports_to_same_fis(*system);
    }
  }
}

TEST_CASE("FIS files that read, import to a .fuzzy file and export to a FIS of the same meaning", "[dsl][cases][fis][import]") {
  // Kept from fuzzing (tests/fuzz/fuzz_fis.cpp) and other edge cases.
  for (const auto& path : cases("fis_good", ".fis")) {
    DYNAMIC_SECTION(fs::path(path).filename().string()) {
      const auto source = fuzzy::dsl::read_source(path);
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::read_fis(source, diagnostics);
      INFO(fuzzy::dsl::format(source, diagnostics));
      REQUIRE(system.has_value());
      (void)fuzzy::dsl::to_fuzzy(*system);  // checks its own result
      check_exports_to_same_fis(*system);
    }
  }
}

TEST_CASE("FLL files that read, and import to a .fuzzy file and export to an FLL file of the same meaning", "[dsl][cases][fll][import]") {
  // Kept from fuzzing (tests/fuzz/fuzz_fll.cpp) and other edge cases.
  for (const auto& path : cases("fll_good", ".fll")) {
    DYNAMIC_SECTION(fs::path(path).filename().string()) {
      const auto source = fuzzy::dsl::read_source(path);
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::read_fll(source, diagnostics);
      INFO(fuzzy::dsl::format(source, diagnostics));
      REQUIRE(system.has_value());
      const fuzzy::dsl::Source imported{"imported.fuzzy", fuzzy::dsl::to_fuzzy(*system)};
      fuzzy::dsl::Diagnostics again;
      const auto back = fuzzy::dsl::load_system(imported, again);
      INFO(imported.text);
      REQUIRE(back.has_value());
      CHECK(fuzzy::same_meaning(*back, *system));
      // fuzzylite reads a formula only after the variables it names: the export keeps such an order.
      check_exports_to_same(
          *system, "exported.fll", [](const fuzzy::System& s) { return fuzzy::export_fll(s); }, fuzzy::dsl::read_fll);
    }
  }
}

TEST_CASE("inputs with no text to hold a comment", "[dsl][cases]") {
  const auto [text, expected] = GENERATE(table<std::string, std::string>({
      {"", "1:1: error: a .fuzzy file starts with 'system NAME'"},
      {"\xEF\xBB\xBF", "1:4: error: a .fuzzy file starts with 'system NAME'"},
      {std::string("\x00\x01\xff\xfe", 4), "1:1: error: a .fuzzy file starts with 'system NAME'"},
      {"system s\n\xff\xfe garbage", "2:1: error: expected a declaration: input, output, map, if, conjunction, aggregation or defuzzifier"},
      {"system", "1:7: error: expected the system's name after 'system'"},
  }));
  fuzzy::dsl::Diagnostics diagnostics;
  CHECK_FALSE(fuzzy::dsl::load_system({"raw.fuzzy", text}, diagnostics).has_value());
  CHECK(reported(diagnostics) == std::vector<std::string>{expected});
}
