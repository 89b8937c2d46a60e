#include "ir/passes/passes.hpp"

#include <array>

namespace fuzzy {

std::span<const Pass> passes() {
  static constexpr std::array list{
      Pass{"factor_lattice",
           "an activation is Maximum over rules of Minimum over memberships in [0, 1] that are never NaN (fuzzc's): "
           "min and max are then exact, commutative, associative and distribute over each other",
           pass::factor_lattice},
  };
  return list;
}

}  // namespace fuzzy
