#include "fuzzylite_engine.hpp"

#include <stdexcept>

#include "fuzzy/engine/export.hpp"

namespace bench {

FuzzyliteEngine::FuzzyliteEngine(const fuzzy::System& system) {
  // fuzzylite compares with a tolerance, 1e-6 by default: a vertex is hit when
  // |x - b| < 1e-6, which on phi3 (L = 0.011) shifts a membership by up to 1e-4
  // and the voltage by millivolts. A tolerance far below the data's scale
  // makes it compute the thesis's arithmetic; it does not change its speed.
  fl::fuzzylite::setMachEps(1e-14);
  engine_.reset(fl::FllImporter().fromString(fuzzy::export_fll(system)));
  std::string status;
  if (!engine_->isReady(&status)) throw std::runtime_error("fuzzylite engine not ready: " + status);
  for (std::size_t i = 0; i < engine_->numberOfInputVariables(); ++i) inputs_.push_back(engine_->getInputVariable(i));
  for (std::size_t o = 0; o < engine_->numberOfOutputVariables(); ++o) outputs_.push_back(engine_->getOutputVariable(o));
}

void FuzzyliteEngine::process(std::span<const double> inputs, std::span<double> outputs) {
  for (std::size_t i = 0; i < inputs_.size(); ++i) inputs_[i]->setValue(inputs[i]);
  engine_->process();
  for (std::size_t o = 0; o < outputs_.size(); ++o) outputs[o] = outputs_[o]->getValue();
}

}  // namespace bench
