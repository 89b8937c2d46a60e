#include "examples.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/import.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace conformance {

std::vector<std::filesystem::path> shipped_examples() {
  namespace fs = std::filesystem;
  const fs::path root = FUZZYLITE_EXAMPLES_DIR;
  INFO("fuzzylite's examples come with Debian's package fuzzylite, in " << root);
  REQUIRE(fs::is_directory(root));
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".fll" || p.string().find("/original/") != std::string::npos) continue;
    if (fs::exists(fs::path(p).replace_extension(".fld"))) out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  REQUIRE(out.size() == 18);
  return out;
}

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

fuzzy::System read_system(const std::filesystem::path& fll) { return read_system_text(text_of(fll), fll.string()); }

fuzzy::System read_system_text(const std::string& text, const std::string& name) {
  const fuzzy::dsl::Source source{name, text};
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::read_fll(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());
  return std::move(*system);
}

fuzzy::System imported(const fuzzy::System& system) {
  const std::string text = fuzzy::dsl::to_fuzzy(system);
  const fuzzy::dsl::Source source{system.source + ".fuzzy", text};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto tree = fuzzy::dsl::parse(source, diagnostics);
  auto back = tree ? fuzzy::dsl::lower_system(*tree, source, diagnostics) : std::nullopt;
  INFO(text);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(back.has_value());
  CHECK(fuzzy::dsl::formatted(*tree, source) == text);
  CHECK(fuzzy::same_meaning(*back, system));
  return std::move(*back);
}

}  // namespace conformance
