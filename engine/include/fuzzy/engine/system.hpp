#pragma once
// A fuzzy system of any inference family fuzzylite 6 has: Mamdani (integral
// defuzzifiers over aggregated output sets), first-order Takagi–Sugeno
// (Constant, Linear and Function outputs), Tsukamoto (monotonic output terms
// inverted), hedges, and/or, weights, several rule blocks each with its own
// operators and activation method, outputs tested by later rules (chained
// systems), lock-range and lock-previous.
//
// It means what fuzzylite 6 computes, quirks included: every comparison goes
// through `tolerance` (fuzzylite's macheps). Each term class, hedge, norm,
// activation method and defuzzifier is one entry in one list below; the
// interpreter (fuzzy/engine/inference.hpp) reads nothing else.

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/engine/formula.hpp"
#include "fuzzy/engine/tolerance.hpp"

namespace fuzzy {

inline constexpr std::size_t no_operator = std::numeric_limits<std::size_t>::max();

/// Whose meaning a system has. fuzzylite: Engine::process, as the interpreter's
/// header says. matlab: MATLAB's evalfis for a FIS (its readers set the
/// tolerance to 0, every comparison exact, and each output's default to the
/// middle of its range): when no rule of the system fires, every output takes
/// its default; otherwise every output is defuzzified, even one that no fired
/// rule concludes (an empty set: the defuzzifier says what that gives). A
/// conclusion's hedges (Octave's codes) start from the rule's firing degree,
/// not from what the conclusions before it made of it.
/// fuzzc: the thesis's controller, a .fuzzy file without a `semantics` line
/// (tolerance 0). Input terms are Triangle, Trapezoid or Ramp, each computed as
/// clamp(min(r0(x), r1(x)), 0, 1) with ramps r(x) = (x - anchor) · slope whose
/// slopes are reciprocals (fuzzy/engine/shapes.hpp), so NaN belongs to no term.
/// Outputs hold Constant terms; each term's activation is its aggregation (or
/// the sum) over the rules concluding it, in file order, and the weighted
/// average or sum runs over terms, not rules: Σ act·value (terms whose value
/// is not 0) and Σ act, each added in pairwise order (fuzzy/engine/pairwise.hpp).
enum class Semantics : unsigned char { fuzzylite, matlab, fuzzc };

struct Term;

/// What a term's value may depend on beyond its argument: Linear reads the
/// inputs, Function reads inputs and outputs (their current values).
struct TermContext {
  Tolerance tolerance;
  std::span<const double> inputs;
  std::span<const double> outputs;
  Semantics semantics = Semantics::fuzzylite;
};

/// A fuzzc input term's membership: clamp(min(r0(x), r1(x)), 0, 1), its ramps
/// those of the shape it was written as (Triangle, Trapezoid, Ramp).
[[nodiscard]] double fuzzc_membership(const Term& term, double x);

/// How a term class takes its parameters.
enum class TermArity : unsigned char {
  fixed,         ///< exactly `count` numbers, then an optional height
  pairs,         ///< x y pairs (at least one), an odd last number is the height
  coefficients,  ///< any count: one per input, then an optional constant
  formula,       ///< the rest of the line is a Formula
};

/// A membership function that is piecewise linear, as points (x, y) in ascending x: linear
/// between neighbours, the first point's y before it and the last's after it; two points at
/// one x are a step, whose x itself takes the larger y (fuzzylite's `x >= start` of a
/// Rectangle and `x == b` of a Triangle with a == b). Heights are in the y.
using Polyline = std::vector<std::pair<double, double>>;

struct TermSpec {
  std::string_view keyword;     ///< fuzzylite's class name, as FLL writes it
  std::string_view parameters;  ///< their names in order, for messages and docs
  TermArity arity;
  std::size_t count;            ///< TermArity::fixed only
  bool height;                  ///< takes an optional height after its parameters
  bool infinite;                ///< handles ±inf among its parameters (fuzzylite tests for them)
  double (*membership)(const Term& term, double x, const TermContext& context);
  /// z for activation degree w under a Tsukamoto defuzzifier, given the
  /// output's range; nullptr: fuzzylite's default, the membership at x = w.
  double (*tsukamoto)(const Term& term, double w, double low, double high, const TermContext& context);
  bool monotonic;               ///< what fuzzylite's Term::isMonotonic says
  bool takagi_sugeno;           ///< a consequent value rather than a fuzzy set (Constant, Linear, Function)
  std::string_view meaning;     ///< one line for the docs
  /// The term as a Polyline where it is one (what fixed point computes); nullptr where the
  /// class is not piecewise linear; an empty Polyline where this term is not (NaN numbers,
  /// Discrete x values out of order).
  Polyline (*polyline)(const Term& term) = nullptr;
};

[[nodiscard]] std::span<const TermSpec> term_specs() noexcept;

struct Term {
  std::string name;
  std::size_t spec = 0;            ///< index into term_specs()
  std::vector<double> parameters;  ///< in fuzzylite's order, without the height
  double height = 1.0;
  Formula formula;                 ///< TermArity::formula only
  std::string origin;              ///< where it was declared, e.g. "Laundry.fll:5" (empty when made in code)

  [[nodiscard]] double membership(double x, const TermContext& context) const {
    if (context.semantics == Semantics::fuzzc && !term_specs()[spec].takagi_sugeno) return fuzzc_membership(*this, x);
    return term_specs()[spec].membership(*this, x, context);
  }
  [[nodiscard]] double tsukamoto(double w, double low, double high, const TermContext& context) const {
    const auto inverse = term_specs()[spec].tsukamoto;
    return inverse ? inverse(*this, w, low, high, context) : membership(w, context);
  }
  bool operator==(const Term&) const = default;
};

/// A hedge h(μ). `any` stands in place of the term (the proposition is 1
/// before the hedges written in front of it). `power` is Octave's fractional
/// rule code (2.3 in a FIS rule: term 2, μ^3); FLL cannot write its exponent.
struct HedgeSpec {
  std::string_view keyword;
  double (*apply)(double mu, double exponent, const Tolerance& tolerance);
  bool replaces_term;
  bool takes_exponent;
};
[[nodiscard]] std::span<const HedgeSpec> hedge_specs() noexcept;

/// A hedge as a rule applies it. A `power` hedge, when there is one, is the
/// last of its list (the first applied): FIS readers and .fuzzy's `term^p` put it there.
struct Hedge {
  std::size_t spec = 0;   ///< into hedge_specs()
  double exponent = 1.0;  ///< HedgeSpec::takes_exponent only
  [[nodiscard]] double apply(double mu, const Tolerance& tolerance) const { return hedge_specs()[spec].apply(mu, exponent, tolerance); }
  bool operator==(const Hedge&) const = default;
};

/// A T-norm (conjunction, implication) or an S-norm (disjunction, aggregation).
struct NormSpec {
  std::string_view keyword;  ///< fuzzylite's class name
  double (*apply)(double a, double b, const Tolerance& tolerance);
};
[[nodiscard]] std::span<const NormSpec> tnorm_specs() noexcept;
[[nodiscard]] std::span<const NormSpec> snorm_specs() noexcept;

/// How a rule block chooses which rules fire, and in what order.
struct ActivationParameters {
  double count = 1;              ///< First, Last: how many; Highest, Lowest: how many (required)
  double threshold = 0.0;        ///< First, Last: the least degree; Threshold: the value compared with
  std::size_t comparison = 4;    ///< Threshold: index into threshold_comparisons() (">=" by default)
  bool operator==(const ActivationParameters&) const = default;
};
struct Firing {
  std::size_t rule;
  double degree;
};
/// What an activation method works on: a rule block being run.
class RuleFiring {
 public:
  /// The rule's degree (after its weight) now, with what earlier triggers added
  /// to the outputs (a chained rule sees the rules triggered before it).
  virtual double degree(std::size_t rule) = 0;
  /// Concludes the rule with `degree` when that exceeds 0 by the tolerance.
  virtual void trigger(std::size_t rule, double degree) = 0;
  virtual ~RuleFiring() = default;
};
struct ActivationSpec {
  std::string_view keyword;
  /// The parameters FLL writes after the name: "" none, "n threshold", "n", "comparison value".
  std::string_view parameters;
  /// Computes the degrees of the block's `rules` and triggers the chosen ones in
  /// its order: General, First, Last and Threshold rule by rule (each degree taken
  /// after the triggers before it); Highest, Lowest and Proportional all degrees first.
  void (*activate)(std::size_t rules, const ActivationParameters& parameters, const Tolerance& tolerance, RuleFiring& block);
};
[[nodiscard]] std::span<const ActivationSpec> activation_specs() noexcept;
/// Highest (`greatest_first`) and Lowest: the rules whose degree exceeds 0 by the tolerance,
/// in the order fuzzylite triggers them. It pushes them in rule order onto a
/// std::priority_queue compared by plain < (or >) and pops: equal degrees come out in the
/// order of libstdc++'s heap, which the generated headers reproduce step by step.
[[nodiscard]] std::vector<std::size_t> ranked_rules(std::span<const double> degrees, bool greatest_first, const Tolerance& tolerance);
/// Threshold's comparisons: < <= == != >= >, each through the tolerance.
struct ThresholdComparison {
  std::string_view keyword;
  bool (*passes)(double degree, double value, const Tolerance& tolerance);
};
[[nodiscard]] std::span<const ThresholdComparison> threshold_comparisons() noexcept;

struct Activated {
  const Term* term = nullptr;
  double degree = 0.0;
  std::size_t implication = no_operator;  ///< the block's, index into tnorm_specs()
};

/// An output's fuzzy set: the fold of the aggregation over the activated
/// terms, each its term's membership implied by its degree.
struct AggregatedSet {
  std::span<const Activated> terms;
  std::size_t aggregation = no_operator;
  const TermContext* context = nullptr;
  [[nodiscard]] double membership(double x) const;
};

/// Where the integral defuzzifiers sample an output's set. fuzzylite: the
/// middles of `resolution` equal steps, x_i = low + (i + 0.5)·dx with
/// dx = (high - low) / resolution, and for the bisector also from the high
/// end, x'_j = high - (j + 0.5)·dx (not always the same double as x_(n-1-j)).
/// MATLAB: `points` samples x_i = low + i·(high - low)/(points - 1), both ends included.
[[nodiscard]] double fuzzylite_sample(double low, double high, int resolution, int i) noexcept;
[[nodiscard]] double fuzzylite_sample_from_high(double low, double high, int resolution, int j) noexcept;
[[nodiscard]] double matlab_sample(double low, double high, int points, int i) noexcept;

/// The aggregated set's membership at those samples, as a defuzzifier reads
/// it: the interpreter computes each from the activated terms, compiled forms
/// read it from their tables of the output terms. Either way the same doubles.
class SetSamples {
 public:
  [[nodiscard]] virtual double at(int i) const = 0;         ///< at x_i
  [[nodiscard]] virtual double from_high(int j) const = 0;  ///< at x'_j (fuzzylite's bisector only)
  virtual ~SetSamples() = default;
};

/// `set` sampled where `family`'s defuzzifiers sample it.
class AggregatedSamples final : public SetSamples {
 public:
  AggregatedSamples(const AggregatedSet& set, double low, double high, int resolution, bool matlab)
      : set_(set), low_(low), high_(high), resolution_(resolution), matlab_(matlab) {}
  [[nodiscard]] double at(int i) const override;
  [[nodiscard]] double from_high(int j) const override;

 private:
  const AggregatedSet& set_;
  double low_, high_;
  int resolution_;
  bool matlab_;
};

/// Defuzzifiers over the aggregated set sampled at `resolution` points.
struct IntegralDefuzzifierSpec {
  std::string_view keyword;
  double (*defuzzify)(const SetSamples& set, double low, double high, int resolution, const Tolerance& tolerance);
};
[[nodiscard]] std::span<const IntegralDefuzzifierSpec> integral_defuzzifier_specs() noexcept;

/// Defuzzifiers over the activated terms themselves, each one fired conclusion.
enum class WeightedType : unsigned char { automatic, takagi_sugeno, tsukamoto };
inline constexpr std::string_view weighted_type_names[] = {"Automatic", "TakagiSugeno", "Tsukamoto"};
struct WeightedDefuzzifierSpec {
  std::string_view keyword;
  bool averages;  ///< Σ w z / Σ w rather than Σ w z
};
[[nodiscard]] std::span<const WeightedDefuzzifierSpec> weighted_defuzzifier_specs() noexcept;

/// MATLAB's defuzzification methods (a FIS's DefuzzMethod), as its evalfis
/// computes them (MATLAB's own fis.c): Mamdani's over the aggregated set at
/// `points` samples low + i·(high - low)/(points - 1), i = 0 … points - 1;
/// Sugeno's over the fired rules.
struct FisDefuzzifierSpec {
  std::string_view keyword;
  /// Mamdani; nullptr for Sugeno's weighted forms.
  double (*defuzzify)(const SetSamples& set, double low, double high, int points);
  /// Sugeno: Σ w·z / Σ w, where a rule that does not conclude the output still
  /// counts in Σ w (evalfis divides by every rule's firing strength); else Σ w·z.
  bool averages;
};
[[nodiscard]] std::span<const FisDefuzzifierSpec> fis_defuzzifier_specs() noexcept;

struct Defuzzifier {
  enum class Family : unsigned char { none, integral, weighted, fis };
  Family family = Family::none;
  std::size_t spec = 0;  ///< into the family's list
  int resolution = 100;  ///< integral: fuzzylite's resolution; fis (Mamdani): the number of points
  WeightedType type = WeightedType::automatic;
  bool operator==(const Defuzzifier&) const = default;
};

struct SystemInput {
  std::string name;
  std::string unit;  ///< fuzzc semantics: as the file gives it, else empty
  std::string description;
  std::string origin;  ///< where it was declared, e.g. "Laundry.fll:2"
  bool enabled = true;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool lock_range = false;
  std::vector<Term> terms;
  bool operator==(const SystemInput&) const = default;
};

struct SystemOutput {
  std::string name;
  std::string unit;
  std::string description;
  std::string origin;
  bool enabled = true;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool lock_range = false;
  std::size_t aggregation = no_operator;  ///< into snorm_specs()
  Defuzzifier defuzzifier;
  double default_value = std::numeric_limits<double>::quiet_NaN();
  bool lock_previous = false;
  std::vector<Term> terms;
  bool operator==(const SystemOutput&) const = default;
};

/// `variable is [hedges] term` in a condition; `term` is no_term for `any`.
inline constexpr std::size_t no_term = std::numeric_limits<std::size_t>::max();
struct Proposition {
  bool on_output = false;       ///< tests an output's activation (a chained system)
  std::size_t variable = 0;
  std::size_t term = no_term;
  std::vector<Hedge> hedges;  ///< as written; applied last to first
  bool operator==(const Proposition&) const = default;
};

/// A condition as a tree: leaves are propositions, inner nodes and/or.
struct Condition {
  enum class Kind : unsigned char { proposition, conjunction, disjunction };
  Kind kind = Kind::proposition;
  Proposition proposition;  ///< Kind::proposition
  std::size_t left = 0;     ///< the operands, indices into SystemRule::nodes
  std::size_t right = 0;
  bool operator==(const Condition&) const = default;
};

struct Conclusion {
  std::size_t output = 0;
  std::size_t term = 0;
  std::vector<Hedge> hedges;  ///< they change the degree for this and later conclusions
  bool operator==(const Conclusion&) const = default;
};

struct SystemRule {
  std::vector<Condition> nodes;  ///< operands before operators; the last is the root
  std::vector<Conclusion> conclusions;
  double weight = 1.0;
  std::string text;    ///< as written
  std::string origin;  ///< where it came from, e.g. "Laundry.fll:42"
  bool operator==(const SystemRule&) const = default;
};

struct RuleBlock {
  std::string name;
  std::string description;
  std::string origin;
  bool enabled = true;
  std::size_t conjunction = no_operator;  ///< into tnorm_specs()
  std::size_t disjunction = no_operator;  ///< into snorm_specs()
  std::size_t implication = no_operator;  ///< into tnorm_specs()
  std::size_t activation = 0;             ///< into activation_specs() (General)
  ActivationParameters activation_parameters;
  std::vector<SystemRule> rules;
  bool operator==(const RuleBlock&) const = default;
};

struct System {
  std::string name;
  std::string description;
  std::string source;  ///< the file it was read from, as given
  Semantics semantics = Semantics::fuzzylite;
  Tolerance tolerance;
  std::vector<SystemInput> inputs;
  std::vector<SystemOutput> outputs;
  std::vector<RuleBlock> blocks;

  [[nodiscard]] std::optional<std::size_t> input_index(std::string_view name) const noexcept;
  [[nodiscard]] std::optional<std::size_t> output_index(std::string_view name) const noexcept;
  bool operator==(const System&) const = default;
};

/// A rule's condition as one term per input (no_term where it tests none) when
/// it conjoins plain propositions on inputs — no `or`, hedge or output, each
/// input at most once —, else nothing.
[[nodiscard]] std::optional<std::vector<std::size_t>> plain_conjunction(const System& system, const SystemRule& rule);

/// The names of `items` (a System's inputs, outputs, or a variable's terms), in order.
template <class Named>
[[nodiscard]] std::vector<std::string> names_of(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return names;
}

/// Lock-range: `value` clamped to [low, high] (NaN stays NaN), as fuzzylite clamps.
[[nodiscard]] inline double lock_to_range(double value, double low, double high) noexcept {
  if (value > high) return high;
  if (value < low) return low;
  return value;
}

/// Whether two systems compute the same: equal but for where they came from
/// and what they say of themselves (the system's and the blocks' names, source,
/// origins, descriptions, rule and formula texts).
[[nodiscard]] bool same_meaning(const System& a, const System& b);

/// `variable is [hedges] term` (or `any`) as FLL and .fuzzy both write it
/// (`term^p` for a power hedge).
[[nodiscard]] std::string proposition_text(const System& system, const Proposition& proposition);

/// `output is [hedges] term`.
[[nodiscard]] std::string conclusion_text(const System& system, const Conclusion& conclusion);

/// How rule_text groups a condition: with the parentheses its tree needs (`and`
/// binds more tightly than `or`, both group to the left, as fuzzylite and
/// .fuzzy read them), or around every operation but the left operand of an
/// operation of its own kind (`a and b and c`, which every reader groups to the left).
enum class Grouping : unsigned char { needed, every };

/// `if CONDITION then CONCLUSIONS [with WEIGHT]`, as FLL and .fuzzy both write it.
[[nodiscard]] std::string rule_text(const System& system, const SystemRule& rule, Grouping grouping);

}  // namespace fuzzy
