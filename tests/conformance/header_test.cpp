// The headers `fuzzc compile` writes for fuzzylite's 18 shipped examples and
// for made-up engines with every feature it compiles (both generated at build
// time, tests/conformance/CMakeLists.txt) give the interpreter's outputs and
// fuzzylite 6's own bit for bit: one evaluation at a time in a stream, and in
// the batch form on independent streams; on each example's .fld grid and on
// probe points at and around every number of its terms.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <memory>
#include <regex>
#include <sstream>

#include "engines.hpp"
#include "examples.hpp"
#include "fld_grid.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/system_program.hpp"
#include "header_check.hpp"

using conformance::check_header;
using conformance::runner;

TEST_CASE("the header fuzzc compiles from each of fuzzylite's examples gives the interpreter's and fuzzylite's outputs bit for bit",
          "[conformance][header]") {
  std::mt19937 rng(4);
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(fll);
      std::unique_ptr<conformance::HeaderRunner> holder;
      auto points = conformance::fld_grid(system);
      const auto probes = conformance::probe_points(system, 2000, rng);
      points.insert(points.end(), probes.begin(), probes.end());
      const auto [finite, outputs] = check_header(system, conformance::text_of(fll), runner(name, holder), points);
      CHECK(finite > outputs / 2);
    }
  }
}

TEST_CASE("the header fuzzc compiles from made-up engines with every feature it compiles agrees with the interpreter and fuzzylite",
          "[conformance][header]") {
  std::mt19937 rng(5);
  std::size_t finite = 0, outputs = 0;
  for (int e = 0; e < FUZZC_MADE_ENGINES; ++e) {
    const std::string name = fmt::format("made/made_{}.fll", e);
    INFO(name);  // one loop, no sections: the count below is over all of them
    const std::filesystem::path fll = std::filesystem::path(FUZZC_MADE_ENGINES_DIR) / fmt::format("made_{}.fll", e);
    const fuzzy::System system = conformance::read_system(fll);
    std::unique_ptr<conformance::HeaderRunner> holder;
    const auto counts = check_header(system, conformance::text_of(fll), runner(name, holder), conformance::probe_points(system, 3000, rng));
    finite += counts.first;
    outputs += counts.second;
  }
  INFO(finite << " of " << outputs << " outputs are numbers");
  CHECK(finite > outputs / 2);
}

TEST_CASE("the header fuzzc compiles from engines written for one construct each agrees with the interpreter and fuzzylite",
          "[conformance][header]") {
  std::mt19937 rng(7);
  for (const auto& entry : std::filesystem::directory_iterator(FUZZC_WRITTEN_ENGINES_DIR)) {
    if (entry.path().extension() != ".fll") continue;
    const std::string name = "written/" + entry.path().filename().string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(entry.path());
      std::unique_ptr<conformance::HeaderRunner> holder;
      const auto [finite, outputs] = check_header(system, conformance::text_of(entry.path()), runner(name, holder), conformance::probe_points(system, 3000, rng));
      CHECK(finite > outputs / 2);
    }
  }
}

// The header test above checks that these terms' bits are fuzzylite's; this one that the
// cheaper forms are taken where they are exact, so that a check that misses them fails.
TEST_CASE("a triangle or trapezoid multiplies by its widths' reciprocals only where they are powers of two, and drops widths of 1",
          "[conformance][header]") {
  const fuzzy::System system = conformance::read_system(std::filesystem::path(FUZZC_WRITTEN_ENGINES_DIR) / "term_widths.fll");
  // The term (one call) or the two terms side by side (one evaluation), as the call's comment
  // names them, and the form in a double header and in a float header.
  const auto [terms, in_double, in_float] = GENERATE(table<std::string, std::string, std::string>({
      {"X is unit", "one", "one"},                          // 1 and 1
      {"X is halves", "power_of_two", "power_of_two"},      // 0.5 and 2
      {"unit and halves", "power_of_two", "power_of_two"},
      {"X is open_left", "one", "one"},                     // an infinite foot's side is 1 / 1
      {"X is uneven", "any", "any"},                        // 1 and 3
      {"open_left and uneven", "any", "any"},
      {"X is eighth", "power_of_two", "power_of_two"},      // 1 and 0.125
      {"X is huge_foot", "any", "power_of_two"},            // 1e39 and 2; in float -inf's 1 and 2
      {"eighth and huge_foot", "any", "power_of_two"},
      {"X is open_right", "power_of_two", "power_of_two"},  // 2 and the infinite foot's 1
      {"X is quarter", "power_of_two", "power_of_two"},     // 0.25 and 1
      {"open_right and quarter", "power_of_two", "power_of_two"},
      {"X is unit_sides", "one", "one"},
      {"X is thirds", "any", "any"},
      {"unit_sides and thirds", "any", "any"},
      {"X is flat_left", "any", "any"},                     // a width of 0
  }));
  for (const std::string scalar : {"double", "float"}) {
    const std::string header = fuzzy::generate_header(fuzzy::compile(system), fuzzy::CodegenOptions{"", scalar, "test"});
    const std::string& divisor = scalar == "double" ? in_double : in_float;
    INFO(scalar << ": " << terms);
    std::size_t calls = 0;
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) {
      if (!line.ends_with("  // " + terms)) continue;
      ++calls;
      CHECK_THAT(line, Catch::Matchers::Contains(fmt::format("<O, divisor::{}>(", divisor)));
      CHECK_THAT(line, !Catch::Matchers::Contains("inf.0"));  // a number beyond float's range is written -inf
    }
    CHECK(calls == 1);
  }
}

// The header test above checks the bits; this one that the rules run side by side where no
// three of them fire together, and only there, so that a check that misses either fails.
TEST_CASE("one evaluation runs a weighted average's rules side by side only where no three of them fire together", "[conformance][header]") {
  const auto [file, output, in_lanes] = GENERATE(table<std::string, std::string, bool>({
      {"written/rule_lanes.fll", "Shoulders", true},     // trapezoids no three above 0 at a point, Linear over both inputs
      {"written/rule_lanes.fll", "Overlapping", false},  // three triangles above 0 at once
      {"written/rule_lanes.fll", "Steep", false},        // a foot within the tolerance of its plateau: three fire at -5e-7
      {"written/rule_lanes.fll", "Signed", true},        // two rules: never three
      {"takagi-sugeno/octave/cubic_approximator.fll", "ApproxXCubed", true},
      {"takagi-sugeno/approximation.fll", "outputFx", true},
      {"takagi-sugeno/SimpleDimmer.fll", "Power", true},
      {"takagi-sugeno/ObstacleAvoidance.fll", "tsSteer", false},                // Ramp terms: no support known
      {"takagi-sugeno/octave/heart_disease_risk.fll", "HeartDiseaseRisk", false},  // degrees of two inputs
  }));
  const std::filesystem::path path = file.starts_with("written/") ? std::filesystem::path(FUZZC_WRITTEN_ENGINES_DIR) / file.substr(8)
                                                                  : std::filesystem::path(FUZZYLITE_EXAMPLES_DIR) / file;
  const fuzzy::SystemProgram program = fuzzy::compile(conformance::read_system(path));
  for (const std::string scalar : {"double", "float"}) {
    const std::string header = fuzzy::generate_header(program, fuzzy::CodegenOptions{"", scalar, "test"});
    INFO(file << ", " << output << ", " << scalar);
    const std::regex call("\n  // " + output + "'s [0-9]+ rules side by side in one evaluation\n");
    CHECK(std::regex_search(header, call) == in_lanes);
  }
}

TEST_CASE("the header fuzzc compiles from each of Octave's toolkit examples (.fis) gives the interpreter's outputs bit for bit",
          "[conformance][header][fis]") {
  if (FUZZC_TOOLKIT_EXAMPLES == 0) {
    WARN("Octave's fuzzy-logic-toolkit was not installed when this was built: no .fis headers checked");
    return;
  }
  std::mt19937 rng(6);
  for (const auto& entry : std::filesystem::directory_iterator(FUZZC_OCTAVE_TOOLKIT_DIR)) {
    if (entry.path().extension() != ".fis") continue;
    const std::string name = "fis/" + entry.path().filename().string();
    SECTION(name) {
      const fuzzy::dsl::Source source{entry.path().string(), conformance::text_of(entry.path())};
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::read_fis(source, diagnostics);
      REQUIRE(system.has_value());
      std::unique_ptr<conformance::HeaderRunner> holder;
      const auto [finite, outputs] = check_header(*system, "", runner(name, holder), conformance::probe_points(*system, 3000, rng));
      CHECK(finite > outputs / 2);
    }
  }
}

TEST_CASE("every generated header is registered", "[conformance][header]") {
  // Each system's C++ header and its C99 header (c_header_test.cpp), in double and, for the examples, in float;
  // and the fixed-point C99 headers (fixed_header_test.cpp).
  const std::size_t systems = conformance::shipped_examples().size() + FUZZC_MADE_ENGINES + FUZZC_WRITTEN_ENGINES + FUZZC_TOOLKIT_EXAMPLES;
  CHECK(conformance::header_runners().size() == 2 * (systems + FUZZC_FLOAT_HEADERS) + FUZZC_FIXED_HEADERS);
}
