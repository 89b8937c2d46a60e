#pragma once
// Holding a generated header (behind HeaderRunner) to the interpreter and to
// fuzzylite 6: shared by the test binaries that compile headers.

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine/system.hpp"
#include "header_cases.hpp"

namespace conformance {

/// The header against the interpreter and against fuzzylite, on `points` in order, one
/// stream through all three; then its batch form on every point, each from a new state.
/// Returns how many of its outputs were numbers, and how many outputs in all. `fll` empty:
/// a MATLAB system, held to the interpreter alone (which [octave] holds to Octave's evalfis).
std::pair<std::size_t, std::size_t> check_header(const fuzzy::System& system, const std::string& fll, HeaderRunner& header,
                                                 const std::vector<std::vector<double>>& points);

/// The registered header for `name` (its path under the examples folder), made into `holder`.
HeaderRunner& runner(const std::string& name, std::unique_ptr<HeaderRunner>& holder);

}  // namespace conformance
