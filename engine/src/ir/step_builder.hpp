#pragma once
// Appends the binary steps of rule strengths and activations to a program's
// code, sharing a step that already exists. (a, b) and (b, a) are one step:
// every t-norm and s-norm is commutative, and so is the sum.

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy::ir_detail {

/// An operation a step applies: tnorm, snorm or add, with its spec.
struct StepOp {
  SystemProgram::Op op = SystemProgram::Op::tnorm;
  std::uint32_t spec = 0;
};

class StepBuilder {
 public:
  using Slot = SystemProgram::Slot;
  explicit StepBuilder(SystemProgram& program) : program_(program) {}

  /// The step kind(a, b), shared when it already exists.
  Slot step(StepOp kind, Slot a, Slot b) {
    if (a > b) std::swap(a, b);
    const auto [it, inserted] = steps_.try_emplace({kind.op, kind.spec, a, b}, 0);
    if (inserted) {
      it->second = static_cast<Slot>(program_.code.size());
      program_.code.push_back({kind.op, kind.spec, a, b});
      program_.notes.emplace_back();
      program_.origins.emplace_back();  // a step may serve many rules
    }
    return it->second;
  }

  /// kind over `slots` left to right; `empty` when there are none.
  Slot fold(StepOp kind, const std::vector<Slot>& slots, Slot empty) {
    if (slots.empty()) return empty;
    Slot acc = slots.front();
    for (std::size_t i = 1; i < slots.size(); ++i) acc = step(kind, acc, slots[i]);
    return acc;
  }

 private:
  SystemProgram& program_;
  std::map<std::tuple<SystemProgram::Op, std::uint32_t, Slot, Slot>, Slot> steps_;
};

}  // namespace fuzzy::ir_detail
