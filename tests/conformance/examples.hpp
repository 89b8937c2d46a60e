#pragma once
// fuzzylite's shipped examples: the engines that have a .fld beside them.

#include <filesystem>
#include <string>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace conformance {

/// Every .fll under FUZZYLITE_EXAMPLES_DIR with a .fld next to it, outside
/// original/ (fuzzylite 5's copies), sorted. Fails the test if there are not 18.
std::vector<std::filesystem::path> shipped_examples();

/// The file read by fuzzc's FLL reader; fails the test with the diagnostics if it cannot be.
fuzzy::System read_system(const std::filesystem::path& fll);

/// FLL text read by fuzzc's reader under the name `name`; fails the test with the diagnostics if it cannot be.
fuzzy::System read_system_text(const std::string& text, const std::string& name);

/// `system` through `fuzzc import`: its .fuzzy text read back. Checks that
/// the text is in fmt's layout and means the same system.
fuzzy::System imported(const fuzzy::System& system);

/// The file's text.
std::string text_of(const std::filesystem::path& path);

}  // namespace conformance
