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
std::span<const FisNorm> fis_tnorms() noexcept { return tnorms; }
std::span<const FisNorm> fis_snorms() noexcept { return snorms; }

}  // namespace fuzzy
