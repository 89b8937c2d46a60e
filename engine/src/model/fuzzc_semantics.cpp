// What a System in fuzzc's semantics holds, read back in fuzzc's own terms: its
// input terms as the thesis's shapes (each a fuzzylite class in the System,
// computed by the ramps of fuzzy/engine/shapes.hpp), its inputs' extents, its
// operators by the .fuzzy file's names.

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"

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

Range fuzzc_extent(const SystemInput& input) { return fuzzc_extent(input.low, input.high, input.terms); }

Range fuzzc_extent(double low, double high, std::span<const Term> terms) {
  const bool ranged = std::isfinite(low) && std::isfinite(high);
  Range range{ranged ? low : INFINITY, ranged ? high : -INFINITY};
  for (const Term& t : terms)
    for (const double b : t.parameters) range.low = std::min(range.low, b), range.high = std::max(range.high, b);
  return range;
}

Operators fuzzc_operators(const System& system) {
  const bool outputs = !system.outputs.empty();
  return fuzzc_operators(system.blocks.empty() ? no_operator : system.blocks.front().conjunction,
                         outputs ? system.outputs.front().aggregation : no_operator,
                         outputs ? system.outputs.front().defuzzifier.spec : no_operator);
}

Operators fuzzc_operators(std::size_t tnorm, std::size_t snorm, std::size_t defuzzifier) {
  Operators ops;
  const auto named = [](const auto& specs, auto matches) {
    for (std::size_t i = 0; i < specs.size(); ++i)
      if (matches(specs[i])) return i;
    throw std::logic_error("fuzzc semantics has no such operator");
  };
  if (tnorm != no_operator) {
    const std::string_view conjunction = tnorm_specs()[tnorm].keyword;
    ops.conjunction = named(conjunction_specs, [&](const ConjunctionSpec& c) { return c.fll == conjunction; });
  }
  if (defuzzifier != no_operator) {
    const std::string_view aggregation = snorm == no_operator ? "" : snorm_specs()[snorm].keyword;
    ops.aggregation = named(aggregation_specs, [&](const AggregationSpec& a) { return a.fll_disjunction == aggregation; });
    const std::string_view weighted = weighted_defuzzifier_specs()[defuzzifier].keyword;
    ops.defuzzifier = named(defuzzifier_specs, [&](const DefuzzifierSpec& d) { return d.fll.substr(0, d.fll.find(' ')) == weighted; });
  }
  return ops;
}

}  // namespace fuzzy
