#pragma once
// fuzzylite 6 compares every number through one tolerance (its `macheps`,
// 1e-6 by default): two values closer than it are equal. Its terms, hedges,
// norms, activation methods and defuzzifiers all decide their branches with
// these tests, so a system that means what fuzzylite computes must too.

#include <cmath>

namespace fuzzy {

struct Tolerance {
  double epsilon = 1e-6;
  bool operator==(const Tolerance&) const = default;

  [[nodiscard]] bool eq(double a, double b) const noexcept {
    return a == b || std::abs(a - b) < epsilon || (std::isnan(a) && std::isnan(b));
  }
  [[nodiscard]] bool lt(double a, double b) const noexcept { return !eq(a, b) && a < b; }
  [[nodiscard]] bool le(double a, double b) const noexcept { return eq(a, b) || a < b; }
  [[nodiscard]] bool gt(double a, double b) const noexcept { return !eq(a, b) && a > b; }
  [[nodiscard]] bool ge(double a, double b) const noexcept { return eq(a, b) || a > b; }
};

/// min and max that skip a NaN argument (fuzzylite's Op::min, Op::max).
[[nodiscard]] inline double min_skip_nan(double a, double b) noexcept {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a < b ? a : b;
}
[[nodiscard]] inline double max_skip_nan(double a, double b) noexcept {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a > b ? a : b;
}

}  // namespace fuzzy
