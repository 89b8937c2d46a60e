#pragma once
// Which rules one evaluation of a System header can run side by side, a rule in each lane of
// the widest vector (system_rule_lanes.cpp): the IR read only, as the other header passes.

#include <vector>

#include "fuzzy/engine/system_program.hpp"
#include "common/system_writing.hpp"

namespace fuzzy::system_code {

/// One rule of a weighted average: its degree (a term of the group's input), the mask of
/// whether it fired, and the value of its conclusion (a Constant or Linear term).
struct LaneRule {
  SystemProgram::Slot degree, fired, value;
};

/// An output's weighted average whose rules each take one term of one input as their degree,
/// the terms of one class and the conclusions of one: each rule's arithmetic is the same on
/// other numbers, so a vector of rules computes them all. Its running sums, Σ w·z and Σ w over
/// the rules that fired, add one rule after the other in fuzzylite; here they add lane by lane
/// and then across the lanes, which gives the same bits because at most two of the rules fire
/// at any input (below). The slots a group gives one evaluation in their place: `moment` and
/// `weight`, the two sums' last, and `any_fired`, the output's mask that some rule fired
/// (weight > 0: a rule fires with a degree of at least the tolerance, and adds nothing
/// otherwise).
struct RuleLanes {
  std::size_t output = 0;
  SystemProgram::Slot input = 0;  ///< the input slot the degrees are terms of
  std::vector<LaneRule> rules;    ///< in rule order
  SystemProgram::Slot moment = 0, weight = 0, any_fired = 0;
};

/// The groups of the program (fuzzylite's semantics; none under MATLAB's). A group needs,
/// besides the shape above, a proof that no three of its rules fire together: two rules or
/// fewer, or no point at which three of its terms' supports overlap (TermCode::support, in
/// the header's scalar). A sum of values all +0 but two is the same in any order: x + +0 is x
/// for every x but -0.0, and each lane's sum starts from +0.0, as fuzzylite's does.
[[nodiscard]] std::vector<RuleLanes> find_rule_lanes(const SystemProgram& p, const Spelling& spelling);

}  // namespace fuzzy::system_code
