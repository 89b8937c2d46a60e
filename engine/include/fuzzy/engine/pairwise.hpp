#pragma once
// The order in which every fuzzc evaluator adds up a defuzzifier's sums:
// adjacent pairs, level by level, an odd one out carried up —
// ((v0 + v1) + (v2 + v3)) + v4. Against a left-to-right sum it halves the chain
// of dependent additions in the generated code; all evaluators use it, so they
// still agree to the bit.

#include <span>
#include <string>
#include <vector>

namespace fuzzy {

/// The sum of `values` in pairwise order, 0 for none. Overwrites `values`.
template <class T>
[[nodiscard]] T pairwise_sum(std::span<T> values) noexcept {
  if (values.empty()) return T(0);
  for (std::size_t n = values.size(); n > 1; n = (n + 1) / 2) {
    for (std::size_t i = 0; i + 1 < n; i += 2) values[i / 2] = values[i] + values[i + 1];
    if (n % 2 == 1) values[n / 2] = values[n - 1];
  }
  return values[0];
}

/// The same sum as C++ source over the terms' expressions, for the generated code.
[[nodiscard]] inline std::string pairwise_sum_text(std::vector<std::string> terms, const std::string& zero) {
  if (terms.empty()) return zero;
  while (terms.size() > 1) {
    std::vector<std::string> next;
    for (std::size_t i = 0; i + 1 < terms.size(); i += 2) next.push_back("(" + terms[i] + " + " + terms[i + 1] + ")");
    if (terms.size() % 2 == 1) next.push_back(terms.back());
    terms = std::move(next);
  }
  const std::string& sum = terms.front();
  return sum.front() == '(' ? sum.substr(1, sum.size() - 2) : sum;
}

}  // namespace fuzzy
