#pragma once
// The flat IR of a System in fuzzc's semantics (Semantics::fuzzc), compiled into a straight-line program over one array of
// values. Slots 0 and 1 hold the constants 0 and 1, then one slot per input term's
// membership, then one per step; each step combines two earlier slots with the
// conjunction or the aggregation. Each output term's activation is a slot.
// Every evaluator and generator reads this and nothing else.
//
// With min and max (a distributive lattice) the activations are factored
// — max(min(a, x), min(a, y)) = min(a, max(x, y)) holds exactly in floating
// point — and common subexpressions are shared, across outputs too. With other
// operators rounding depends on order, so each rule is folded over its inputs
// in declaration order and each activation over its rules in file order,
// exactly as the interpreter does. Either way the result equals the
// interpreter's bit for bit.

#include <cstdint>
#include <string>
#include <vector>

#include "fuzzy/engine/fuzzc_semantics.hpp"

namespace fuzzy {

struct Program {
  using Slot = std::uint32_t;
  static constexpr Slot zero_slot = 0;  ///< an output term no rule concludes
  static constexpr Slot one_slot = 1;   ///< a rule that tests no input
  static constexpr Slot first_membership = 2;

  struct Input {
    std::string name;
    std::string unit;
    std::string origin;  ///< the model's: where it is declared
    Range extent;  ///< where its memberships change (fuzzc_extent): beyond it each is constant
  };
  struct Membership {
    std::uint32_t input = 0;
    std::string term;
    Ramps ramps;
  };
  enum class StepKind : std::uint8_t { conjoin, aggregate };
  struct Step {
    StepKind kind = StepKind::conjoin;
    Slot a = 0;
    Slot b = 0;
  };
  struct OutputTerm {
    std::string name;
    double value = 0.0;
    Slot activation = zero_slot;
    std::vector<std::string> rules;  ///< origins of the rules that conclude it
  };
  struct Output {
    std::string name;
    std::string unit;
    std::string origin;  ///< the model's: where it is declared
    std::vector<OutputTerm> terms;
    double default_value = 0.0;
  };

  std::string system;
  std::string source;
  std::size_t rule_count = 0;
  Operators operators;
  std::vector<Input> inputs;
  std::vector<Membership> memberships;  ///< from slot first_membership on
  std::vector<Step> steps;              ///< slots after the memberships, in an order that evaluates them
  std::vector<Output> outputs;

  [[nodiscard]] static constexpr Slot membership_slot(std::size_t m) noexcept { return static_cast<Slot>(first_membership + m); }
  [[nodiscard]] Slot step_slot(std::size_t s) const noexcept { return static_cast<Slot>(first_membership + memberships.size() + s); }
  [[nodiscard]] std::size_t slot_count() const noexcept { return first_membership + memberships.size() + steps.size(); }
};

/// The floating-point operations one evaluation of a program needs, counted as
/// the generated code does them: a ramp is a multiply and, unless its anchor is
/// 0, a subtraction; a membership adds a min of two distinct ramps and the
/// clamp's two selects; each step is one operation; each output term adds a
/// multiply and two additions, and each output a max, a division and a select.
struct OperationCount {
  std::size_t memberships = 0;
  std::size_t steps = 0;
  std::size_t defuzzification = 0;
  [[nodiscard]] std::size_t total() const noexcept { return memberships + steps + defuzzification; }
};
[[nodiscard]] OperationCount count_operations(const Program& program);

/// Compiles a System in fuzzc's semantics (Semantics::fuzzc) into the flat IR;
/// throws std::invalid_argument for any other semantics.
[[nodiscard]] Program compile_fuzzc(const System& system);

/// The program as text, one line per slot: for people and golden files.
[[nodiscard]] std::string dump(const Program& program);

}  // namespace fuzzy
