#pragma once
// The canonical layout of a .fuzzy file, what `fuzzc fmt` writes.

#include <string>

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"

namespace fuzzy::dsl {

/// `file` (parsed from `source`) in the canonical layout:
/// - one declaration, term, rule or grid row per line, two spaces of indent in
///   braces, single spaces around `=`, `\`, `..` and after commas, LF line
///   ends, no byte-order mark, one newline at the end;
/// - a block whose source sits on one line stays on one line; terms written on
///   one line stay together, two spaces apart; when every term has a line of
///   its own, their `=` line up;
/// - a rule goes on one line; a grid's row labels are padded to one width and
///   its cells to the widest term of the map's outputs (or of any label or
///   cell, if wider), so changing a cell never re-aligns the grid;
/// - numbers and units stay as written; each run of blank lines becomes one,
///   none just inside braces;
/// - every comment is kept: a comment on a line of its own stays before what
///   follows it, a trailing comment stays at the end of its line (two spaces
///   after the code, aligned with the trailing comments of adjacent lines).
///   A rule or grid header written over several lines becomes one line that
///   keeps the first trailing comment; its other comments follow it, each on
///   a line of its own.
/// The result parses to the same syntax tree, and formatting it again changes nothing.
[[nodiscard]] std::string formatted(const ast::File& file, const Source& source);

/// A condition as fmt writes it (`a is x and (b is very y or c is z)`).
[[nodiscard]] std::string condition_text(const ast::Condition& condition);

/// A map's row or column label as fmt writes it: `term`, or `(hedge ... term)`.
[[nodiscard]] std::string label_text(const std::vector<ast::Name>& hedges, const ast::Name& term);

}  // namespace fuzzy::dsl
