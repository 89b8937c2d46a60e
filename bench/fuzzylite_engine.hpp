#pragma once
// fuzzylite 6 running the same rules as a fuzzy::System, for side-by-side
// timing: the engine is fuzzc's FLL export (fuzzy/engine/export.hpp, which
// keeps fuzzc's meaning) read by fuzzylite's own importer. Constructing one
// sets fuzzylite's global comparison tolerance (see the .cpp).

#include <fl/Headers.h>

#include <memory>
#include <span>
#include <vector>

#include "fuzzy/engine/fuzzc_semantics.hpp"

namespace bench {

class FuzzyliteEngine {
 public:
  explicit FuzzyliteEngine(const fuzzy::System& system);
  /// fl::Engine::process on `inputs` (declaration order); the outputs in `outputs`.
  void process(std::span<const double> inputs, std::span<double> outputs);

 private:
  std::unique_ptr<fl::Engine> engine_;
  std::vector<fl::InputVariable*> inputs_;
  std::vector<fl::OutputVariable*> outputs_;
};

}  // namespace bench
