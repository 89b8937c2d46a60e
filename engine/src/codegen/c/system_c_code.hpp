#pragma once
// How the C99 writer of a System header (system_c.cpp) spells each list entry
// of fuzzy/engine/system.hpp: the term classes, their Tsukamoto inverses and
// the integral defuzzifiers as scalar C functions, each written in the
// operation order of the entry's function in system_specs.cpp, so that in
// double the header computes the interpreter's bits. The hedges, norms,
// comparisons and formula functions are system_code.hpp's expressions, which
// c_spelling() renders in C. Every name is written with the prefix P_, which
// the writer replaces by the header's.

#include <optional>
#include <string>
#include <string_view>

#include "fuzzy/engine/system.hpp"

namespace fuzzy::system_code {

/// A C function `P_NAME_(x, parameters..., h)` (Discrete: `P_discrete_(x, xs, ys, n, h)`; a
/// Tsukamoto inverse: `P_NAME_inverse_(w, parameters..., h, low, high)`), and the helpers
/// it calls that must be defined before it (space-separated keywords).
struct CFunction {
  std::string_view keyword;
  std::string_view definition;
  std::string_view needs = "";
};
[[nodiscard]] std::optional<CFunction> c_term_code(std::string_view keyword);
[[nodiscard]] std::optional<CFunction> c_inverse_code(std::string_view keyword);
/// `P_NAME_(mu, x, n[, low, high])` over the aggregated set at the n samples x (the
/// Bisector's from the high end after the first n), the defuzzifier's family's own keyword.
[[nodiscard]] std::optional<CFunction> c_defuzzifier_code(Defuzzifier::Family family, std::string_view keyword);

/// The comparisons through the tolerance, NaN tests, min and max that skip NaN, lock-range
/// and the selects every body and helper above are written with.
[[nodiscard]] std::string c_support(double tolerance, bool single);

/// A line of C written with system_code.hpp's vocabulary (O::pick, O::splat, O::exp, ...) and
/// the prefix P_, in the header's prefix and scalar: O::splat(v) is v, a C library call is
/// its double or float function (the inexact ones through P_NAME_, c_libm_wrappers), every
/// other O::NAME is P_NAME_.
[[nodiscard]] std::string c_spelling(std::string_view code, const std::string& prefix, bool single);

/// The functions P_NAME_ that `code` (already in the header's prefix) calls of the C library's
/// inexact ones: each passes its arguments through a volatile, so that no compiler folds the
/// call into something else than the C library computes.
[[nodiscard]] std::string c_libm_wrappers(const std::string& code, const std::string& prefix, bool single);

}  // namespace fuzzy::system_code
