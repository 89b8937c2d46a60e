#include "fuzzy/engine/formula.hpp"

#include <array>
#include <cmath>

namespace fuzzy {
namespace {

using T = const Tolerance&;

// fuzzylite 6, fl/factory/FunctionFactory.cpp: operators by precedence, then functions.
constexpr std::array formula_functions{
    FormulaFunctionSpec{"!", 1, true, 100, true, [](double a, double, T t) { return t.eq(a, 1.0) ? 0.0 : 1.0; }},
    FormulaFunctionSpec{"~", 1, true, 100, true, [](double a, double, T) { return -a; }},
    FormulaFunctionSpec{"^", 2, true, 90, true, [](double a, double b, T) { return std::pow(a, b); }},
    FormulaFunctionSpec{"*", 2, true, 80, false, [](double a, double b, T) { return a * b; }},
    FormulaFunctionSpec{"/", 2, true, 80, false, [](double a, double b, T) { return a / b; }},
    FormulaFunctionSpec{"%", 2, true, 80, false, [](double a, double b, T) { return std::fmod(a, b); }},
    FormulaFunctionSpec{"+", 2, true, 70, false, [](double a, double b, T) { return a + b; }},
    FormulaFunctionSpec{"-", 2, true, 70, false, [](double a, double b, T) { return a - b; }},
    FormulaFunctionSpec{"and", 2, true, 60, false, [](double a, double b, T t) { return t.eq(a, 1.0) && t.eq(b, 1.0) ? 1.0 : 0.0; }},
    FormulaFunctionSpec{"or", 2, true, 50, false, [](double a, double b, T t) { return t.eq(a, 1.0) || t.eq(b, 1.0) ? 1.0 : 0.0; }},
    FormulaFunctionSpec{"gt", 2, false, 0, false, [](double a, double b, T t) { return double(t.gt(a, b)); }},
    FormulaFunctionSpec{"ge", 2, false, 0, false, [](double a, double b, T t) { return double(t.ge(a, b)); }},
    FormulaFunctionSpec{"eq", 2, false, 0, false, [](double a, double b, T t) { return double(t.eq(a, b)); }},
    FormulaFunctionSpec{"neq", 2, false, 0, false, [](double a, double b, T t) { return double(!t.eq(a, b)); }},
    FormulaFunctionSpec{"le", 2, false, 0, false, [](double a, double b, T t) { return double(t.le(a, b)); }},
    FormulaFunctionSpec{"lt", 2, false, 0, false, [](double a, double b, T t) { return double(t.lt(a, b)); }},
    FormulaFunctionSpec{"min", 2, false, 0, false, [](double a, double b, T) { return min_skip_nan(a, b); }},
    FormulaFunctionSpec{"max", 2, false, 0, false, [](double a, double b, T) { return max_skip_nan(a, b); }},
    FormulaFunctionSpec{"acos", 1, false, 0, false, [](double a, double, T) { return std::acos(a); }},
    FormulaFunctionSpec{"asin", 1, false, 0, false, [](double a, double, T) { return std::asin(a); }},
    FormulaFunctionSpec{"atan", 1, false, 0, false, [](double a, double, T) { return std::atan(a); }},
    FormulaFunctionSpec{"ceil", 1, false, 0, false, [](double a, double, T) { return std::ceil(a); }},
    FormulaFunctionSpec{"cos", 1, false, 0, false, [](double a, double, T) { return std::cos(a); }},
    FormulaFunctionSpec{"cosh", 1, false, 0, false, [](double a, double, T) { return std::cosh(a); }},
    FormulaFunctionSpec{"exp", 1, false, 0, false, [](double a, double, T) { return std::exp(a); }},
    FormulaFunctionSpec{"abs", 1, false, 0, false, [](double a, double, T) { return std::abs(a); }},
    FormulaFunctionSpec{"fabs", 1, false, 0, false, [](double a, double, T) { return std::fabs(a); }},
    FormulaFunctionSpec{"floor", 1, false, 0, false, [](double a, double, T) { return std::floor(a); }},
    FormulaFunctionSpec{"log", 1, false, 0, false, [](double a, double, T) { return std::log(a); }},
    FormulaFunctionSpec{"log10", 1, false, 0, false, [](double a, double, T) { return std::log10(a); }},
    FormulaFunctionSpec{"round", 1, false, 0, false, [](double a, double, T) { return a > 0.0 ? std::floor(a + 0.5) : std::ceil(a - 0.5); }},
    FormulaFunctionSpec{"sin", 1, false, 0, false, [](double a, double, T) { return std::sin(a); }},
    FormulaFunctionSpec{"sinh", 1, false, 0, false, [](double a, double, T) { return std::sinh(a); }},
    FormulaFunctionSpec{"sqrt", 1, false, 0, false, [](double a, double, T) { return std::sqrt(a); }},
    FormulaFunctionSpec{"tan", 1, false, 0, false, [](double a, double, T) { return std::tan(a); }},
    FormulaFunctionSpec{"tanh", 1, false, 0, false, [](double a, double, T) { return std::tanh(a); }},
    FormulaFunctionSpec{"log1p", 1, false, 0, false, [](double a, double, T) { return std::log1p(a); }},
    FormulaFunctionSpec{"acosh", 1, false, 0, false, [](double a, double, T) { return std::acosh(a); }},
    FormulaFunctionSpec{"asinh", 1, false, 0, false, [](double a, double, T) { return std::asinh(a); }},
    FormulaFunctionSpec{"atanh", 1, false, 0, false, [](double a, double, T) { return std::atanh(a); }},
    FormulaFunctionSpec{"pow", 2, false, 0, false, [](double a, double b, T) { return std::pow(a, b); }},
    FormulaFunctionSpec{"atan2", 2, false, 0, false, [](double a, double b, T) { return std::atan2(a, b); }},
    FormulaFunctionSpec{"fmod", 2, false, 0, false, [](double a, double b, T) { return std::fmod(a, b); }},
};

}  // namespace

std::span<const FormulaFunctionSpec> formula_function_specs() noexcept { return formula_functions; }

double evaluate(const Formula& formula, double argument, std::span<const double> inputs, std::span<const double> outputs,
                const Tolerance& tolerance) {
  // The reader checked the formula, so the stack neither underflows nor overflows.
  std::array<double, formula_depth> stack{};
  std::size_t depth = 0;
  for (const FormulaStep& step : formula.steps) {
    switch (step.kind) {
      case FormulaStep::Kind::number: stack[depth++] = step.number; break;
      case FormulaStep::Kind::argument: stack[depth++] = argument; break;
      case FormulaStep::Kind::input: stack[depth++] = inputs[step.index]; break;
      case FormulaStep::Kind::output: stack[depth++] = outputs[step.index]; break;
      case FormulaStep::Kind::function: {
        const FormulaFunctionSpec& f = formula_functions[step.index];
        if (f.arity == 1) {
          stack[depth - 1] = f.apply(stack[depth - 1], 0.0, tolerance);
        } else {
          stack[depth - 2] = f.apply(stack[depth - 2], stack[depth - 1], tolerance);
          --depth;
        }
        break;
      }
    }
  }
  return depth == 1 ? stack[0] : std::nan("");
}

}  // namespace fuzzy
