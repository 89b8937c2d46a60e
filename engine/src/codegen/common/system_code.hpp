#pragma once
// How the System header generator spells each list entry of
// fuzzy/engine/system.hpp in C++: one table per list, keyed by the entry's
// keyword, each written in the operation order of the entry's function in
// system_specs.cpp so that the header computes the same bits, with every `if`
// of it a select (O::pick). An entry without its spelling here makes the
// generator stop with a CodegenError naming it.

#include <optional>
#include <span>
#include <string_view>
#include <utility>

namespace fuzzy::system_code {

/// A width a term's helper divides by: its numbers[high] - numbers[low], or 1 where its foot
/// is infinite, as the helper has it: the foot is numbers[low] (-inf) for a rise, numbers[high]
/// (+inf) for a fall.
struct Width {
  int low, high;
  bool rise;
};

/// A term class's helper: a function template `NAME<O>(x, parameters..., h)`
/// (Discrete: `discrete<O, N>(x, xs, ys, h)`), and the libm functions it calls.
struct TermCode {
  std::string_view keyword;
  std::string_view definition;  ///< empty: written inline by the generator (Constant, Linear, Function)
  std::string_view calls;       ///< space-separated libm functions, as O::NAME
  /// The parameters may be vectors (template parameter P): one evaluation computes two terms
  /// of one input in one call, a term in each lane.
  bool lane_parameters = false;
  /// After h it takes, for each parameter b, `near<P>{below, low, high, above}`: the x that
  /// the comparisons through the tolerance call lt(x, b) (x <= below), eq (low <= x <= high)
  /// and gt (x >= above), computed by the generator, so that each test is one comparison.
  bool near_parameters = false;
  /// The widths it divides by. After O it takes a `divisor` (how the generator found them), so
  /// that a division by a power of two is a multiplication by its reciprocal, the same bits.
  std::span<const Width> widths{};
  /// Where the membership can be above +0, for terms whose rules may run in lanes
  /// (system_rule_lanes.hpp): an open interval (low, high) outside which the helper gives +0,
  /// a value <= +0 or NaN, given the term's numbers and height in the header's scalar and how
  /// far from a number `margin` reaches (the tolerance and the scalar's rounding near the
  /// numbers); nullopt where that cannot be told (a foot within the margin of the peak, a
  /// negative height). nullptr: the class is not known to have one.
  std::optional<std::pair<double, double>> (*support)(std::span<const double> numbers, double height, double margin) = nullptr;
};

[[nodiscard]] std::optional<TermCode> term_code(std::string_view keyword);

/// A term's Tsukamoto inverse, `NAME_tsukamoto<O>(w, parameters..., h, low, high)`.
[[nodiscard]] std::optional<TermCode> tsukamoto_code(std::string_view keyword);

/// An expression over {a} (and {b}; {e}: a hedge's exponent), with the libm functions it calls.
struct ExpressionCode {
  std::string_view keyword;
  std::string_view expression;
  std::string_view calls;
  /// An s-norm's expression with {a} = +0 (an output's set before its first term), where a
  /// shorter one gives the same bits for every {b}; empty where none does.
  std::string_view from_zero = "";
};
[[nodiscard]] std::optional<ExpressionCode> hedge_code(std::string_view keyword);
[[nodiscard]] std::optional<ExpressionCode> tnorm_code(std::string_view keyword);
[[nodiscard]] std::optional<ExpressionCode> snorm_code(std::string_view keyword);
/// A mask: threshold comparison of {a} with {b}.
[[nodiscard]] std::optional<ExpressionCode> comparison_code(std::string_view keyword);
/// A formula's operator or function over {a} (and {b}).
[[nodiscard]] std::optional<ExpressionCode> formula_code(std::string_view keyword);

/// Highest and Lowest: `rank<O, Greatest, Places>({degrees...}, place)`, each rule's place in
/// the order fuzzylite triggers them (fuzzy::ranked_rules()), without a jump.
extern const std::string_view ranking_code;
/// What a group of rules in lanes runs on (system_rule_lanes.hpp): its sums' struct, the
/// calls of one vector's rules written out, and the sum across a vector's lanes.
extern const std::string_view rule_lanes_code;

/// The libm functions the header may wrap per lane, and each one's C++ call on a scalar `v` (and `w`).
struct LibmCode {
  std::string_view name;
  std::string_view call;
  int arity;
};
[[nodiscard]] std::optional<LibmCode> libm_code(std::string_view name);

}  // namespace fuzzy::system_code
