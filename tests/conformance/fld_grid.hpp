#pragma once
// The inputs of a fuzzylite example's .fld table, as fuzzylite's FldExporter
// computed them (fuzzylite/src/imex/FldExporter.cpp, v6.0): r = 1023 steps for
// one input, floor(1024^(1/n)) - 1 for n, x = low + k · (high - low) / r, the
// last input varying fastest. fld_test.cpp checks that they print as the table.

#include <cmath>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace conformance {

inline std::vector<std::vector<double>> fld_grid(const fuzzy::System& system) {
  const std::size_t n = system.inputs.size();
  const int steps = n == 1 ? 1023 : static_cast<int>(std::pow(1024.0, 1.0 / static_cast<double>(n))) - 1;
  std::vector<int> k(n, 0);
  std::vector<std::vector<double>> out;
  for (;;) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = system.inputs[i].low + k[i] * (system.inputs[i].high - system.inputs[i].low) / steps;
    out.push_back(std::move(x));
    std::size_t i = n;
    while (i > 0 && k[i - 1] == steps) k[--i] = 0;
    if (i == 0) break;
    ++k[i - 1];
  }
  return out;
}

}  // namespace conformance
