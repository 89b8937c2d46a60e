// fuzzylite 6 (the `fuzzylite` command, Debian's package) evaluating our FLL
// export gives fuzzc's outputs within 1e-5 on 2000 points, and the thesis's
// (the Anexo B oracle) too. Skipped, with a message, where the command is absent.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../points.hpp"
#include "../support.hpp"
#include "anexo_b.hpp"
#include "fuzzy/engine/export.hpp"

TEST_CASE("fuzzylite running the FLL export agrees with fuzzc and with Anexo B", "[export][fll]") {
  if (std::system("command -v fuzzylite > /dev/null 2>&1") != 0) {
    WARN("the fuzzylite command is not installed (Debian: apt-get install fuzzylite): FLL interop not checked");
    return;
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("fuzzc_fll_{}", ::getpid());
  fs::create_directories(dir);
  const auto model = test::segway_system();
  std::ofstream(dir / "segway.fll") << fuzzy::export_fll(model);
  // fuzzylite compares with a 1e-6 tolerance: within it of a vertex it takes a
  // triangle as 1 (at phi3 = 6.4e-7 that moves the voltage by 0.9 mV). That is
  // fuzzylite's arithmetic, not the export's meaning, so the points keep 1e-5
  // away from every breakpoint (-L, 0, L).
  std::vector<std::vector<double>> points;
  for (const auto& x : test::random_points(4000, 31)) {
    bool clear = true;
    for (std::size_t i = 0; i < 5; ++i)
      for (const double b : {-test::segway_limits[i], 0.0, test::segway_limits[i]}) clear = clear && std::abs(x[i] - b) > 1e-5;
    if (clear && points.size() < 2000) points.push_back(x);
  }
  REQUIRE(points.size() == 2000);
  {
    std::ofstream in(dir / "in.fld");
    for (const auto& x : points) in << fmt::format("{} {} {} {} {}\n", x[0], x[1], x[2], x[3], x[4]);
  }
  const std::string command = fmt::format("fuzzylite -i '{0}/segway.fll' -of fld -o '{0}/out.fld' -d '{0}/in.fld' -dheader false -dinputs false -decimals 17",
                                          dir.string());
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream out(dir / "out.fld");
  test::Reference reference(model);
  const auto& trace = reference.trace();
  double worst = 0, worst_thesis = 0;
  std::size_t worst_row = 0;
  std::size_t rows = 0;
  for (std::string line; std::getline(out, line) && rows < points.size(); ++rows) {
    std::istringstream values(line);
    double right = 0, left = 0;
    values >> right >> left;
    reference(points[rows]);
    const auto thesis = oracle::anexo_b({points[rows][0], points[rows][1], points[rows][2], points[rows][3], points[rows][4]});
    const double gap = std::max(std::abs(right - trace.outputs[0]), std::abs(left - trace.outputs[1]));
    if (gap > worst) worst = gap, worst_row = rows;
    worst_thesis = std::max({worst_thesis, std::abs(right - thesis.outputd), std::abs(left - thesis.outpute)});
  }
  fs::remove_all(dir);
  CHECK(rows == points.size());
  INFO("largest difference from fuzzc " << worst << " at (" << fmt::format("{}", fmt::join(points[worst_row], ", "))
                                         << "), from Anexo B " << worst_thesis);
  CHECK(worst <= 1e-5);
  CHECK(worst_thesis <= 1e-5);
}
