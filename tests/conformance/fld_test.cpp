// Each of fuzzylite's shipped examples reproduces its .fld, every row, to the
// nine decimals the table prints.
//
// fuzzylite's FldExporter wrote those tables from inputs it computed, not from
// the printed ones: with n inputs it takes r = 1023 (one input) or
// floor(1024^(1/n)) - 1 steps and x = low + k · (high - low) / r, the last input
// varying fastest, all rows through one engine in order (fuzzylite/src/imex/
// FldExporter.cpp, v6.0). The test rebuilds those exact inputs from the
// printed ones (and checks that they print the same) before evaluating.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "examples.hpp"
#include "fuzzy/engine/inference.hpp"

namespace {

/// As fuzzylite's Op::str prints with 9 decimals: nan, inf, -inf, and any value
/// within 1e-9 of 0 as 0.
std::string printed(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0.0 || std::abs(x) < 1e-9) return "0.000000000";
  return fmt::format("{:.9f}", x);
}

/// Evaluates `system` on the .fld's rows in order; the rows whose outputs do not print as fuzzylite printed them.
std::size_t mismatches_with_table(const fuzzy::System& system, const std::filesystem::path& fll) {
  {
    {
      std::istringstream table(conformance::text_of(std::filesystem::path(fll).replace_extension(".fld")));
      std::string line;
      std::getline(table, line);  // the header: inputs then outputs
      const std::size_t n = system.inputs.size();
      const double steps = n == 1 ? 1023.0 : std::floor(std::pow(1024.0, 1.0 / static_cast<double>(n))) - 1;
      fuzzy::SystemState state = fuzzy::initial_state(system);
      std::size_t rows = 0, mismatches = 0;
      std::vector<double> x(n);
      while (std::getline(table, line)) {
        if (line.empty()) continue;
        std::istringstream cells(line);
        std::vector<std::string> cell;
        for (std::string c; cells >> c;) cell.push_back(c);
        REQUIRE(cell.size() == n + system.outputs.size());
        for (std::size_t i = 0; i < n; ++i) {
          const double low = system.inputs[i].low, range = system.inputs[i].high - low;
          const double k = std::round((std::stod(cell[i]) - low) * steps / range);
          x[i] = low + k * range / steps;
          REQUIRE(printed(x[i]) == cell[i]);
        }
        const auto y = fuzzy::evaluate(system, x, state);
        for (std::size_t o = 0; o < y.size(); ++o) {
          if (printed(y[o]) == cell[n + o]) continue;
          ++mismatches;
          UNSCOPED_INFO(fmt::format("row {}: {} = {} (fuzzylite printed {})", rows + 1, system.outputs[o].name, y[o], cell[n + o]));
        }
        ++rows;
      }
      CHECK(rows == 1024);
      return mismatches;
    }
  }
}

}  // namespace

TEST_CASE("fuzzylite's shipped examples reproduce their .fld at every row", "[conformance][fld]") {
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(fll);
      CHECK(mismatches_with_table(system, fll) == 0);
    }
  }
}

TEST_CASE("fuzzylite's shipped examples imported as .fuzzy files reproduce their .fld at every row", "[conformance][fld][import]") {
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const fuzzy::System imported = conformance::imported(conformance::read_system(fll));
      CHECK(mismatches_with_table(imported, fll) == 0);
    }
  }
}
