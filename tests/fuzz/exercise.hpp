#pragma once
// What both system fuzz targets do with a System that reads: evaluate it, in
// order on one state, on its own parameters and on ±0, ±1e300, ±inf and NaN;
// `fuzzc import` must refuse with ImportError or write a .fuzzy file that
// means the same system (it checks that itself: a logic_error is a finding).

#include <cmath>
#include <vector>

#include "fuzzy/dsl/import.hpp"
#include "fuzzy/engine/inference.hpp"

namespace fuzz {

/// False for a system too large to evaluate quickly (valid, only slow).
inline bool exercise(const fuzzy::System& system) {
  if (system.inputs.size() > 16) return false;
  std::size_t work = 0;
  for (const auto& o : system.outputs) work += static_cast<std::size_t>(o.defuzzifier.resolution) * (o.terms.size() + 1);
  if (work > 1'000'000) return false;

  const double specials[] = {0.0, -0.0, 1e300, -1e300, INFINITY, -INFINITY, NAN};
  fuzzy::SystemState state = fuzzy::initial_state(system);
  std::vector<double> x(system.inputs.size());
  for (std::size_t round = 0; round < 10; ++round) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& terms = system.inputs[i].terms;
      const auto* p = terms.empty() ? nullptr : &terms[(round + i) % terms.size()].parameters;
      x[i] = round < 4 && p != nullptr && !p->empty() ? (*p)[round % p->size()] : specials[(round + i) % 7];
    }
    (void)fuzzy::evaluate(system, x, state);
  }
  try {
    (void)fuzzy::dsl::to_fuzzy(system);
  } catch (const fuzzy::dsl::ImportError&) {
  }
  return true;
}

}  // namespace fuzz
