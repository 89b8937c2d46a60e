#pragma once
// fuzzylite 6 running the same rules as a fuzzy::Model, for side-by-side timing.
//
// fuzzylite's Takagi–Sugeno weighted average sums over *rules*, while fuzzc
// takes each output term's maximum over its rules first. To keep fuzzc's
// meaning, each output term becomes one fuzzylite rule whose antecedent joins
// that term's rules with `or` (maximum): its activation is then exactly the
// term's activation, and the weighted average over those rules is fuzzc's.
// Constructing one sets fuzzylite's global comparison tolerance (see the .cpp).

#include <fl/Headers.h>

#include <memory>
#include <span>
#include <vector>

#include "fuzzy/engine/model.hpp"

namespace bench {

class FuzzyliteEngine {
 public:
  /// Supports min conjunction, max aggregation and weighted_average, the thesis's operators.
  explicit FuzzyliteEngine(const fuzzy::Model& model);
  /// fl::Engine::process on `inputs` (declaration order); the outputs in `outputs`.
  void process(std::span<const double> inputs, std::span<double> outputs);

 private:
  std::unique_ptr<fl::Engine> engine_;
  std::vector<fl::InputVariable*> inputs_;
  std::vector<fl::OutputVariable*> outputs_;
};

}  // namespace bench
