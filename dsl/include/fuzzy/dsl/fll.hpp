#pragma once
// Reads fuzzylite 6's FLL into a System that means what fuzzylite computes.
// Where fuzzylite would only log a problem and carry on (a rule it cannot
// parse is skipped; a key it does not know, a missing operator, a term with
// too few numbers throw at run time), this reader stops with a located error:
// fuzzc never evaluates a system other than the one written.

#include <optional>

#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// Records every error in `diagnostics`; returns the system only when there was none.
[[nodiscard]] std::optional<System> read_fll(const Source& source, Diagnostics& diagnostics);

}  // namespace fuzzy::dsl
