// fuzzc's input terms: the thesis's shapes as fuzzylite's classes name them,
// each computed by the ramps of fuzzy/engine/shapes.hpp.

#include <stdexcept>
#include <string>

#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy {

double fuzzc_membership(const Term& term, double x) {
  const std::string_view keyword = term_specs()[term.spec].keyword;
  const auto& p = term.parameters;
  Ramps ramps;
  if (keyword == "Triangle") {
    ramps = {detail::rising(p[0], p[1]), detail::falling(p[1], p[2])};
  } else if (keyword == "Trapezoid") {
    ramps = {detail::rising(p[0], p[1]), detail::falling(p[2], p[3])};
  } else if (keyword == "Ramp") {  // shoulder_right(a, b) is Ramp(a, b), shoulder_left(a, b) Ramp(b, a)
    const Ramp edge = p[0] < p[1] ? detail::rising(p[0], p[1]) : detail::falling(p[1], p[0]);
    ramps = {edge, edge};
  } else {
    throw std::logic_error("fuzzc semantics has no term class " + std::string(keyword));
  }
  return membership(ramps, x);
}

}  // namespace fuzzy
