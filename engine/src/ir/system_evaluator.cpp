#include <algorithm>
#include <utility>

#include "fuzzy/engine/evaluator.hpp"

namespace fuzzy {

SystemEvaluator::SystemEvaluator(const System& system) : inputs_(system.inputs.size()), outputs_(system.outputs.size()) {
  SystemProgram program = compile(system);
  if (program.semantics == Semantics::fuzzc) {
    fuzzc_.emplace(program);
    return;
  }
  program_ = std::make_shared<const SystemProgram>(std::move(program));
  state_ = initial_state(*program_);
}

void SystemEvaluator::evaluate(std::span<const double> inputs, std::span<double> outputs) {
  if (fuzzc_) return fuzzc_->evaluate(inputs, outputs);
  fuzzy::evaluate(*program_, inputs, state_, slots_);
  std::copy(state_.values.begin(), state_.values.end(), outputs.begin());
}

}  // namespace fuzzy
