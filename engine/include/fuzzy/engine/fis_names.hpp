#pragma once
// How a FIS names what a System holds: MATLAB's membership functions as the
// fuzzylite term class with the same function (parameters reordered), and
// the AND/OR/implication/aggregation methods as norms. MATLAB's own are
// min, prod, max, probor and sum; Octave's fuzzy-logic-toolkit adds the
// algebraic, bounded, drastic, Einstein and Hamacher norms under their names.
// A System read from a FIS has tolerance 0, so the terms' tests are exact, as
// MATLAB's are.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

struct FisTerm {
  std::string_view fis;      ///< MATLAB's name, e.g. "gbellmf"
  std::string_view term;     ///< the term class in term_specs(), e.g. "Bell"
  std::size_t count;         ///< how many parameters MATLAB gives (0: Linear, one per input and a constant)
  std::array<std::size_t, 4> order;  ///< the term's parameter k is MATLAB's order[k]
  std::string_view parameters;       ///< MATLAB's names, for messages
};
[[nodiscard]] std::span<const FisTerm> fis_terms() noexcept;

/// The entry of a term class (`Triangle`), or nullptr when MATLAB has no such membership function.
[[nodiscard]] const FisTerm* fis_term_of(std::string_view term_class) noexcept;

/// A term's parameters (fuzzylite's order) in MATLAB's order.
[[nodiscard]] std::vector<double> fis_parameters(const FisTerm& entry, const std::vector<double>& parameters);

/// What MATLAB refuses in a membership function's parameters (MATLAB's order,
/// as many as it takes), and the degenerate shapes whose MATLAB step is not
/// the term class's: a message ("needs a <= b <= c"), or empty.
[[nodiscard]] std::string fis_parameter_problem(const FisTerm& entry, std::span<const double> parameters);

struct FisNorm {
  std::string_view fis;
  std::string_view norm;  ///< the class in tnorm_specs() or snorm_specs()
  bool matlab;            ///< MATLAB has it (else only Octave's toolkit)
};
[[nodiscard]] std::span<const FisNorm> fis_tnorms() noexcept;
[[nodiscard]] std::span<const FisNorm> fis_snorms() noexcept;

}  // namespace fuzzy
