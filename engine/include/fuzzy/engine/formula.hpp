#pragma once
// The formula of a Function term: arithmetic over the term's argument and the
// system's variables, nothing else (no names outside the list below, no calls
// out of it). Kept in postfix order, as fuzzylite evaluates it.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/tolerance.hpp"

namespace fuzzy {

/// An operator or function a formula may use: fuzzylite 6's FunctionFactory,
/// with its precedences (higher binds tighter) and associativity.
struct FormulaFunctionSpec {
  std::string_view keyword;
  std::size_t arity;     ///< 1 or 2
  bool is_operator;      ///< infix (or prefix when unary) rather than called as f(...)
  int precedence;        ///< operators only
  bool right_associative;
  double (*apply)(double a, double b, const Tolerance& tolerance);  ///< b is 0 for unary ones
};

[[nodiscard]] std::span<const FormulaFunctionSpec> formula_function_specs() noexcept;

inline constexpr std::size_t formula_depth = 64;

struct FormulaStep {
  enum class Kind : unsigned char { number, argument, input, output, function };
  Kind kind = Kind::number;
  double number = 0.0;     ///< Kind::number
  std::size_t index = 0;   ///< the input, the output, or the formula_function_specs entry
  bool operator==(const FormulaStep&) const = default;
};

/// Checked when read: every name resolved, every operator given its operands,
/// and never more than `formula_depth` values pending.
struct Formula {
  std::vector<FormulaStep> steps;  ///< postfix
  std::string source;              ///< as written
  bool operator==(const Formula&) const = default;
};

/// The formula's value at `argument`, with the variables' current values.
[[nodiscard]] double evaluate(const Formula& formula, double argument, std::span<const double> inputs,
                              std::span<const double> outputs, const Tolerance& tolerance);

}  // namespace fuzzy
