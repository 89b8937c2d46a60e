#pragma once
// Front end: .fuzzy text -> syntax tree -> the engine's Model.

#include <optional>

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/model.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// Parses `source`; on a syntax error records it in `diagnostics` and returns nothing.
[[nodiscard]] std::optional<ast::File> parse(const Source& source, Diagnostics& diagnostics);

/// Resolves names and checks meaning: records every error and warning it finds,
/// and returns the model only when there was no error.
[[nodiscard]] std::optional<Model> lower(const ast::File& file, const Source& source, Diagnostics& diagnostics);

/// parse + lower.
[[nodiscard]] std::optional<Model> load(const Source& source, Diagnostics& diagnostics);

/// The semantic pass of a file that declares `semantics fuzzylite`: the System it
/// means (what fuzzylite 6 computes for the same constructs), or nothing after errors.
[[nodiscard]] std::optional<System> lower_system(const ast::File& file, const Source& source, Diagnostics& diagnostics);

/// What any readable file means as a System: an FLL file (by its `.fll`
/// extension) as fuzzylite reads it, a FIS file (`.fis`) as MATLAB's evalfis
/// means it, a .fuzzy file under `semantics fuzzylite` or `matlab`, and any other
/// .fuzzy file in fuzzc's own semantics (Semantics::fuzzc, through its Model).
[[nodiscard]] std::optional<System> load_system(const Source& source, Diagnostics& diagnostics);

/// Whether a file means what another tool computes: .fll, .fis, or a .fuzzy
/// file that declares a `semantics` (the commands that read only a Model refuse it).
[[nodiscard]] bool is_system_file(const Source& source);

}  // namespace fuzzy::dsl
