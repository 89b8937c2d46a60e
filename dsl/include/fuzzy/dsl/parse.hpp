#pragma once
// Front end: .fuzzy text -> syntax tree -> the System it means.

#include <optional>

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// Parses `source`; on a syntax error records it in `diagnostics` and returns nothing.
[[nodiscard]] std::optional<ast::File> parse(const Source& source, Diagnostics& diagnostics);

/// Resolves names and checks meaning: records every error and warning it finds,
/// and returns the System the file means only when there was no error — in
/// fuzzc's own semantics (Semantics::fuzzc), or the one its `semantics` line names.
[[nodiscard]] std::optional<System> lower(const ast::File& file, const Source& source, Diagnostics& diagnostics);

/// lower() of a file that declares `semantics fuzzylite` or `matlab`: what that tool
/// computes for the same constructs.
[[nodiscard]] std::optional<System> lower_system(const ast::File& file, const Source& source, Diagnostics& diagnostics);

/// What any readable file means as a System: an FLL file (by its `.fll`
/// extension) as fuzzylite reads it, a FIS file (`.fis`) as MATLAB's evalfis
/// means it, a .fuzzy file under `semantics fuzzylite` or `matlab`, and any other
/// .fuzzy file in fuzzc's own semantics (Semantics::fuzzc).
[[nodiscard]] std::optional<System> load_system(const Source& source, Diagnostics& diagnostics);

}  // namespace fuzzy::dsl
