#pragma once
// The inference operators a model can choose. Each list is the one place that
// names an operator: its keyword, what it computes, and the expression the
// header generators (C++ and C) write for it. Defaults are the thesis's (min, max,
// weighted average).

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace fuzzy {

/// Combines the memberships of a rule's conditions into its strength.
struct ConjunctionSpec {
  std::string_view keyword;
  double (*combine)(double strength, double membership);
  /// generated code over {a} and {b}; {lo} and {hi} name the header's min and max
  std::string_view code;
  std::string_view fixed;  ///< the same in fixed point ({mul}: the Q product)
  std::string_view fll;  ///< fuzzylite's T-norm
  std::string_view fis;  ///< MATLAB FIS AndMethod
};

/// Combines the strengths of the rules concluding one output term.
struct AggregationSpec {
  std::string_view keyword;
  double (*combine)(double activation, double strength);
  std::string_view code;  ///< generated code over {a} and {b}, as for conjunctions
  std::string_view fixed;  ///< the same in fixed point ({add}: the sum saturated at 1)
  /// How fuzzylite (whose Takagi–Sugeno average runs over rules) keeps it: the
  /// S-norm joining one term's rules into one, or empty to export rule by rule.
  std::string_view fll_disjunction;
  /// MATLAB FIS AggMethod: a Sugeno FIS combines the singletons that stand at
  /// one value with it, which is fuzzc's aggregation when values are distinct.
  std::string_view fis;
};

/// Turns the activations of an output's terms into one value, given
/// num = Σ act·value and den = Σ act (den > 0: some rule fired). The generated
/// code computes it whether or not a rule fired, so it must not trap on den = 0.
struct DefuzzifierSpec {
  std::string_view keyword;
  double (*finish)(double num, double den);
  /// generated code over {num} and {den}; {hi} names the header's max and
  /// {tiny} the scalar type's smallest positive (denormal) value
  std::string_view code;
  /// In fixed point: {div}, the Q quotient, or nothing ({num} itself); and
  /// whether the result stays within the hull of the singletons (an average),
  /// which sets the output's Q scale, or reaches their sum.
  std::string_view fixed;
  bool averages;
  std::string_view meaning;
  std::string_view fll;  ///< fuzzylite's defuzzifier
  std::string_view fis;  ///< MATLAB FIS DefuzzMethod
};

inline constexpr std::array conjunction_specs{
    ConjunctionSpec{"min", [](double a, double b) { return std::min(a, b); }, "{lo}({a}, {b})", "{lo}({a}, {b})", "Minimum", "min"},
    ConjunctionSpec{"prod", [](double a, double b) { return a * b; }, "{a} * {b}", "{mul}({a}, {b})", "AlgebraicProduct", "prod"},
};

inline constexpr std::array aggregation_specs{
    AggregationSpec{"max", [](double a, double b) { return std::max(a, b); }, "{hi}({a}, {b})", "{hi}({a}, {b})", "Maximum", "max"},
    AggregationSpec{"sum", [](double a, double b) { return a + b; }, "{a} + {b}", "{add}({a}, {b})", "", "sum"},  // Σ over a term's rules is Σ over rules
};

inline constexpr std::array defuzzifier_specs{
    DefuzzifierSpec{"weighted_average", [](double num, double den) { return num / den; }, "{num} / {hi}({den}, {tiny})", "{div}({num}, {den})", true,
                    "sum(act * value) / sum(act) over the output's terms", "WeightedAverage TakagiSugeno", "wtaver"},
    DefuzzifierSpec{"weighted_sum", [](double num, double) { return num; }, "{num}", "{num}", false,
                    "sum(act * value) over the output's terms", "WeightedSum TakagiSugeno", "wtsum"},
};

/// Indices into the lists above.
struct Operators {
  std::size_t conjunction = 0;  // min
  std::size_t aggregation = 0;  // max
  std::size_t defuzzifier = 0;  // weighted_average
};

}  // namespace fuzzy
