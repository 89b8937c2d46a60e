// The flat IR of a System (fuzzy/engine/system_program.hpp) computes what the
// interpreter computes, bit for bit: fuzzylite's shipped examples on their
// .fld grids and on probe points, and made-up engines with every FLL feature.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "engines.hpp"
#include "examples.hpp"
#include "fld_grid.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace {

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

struct Tally {
  std::size_t outputs = 0, finite = 0, differing = 0;
  std::string first;
};

/// Both evaluations on `points` in order, each with its own state.
void compare(const fuzzy::System& system, const std::vector<std::vector<double>>& points, Tally& tally) {
  const fuzzy::SystemProgram program = fuzzy::compile(system);
  fuzzy::SystemState state = fuzzy::initial_state(system);
  fuzzy::ProgramState compiled = fuzzy::initial_state(program);
  std::vector<double> slots;
  for (const auto& x : points) {
    const auto expected = fuzzy::evaluate(system, x, state);
    fuzzy::evaluate(program, x, compiled, slots);
    for (std::size_t o = 0; o < expected.size(); ++o) {
      ++tally.outputs;
      if (std::isfinite(expected[o])) ++tally.finite;
      if (same(expected[o], compiled.values[o])) continue;
      if (tally.differing++ == 0)
        tally.first = fmt::format("{} at ({}): {} = {:.17g}, compiled {:.17g}", system.source, fmt::join(x, ", "), system.outputs[o].name,
                                  expected[o], compiled.values[o]);
    }
  }
}


}  // namespace

TEST_CASE("the flat IR of each of fuzzylite's shipped examples gives the interpreter's outputs bit for bit", "[conformance][compiled]") {
  std::mt19937 rng(1215);
  for (const auto& fll : conformance::shipped_examples()) {
    SECTION(std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string()) {
      const fuzzy::System system = conformance::read_system(fll);
      Tally tally;
      compare(system, conformance::fld_grid(system), tally);
      compare(system, conformance::probe_points(system, 2000, rng), tally);
      INFO(tally.first);
      CHECK(tally.differing == 0);
      CHECK(tally.finite > tally.outputs / 2);
    }
  }
}

TEST_CASE("the flat IR of made-up engines with every FLL feature gives the interpreter's outputs bit for bit", "[conformance][compiled]") {
  conformance::EngineMaker maker(20261216);
  std::mt19937 rng(8);
  Tally tally;
  for (int e = 0; e < 1000; ++e) {
    const std::string text = maker.make();
    const fuzzy::System system = conformance::read_system_text(text, fmt::format("made{}.fll", e));
    compare(system, conformance::probe_points(system, 200, rng), tally);
  }
  INFO(tally.first);
  CHECK(tally.differing == 0);
  CHECK(tally.finite > tally.outputs / 2);
}
