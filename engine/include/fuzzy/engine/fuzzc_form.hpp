#pragma once
// A program in fuzzc's semantics read in the thesis's terms, for the header
// writers that write fuzzc's own code (and the mirrored-outputs analysis):
// the IR's slots renumbered as slot 0 and 1 the constants 0 and 1, then one
// slot per input term's membership (its two ramps), then one per step, each
// combining two earlier slots with the conjunction or the aggregation; each
// output term's activation is a slot, and each output the weighted average
// of its terms. It is read off the one IR (fuzzy/engine/system_program.hpp)
// after its passes, and adds nothing to it.

#include <cstdint>
#include <string>
#include <vector>

#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace fuzzy {

struct FuzzcForm {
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

/// The floating-point operations one evaluation needs, counted as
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
[[nodiscard]] OperationCount count_operations(const FuzzcForm& form);

/// The fuzzc form of a compiled program in fuzzc's semantics (Semantics::fuzzc);
/// throws std::invalid_argument for any other.
[[nodiscard]] FuzzcForm fuzzc_form(const SystemProgram& program);

/// The form as text, one line per slot: for people and golden files.
[[nodiscard]] std::string dump(const FuzzcForm& form);

}  // namespace fuzzy
