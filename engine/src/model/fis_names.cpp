#include "fuzzy/engine/fis_names.hpp"

namespace fuzzy {
namespace {

constexpr std::array terms{
    FisTerm{"trimf", "Triangle", 3, {0, 1, 2, 0}, "a b c"},
    FisTerm{"trapmf", "Trapezoid", 4, {0, 1, 2, 3}, "a b c d"},
    FisTerm{"gaussmf", "Gaussian", 2, {1, 0, 0, 0}, "sigma c"},
    FisTerm{"gauss2mf", "GaussianProduct", 4, {1, 0, 3, 2}, "sigma1 c1 sigma2 c2"},
    FisTerm{"gbellmf", "Bell", 3, {2, 0, 1, 0}, "a b c"},
    FisTerm{"sigmf", "Sigmoid", 2, {1, 0, 0, 0}, "a c"},
    FisTerm{"dsigmf", "SigmoidDifference", 4, {1, 0, 2, 3}, "a1 c1 a2 c2"},
    FisTerm{"psigmf", "SigmoidProduct", 4, {1, 0, 2, 3}, "a1 c1 a2 c2"},
    FisTerm{"smf", "SShape", 2, {0, 1, 0, 0}, "a b"},
    FisTerm{"zmf", "ZShape", 2, {0, 1, 0, 0}, "a b"},
    FisTerm{"pimf", "PiShape", 4, {0, 1, 2, 3}, "a b c d"},
    FisTerm{"constant", "Constant", 1, {0, 0, 0, 0}, "c"},
    FisTerm{"linear", "Linear", 0, {0, 0, 0, 0}, "p1 ... pn c"},
};

constexpr std::array tnorms{
    FisNorm{"min", "Minimum", true},
    FisNorm{"prod", "AlgebraicProduct", true},
    FisNorm{"algebraic_product", "AlgebraicProduct", false},
    FisNorm{"bounded_difference", "BoundedDifference", false},
    FisNorm{"drastic_product", "DrasticProduct", false},
    FisNorm{"einstein_product", "EinsteinProduct", false},
    FisNorm{"hamacher_product", "HamacherProduct", false},
};

constexpr std::array snorms{
    FisNorm{"max", "Maximum", true},
    FisNorm{"probor", "AlgebraicSum", true},
    FisNorm{"sum", "UnboundedSum", true},
    FisNorm{"algebraic_sum", "AlgebraicSum", false},
    FisNorm{"bounded_sum", "BoundedSum", false},
    FisNorm{"drastic_sum", "DrasticSum", false},
    FisNorm{"einstein_sum", "EinsteinSum", false},
    FisNorm{"hamacher_sum", "HamacherSum", false},
};

}  // namespace

std::span<const FisTerm> fis_terms() noexcept { return terms; }

const FisTerm* fis_term_of(std::string_view term_class) noexcept {
  for (const FisTerm& t : terms)
    if (t.term == term_class) return &t;
  return nullptr;
}

std::vector<double> fis_parameters(const FisTerm& entry, const std::vector<double>& parameters) {
  if (entry.count == 0) return parameters;  // Linear: the same order
  std::vector<double> p(parameters.size());
  for (std::size_t k = 0; k < p.size(); ++k) p[entry.order[k]] = parameters[k];
  return p;
}

std::string fis_parameter_problem(const FisTerm& entry, std::span<const double> p) {
  const std::string_view f = entry.fis;
  if (f == "trimf" && !(p[0] <= p[1] && p[1] <= p[2])) return "needs a <= b <= c";
  if (f == "trapmf" && !(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3])) return "needs a <= b <= c <= d";
  if (f == "gaussmf" && p[0] == 0) return "needs sigma != 0";
  if (f == "gauss2mf" && (p[0] == 0 || p[2] == 0)) return "needs sigma1 != 0 and sigma2 != 0";
  if (f == "gbellmf" && p[0] == 0) return "needs a != 0";
  if ((f == "smf" || f == "zmf") && !(p[0] < p[1])) return "needs a < b (MATLAB's step at (a + b) / 2 otherwise has no term in fuzzc)";
  if (f == "pimf" && !(p[0] < p[1] && p[2] < p[3])) return "needs a < b and c < d (MATLAB's steps otherwise have no term in fuzzc)";
  return {};
}
std::span<const FisNorm> fis_tnorms() noexcept { return tnorms; }
std::span<const FisNorm> fis_snorms() noexcept { return snorms; }

}  // namespace fuzzy
