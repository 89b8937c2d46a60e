// fuzzc's input terms: the thesis's shapes as fuzzylite's classes name them
// (to_system), and back, each computed by the ramps of fuzzy/engine/shapes.hpp.

#include <array>
#include <span>
#include <stdexcept>
#include <string>

#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/model.hpp"

namespace fuzzy {

namespace {

/// The shape whose fuzzylite class `term` is and whose breakpoints, put back in
/// its order (into `breakpoints`), are ordered as it requires: Ramp falls for
/// shoulder_left only.
std::size_t shape_of(const Term& term, std::array<double, 4>& breakpoints) {
  const std::string_view keyword = term_specs()[term.spec].keyword;
  for (std::size_t s = 0; s < shape_specs.size(); ++s) {
    const ShapeSpec& shape = shape_specs[s];
    if (shape.fll_class != keyword || term.parameters.size() != shape.arity) continue;
    for (std::size_t k = 0; k < shape.arity; ++k) breakpoints[shape.fll_order[k]] = term.parameters[k];
    if (shape.ordered(std::span(breakpoints.data(), shape.arity))) return s;
  }
  throw std::logic_error("fuzzc semantics has no term " + std::string(keyword) + " like '" + term.name + "'");
}

}  // namespace

FuzzcShape fuzzc_shape(const Term& term) {
  std::array<double, 4> b{};
  const std::size_t s = shape_of(term, b);
  return {s, std::vector<double>(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(shape_specs[s].arity))};
}

double fuzzc_membership(const Term& term, double x) {
  std::array<double, 4> b{};
  const ShapeSpec& shape = shape_specs[shape_of(term, b)];
  return membership(shape.ramps(std::span(b.data(), shape.arity)), x);
}

}  // namespace fuzzy
