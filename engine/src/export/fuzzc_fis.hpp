#pragma once
// A System in fuzzc's semantics as a Sugeno FIS: export_fis()'s case for it.

#include <string>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

[[nodiscard]] std::string export_fuzzc_fis(const System& system);

}  // namespace fuzzy
