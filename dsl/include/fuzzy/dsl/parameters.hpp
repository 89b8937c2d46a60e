#pragma once
// The numbers of a .fuzzy file as parameters: which literal belongs to what,
// and the file rewritten with new values in their place (for tuning). Only the
// numbers change; the comments and the layout stay as written.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/dsl/ast.hpp"
#include "fuzzy/dsl/diagnostics.hpp"

namespace fuzzy::dsl {

/// A number literal of an input or an output and what it sets.
struct NumberSite {
  enum class Kind { range_end, breakpoint, singleton };
  Kind kind = Kind::breakpoint;
  std::string variable;  ///< the input or output it belongs to
  std::string term;      ///< the term, empty for a range end
  ast::Number number;    ///< as written, with its place
};

/// Every range end, breakpoint and singleton of `file`, in source order.
[[nodiscard]] std::vector<NumberSite> number_sites(const ast::File& file);

/// The sites a target names: "VARIABLE" (every number of an input or output)
/// or "VARIABLE.TERM" (one term's breakpoints or singleton), either name a
/// shell pattern ("e_*.?M": PM and NM of every output whose name starts e_).
/// Empty when it names none.
[[nodiscard]] std::vector<std::size_t> sites_named(const std::vector<NumberSite>& sites, std::string_view target);

/// `value` rounded to `digits` significant digits, as the shortest text that reads back to it.
[[nodiscard]] std::string rounded_text(double value, int digits);

/// `source`'s text with the literal of sites[i] replaced by texts[i], for
/// every site (those whose text is unchanged stay byte for byte).
[[nodiscard]] std::string with_numbers(const Source& source, const std::vector<NumberSite>& sites, std::span<const std::string> texts);

}  // namespace fuzzy::dsl
