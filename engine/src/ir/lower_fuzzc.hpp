#pragma once

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy {

/// lower() for a System in fuzzc's semantics (ir/lower_fuzzc.cpp).
[[nodiscard]] SystemProgram lower_fuzzc(const System& system);

}  // namespace fuzzy
