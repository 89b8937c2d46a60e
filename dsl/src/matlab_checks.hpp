#pragma once
// `semantics matlab` holds exactly what a FIS holds, so that a .fuzzy file
// imported from a FIS means what MATLAB's evalfis computes for it and exports
// back to the same FIS. This pass refuses, at its place in the file, every
// construct beyond that: fuzzylite's flags, blocks, activation methods,
// heights, terms and hedges, maps, rules that are not one connective over the
// inputs in declaration order, per-output settings.

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"

namespace fuzzy::dsl {

void check_matlab(const ast::File& file, Diagnostics& diagnostics);

}  // namespace fuzzy::dsl
