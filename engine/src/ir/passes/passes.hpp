#pragma once
// The IR → IR passes, one file each; passes.cpp lists them in the order compile() runs them.

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy::pass {

[[nodiscard]] SystemProgram factor_lattice(SystemProgram program);

}  // namespace fuzzy::pass
