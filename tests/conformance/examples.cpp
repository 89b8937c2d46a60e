#include "examples.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "fuzzy/dsl/fll.hpp"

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

}  // namespace conformance
