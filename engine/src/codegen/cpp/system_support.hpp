#pragma once
// The support code of a System header (system_support.cpp): what the evaluation's
// body runs on, written to the extent the body needs it.

#include <set>
#include <string>

namespace fuzzy::system_code {

/// What a header's evaluation body uses, found while writing it.
struct SupportNeeds {
  bool single = false;        ///< --scalar float (the text is still double's: the writer rewrites it)
  double tolerance = 0;       ///< fuzzylite's comparisons through it; 0: MATLAB's exact ones
  bool paired = false;        ///< two outputs share one evaluation's lanes: vector_ops::pair()
  bool paired_terms = false;  ///< two terms share them: vector_ops::second()
  bool thresholds = false;    ///< a scan reads each sample's gt threshold: vector_ops::gt_from()
  bool ranked = false;        ///< Highest or Lowest activation: the ranking helper
  bool rule_lanes = false;    ///< rules side by side in lanes: rule_sums, each_vector, sum_lanes
  std::set<std::string> libm;      ///< the C library functions wrapped per lane
  std::set<std::string> helpers;   ///< the term classes whose membership helpers are called
  std::set<std::string> inverses;  ///< and whose Tsukamoto inverses
};

/// The text of the header's detail:: support code: vector_ops and the helpers `needs` names.
[[nodiscard]] std::string support_code(const SupportNeeds& needs);

/// v as a C++ literal of the header's scalar: double, or float (v rounded to float first,
/// then its shortest digits, suffixed f).
[[nodiscard]] std::string literal(double v, bool single);

}  // namespace fuzzy::system_code
