#pragma once
// Front end: .fuzzy text -> syntax tree -> the engine's Model.

#include <optional>

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/model.hpp"

namespace fuzzy::dsl {

/// Parses `source`; on a syntax error records it in `diagnostics` and returns nothing.
[[nodiscard]] std::optional<ast::File> parse(const Source& source, Diagnostics& diagnostics);

/// Resolves names and checks meaning: records every error and warning it finds,
/// and returns the model only when there was no error.
[[nodiscard]] std::optional<Model> lower(const ast::File& file, const Source& source, Diagnostics& diagnostics);

/// parse + lower.
[[nodiscard]] std::optional<Model> load(const Source& source, Diagnostics& diagnostics);

}  // namespace fuzzy::dsl
