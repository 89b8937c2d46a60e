// The C99 headers `fuzzc compile --lang c` writes for the same systems as
// header_test.cpp (fuzzylite's examples, Octave's, the made-up engines and the
// engines written for one construct each), each compiled as strict C99 and
// held to the interpreter and to fuzzylite 6 bit for bit, in a stream and in
// the structure-of-arrays form, on the same kinds of points.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <memory>

#include "engines.hpp"
#include "examples.hpp"
#include "fld_grid.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "header_check.hpp"

using conformance::check_header;
using conformance::runner;

namespace {

/// The C header registered for `name` against the interpreter (and fuzzylite, given its FLL
/// text); most of its outputs are numbers, so that the comparison means something.
void check_c_header(const std::string& name, const fuzzy::System& system, const std::string& fll, const std::vector<std::vector<double>>& points) {
  std::unique_ptr<conformance::HeaderRunner> holder;
  const auto [finite, outputs] = check_header(system, fll, runner("c/" + name, holder), points);
  CHECK(finite > outputs / 2);
}

}  // namespace

TEST_CASE("the C99 header of each of fuzzylite's examples gives the interpreter's and fuzzylite's outputs bit for bit", "[conformance][header][c]") {
  std::mt19937 rng(14);
  for (const auto& fll : conformance::shipped_examples()) {
    const std::string name = std::filesystem::relative(fll, FUZZYLITE_EXAMPLES_DIR).string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(fll);
      auto points = conformance::fld_grid(system);
      const auto probes = conformance::probe_points(system, 2000, rng);
      points.insert(points.end(), probes.begin(), probes.end());
      check_c_header(name, system, conformance::text_of(fll), points);
    }
  }
}

TEST_CASE("the C99 header of each of Octave's toolkit examples gives the interpreter's outputs bit for bit", "[conformance][header][c][fis]") {
  if (FUZZC_TOOLKIT_EXAMPLES == 0) {
    WARN("Octave's fuzzy-logic-toolkit was not installed when this was built: no .fis headers checked");
    return;
  }
  std::mt19937 rng(16);
  for (const auto& entry : std::filesystem::directory_iterator(FUZZC_OCTAVE_TOOLKIT_DIR)) {
    if (entry.path().extension() != ".fis") continue;
    const std::string name = "fis/" + entry.path().filename().string();
    SECTION(name) {
      const fuzzy::dsl::Source source{entry.path().string(), conformance::text_of(entry.path())};
      fuzzy::dsl::Diagnostics diagnostics;
      const auto system = fuzzy::dsl::read_fis(source, diagnostics);
      REQUIRE(system.has_value());
      check_c_header(name, *system, "", conformance::probe_points(*system, 3000, rng));
    }
  }
}

TEST_CASE("the C99 header of engines written for one construct each agrees with the interpreter and fuzzylite", "[conformance][header][c]") {
  std::mt19937 rng(15);
  for (const auto& entry : std::filesystem::directory_iterator(FUZZC_WRITTEN_ENGINES_DIR)) {
    if (entry.path().extension() != ".fll") continue;
    const std::string name = "written/" + entry.path().filename().string();
    SECTION(name) {
      const fuzzy::System system = conformance::read_system(entry.path());
      std::unique_ptr<conformance::HeaderRunner> holder;
      const auto [finite, outputs] =
          check_header(system, conformance::text_of(entry.path()), runner("c/" + name, holder), conformance::probe_points(system, 3000, rng));
      CHECK(finite > outputs / 2);
    }
  }
}

TEST_CASE("the C99 header of made-up engines with every feature agrees with the interpreter and fuzzylite", "[conformance][header][c]") {
  std::mt19937 rng(17);
  std::size_t finite = 0, outputs = 0;
  for (int e = 0; e < FUZZC_MADE_ENGINES; ++e) {
    const std::string name = fmt::format("made/made_{}.fll", e);
    INFO(name);  // one loop, no sections: the count below is over all of them
    const std::filesystem::path fll = std::filesystem::path(FUZZC_MADE_ENGINES_DIR) / fmt::format("made_{}.fll", e);
    const fuzzy::System system = conformance::read_system(fll);
    std::unique_ptr<conformance::HeaderRunner> holder;
    const auto counts = check_header(system, conformance::text_of(fll), runner("c/" + name, holder), conformance::probe_points(system, 3000, rng));
    finite += counts.first;
    outputs += counts.second;
  }
  INFO(finite << " of " << outputs << " outputs are numbers");
  CHECK(finite > outputs / 2);
}
