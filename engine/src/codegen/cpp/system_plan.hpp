#pragma once
// What the C++ System header does with the IR besides writing each slot: its optimisation
// decisions, apart from the text (system_codegen.cpp reads them). Each is exact under the
// condition its comment states, so the header still computes the interpreter's bits.

#include <cstddef>
#include <vector>

#include "common/system_writing.hpp"
#include "cpp/system_rule_lanes.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace fuzzy::system_code {

/// A slot whose y + z the header leaves out: a kept term's running sum writes it instead.
inline constexpr SystemProgram::Slot absorbed = no_partner - 1;

struct HeaderPlan {
  /// The slots the header computes (system_writing.hpp).
  Liveness live;
  /// `pick(fired, y + z, y)`, the weighted averages' and sums' running totals, written
  /// `y + keep(fired, z)`: keep() is an and with the mask, z or +0.0, and y + +0.0 is y for
  /// every y but -0.0 (NaN and the infinities included). So where y is never -0.0 the two are
  /// equal bit for bit, with the select off the running total's chain. For each slot: the z
  /// it keeps, `absorbed` for the y + z this replaces (read by that pick alone), no_partner
  /// otherwise.
  std::vector<SystemProgram::Slot> kept;
  /// Two terms of one input and one class whose code takes vectors (TermCode::lane_parameters)
  /// computed in one evaluation's two lanes: for the first, its partner; for the partner, the
  /// first. Only of an input, whose value fills both lanes (a degree's second lane may hold
  /// another term's). no_partner otherwise.
  std::vector<SystemProgram::Slot> term_partner, term_first;
  /// Rules run side by side in one evaluation (system_rule_lanes.hpp), and for each slot the
  /// group that gives it (groups.size() where none does).
  std::vector<RuleLanes> groups;
  std::vector<std::size_t> group_of;
  /// Two integral outputs scanned side by side (system_samples.hpp): each one's partner, and
  /// whether an output is the second of a pair (written with the first).
  std::vector<SystemProgram::Slot> integral_partner;
  std::vector<bool> paired_later;
};

[[nodiscard]] HeaderPlan plan_header(const SystemProgram& program, const Spelling& spelling, const std::vector<SystemProgram::Slot>& input_slots,
                                     const std::vector<bool>& masks);

}  // namespace fuzzy::system_code
