#pragma once
// Running Octave's fuzzy-logic-toolkit (Debian's octave-fuzzy-logic-toolkit)
// from a test: readfis + evalfis on many points in one Octave process.

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test {

inline constexpr std::string_view octave_command = "octave --no-gui --quiet --norc";

/// Whether Octave runs and has the toolkit; a test that needs it warns and passes otherwise.
inline bool octave_toolkit_installed() {
  static const bool installed =
      std::system(fmt::format("{} --eval 'pkg load fuzzy-logic-toolkit' > /dev/null 2>&1", octave_command).c_str()) == 0;
  return installed;
}

/// evalfis of the FIS file at `fis` on each of `points` (one value per input),
/// the outputs read back at full precision (NaN as NaN).
inline std::vector<std::vector<double>> octave_evalfis(const std::filesystem::path& fis, const std::vector<std::vector<double>>& points) {
  static std::atomic<int> runs{0};
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("fuzzc_octave_{}_{}", ::getpid(), runs++);
  std::filesystem::create_directories(dir);
  {
    std::ofstream in(dir / "in.txt");
    for (const auto& x : points) {
      for (std::size_t i = 0; i < x.size(); ++i) in << fmt::format("{}{:.17g}", i == 0 ? "" : " ", x[i]);
      in << '\n';
    }
  }
  const std::string script = fmt::format(
      "pkg load fuzzy-logic-toolkit; fis = readfis('{0}'); y = evalfis(dlmread('{1}/in.txt'), fis); "
      "dlmwrite('{1}/out.txt', y, 'delimiter', ' ', 'precision', '%.17g');",
      fis.string(), dir.string());
  const int status = std::system(fmt::format("{} --eval \"{}\" > '{}/log.txt' 2>&1", octave_command, script, dir.string()).c_str());
  std::ifstream log(dir / "log.txt");
  INFO("octave said: " << std::string(std::istreambuf_iterator<char>(log), {}));
  REQUIRE(status == 0);
  std::vector<std::vector<double>> outputs;
  std::ifstream out(dir / "out.txt");
  for (std::string line; std::getline(out, line);) {
    std::istringstream values(line);
    auto& row = outputs.emplace_back();
    // strtod, not stod: a subnormal result is a value, not an error.
    for (std::string v; values >> v;) row.push_back(std::strtod(v.c_str(), nullptr));
  }
  std::filesystem::remove_all(dir);
  REQUIRE(outputs.size() == points.size());
  return outputs;
}

}  // namespace test
