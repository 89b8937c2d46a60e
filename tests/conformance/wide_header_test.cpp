// Built with -mavx2 (tests/conformance/CMakeLists.txt): four lanes a vector, so that one
// evaluation of a header whose outputs are smallest, largest or mean of maximum over a
// maximum of minimums scans on thresholds (maximum_vectors in the generator), which the
// SSE2 baseline of the other tests never compiles. The same check as theirs: the header
// against the interpreter and fuzzylite 6, bit for bit, in a stream and in the batch form.

#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <random>

#include "engines.hpp"
#include "examples.hpp"
#include "fld_grid.hpp"
#include "header_check.hpp"

TEST_CASE("with four lanes a vector, a header that scans for a maximum on thresholds agrees with the interpreter and fuzzylite",
          "[conformance][header]") {
  REQUIRE(__builtin_cpu_supports("avx2"));
  std::mt19937 rng(11);
  const auto [name, fll, grid] = GENERATE(table<std::string, std::filesystem::path, bool>({
      {"mamdani/Laundry.fll", std::filesystem::path(FUZZYLITE_EXAMPLES_DIR) / "mamdani/Laundry.fll", true},
      {"written/maxima_near_ties.fll", std::filesystem::path(FUZZC_WRITTEN_ENGINES_DIR) / "maxima_near_ties.fll", false},
      {"written/gaps.fll", std::filesystem::path(FUZZC_WRITTEN_ENGINES_DIR) / "gaps.fll", false},
  }));
  INFO(name);
  const fuzzy::System system = conformance::read_system(fll);
  std::vector<std::vector<double>> points = grid ? conformance::fld_grid(system) : std::vector<std::vector<double>>{};
  const auto probes = conformance::probe_points(system, 3000, rng);
  points.insert(points.end(), probes.begin(), probes.end());
  std::unique_ptr<conformance::HeaderRunner> holder;
  const auto [finite, outputs] = conformance::check_header(system, conformance::text_of(fll), conformance::runner("wide/" + name, holder), points);
  CHECK(finite > outputs / 2);
}
