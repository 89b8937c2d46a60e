#include "fuzzy/engine/system_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace fuzzy {
namespace {

/// The points an output's integrating defuzzifier samples: fuzzylite's
/// `resolution` cell middles, or MATLAB's `points` from end to end.
struct Grid {
  int count;
  bool ends;  ///< MATLAB's, both ends included
  [[nodiscard]] double at(int i, double low, double high) const {
    return ends ? low + (high - low) / (count - 1) * i : low + (i + 0.5) * ((high - low) / count);
  }
};

/// How many of the grid's points fall where the term exceeds the tolerance,
/// and how wide that stretch is, measured on a grid 16 times finer.
struct Support {
  int samples = 0;
  double width = 0;
};

Support support(const Term& term, const SystemOutput& out, const Grid& grid, const TermContext& context) {
  Support s;
  for (int i = 0; i < grid.count; ++i)
    if (term.membership(grid.at(i, out.low, out.high), context) > context.tolerance.epsilon) ++s.samples;
  const int fine = 16 * grid.count;
  const double fx = (out.high - out.low) / fine;
  for (int i = 0; i < fine; ++i)
    if (term.membership(out.low + (i + 0.5) * fx, context) > context.tolerance.epsilon) s.width += fx;
  return s;
}

std::optional<Grid> grid_of(const Defuzzifier& d) {
  if (d.family == Defuzzifier::Family::integral) return Grid{d.resolution, false};
  if (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify) return Grid{d.resolution, true};
  return std::nullopt;
}

}  // namespace

std::vector<SystemWarning> warnings(const System& system) {
  std::vector<SystemWarning> out;
  // Linear and Function terms read variables; sets on an integrated output rarely do, and 0 stands in for them here.
  const std::vector<double> inputs(system.inputs.size(), 0.0), outputs(system.outputs.size(), 0.0);
  const TermContext context{system.tolerance, inputs, outputs, system.semantics};
  for (const SystemOutput& o : system.outputs) {
    if (o.defuzzifier.family == Defuzzifier::Family::weighted && o.defuzzifier.type != WeightedType::takagi_sugeno)
      for (const Term& t : o.terms)
        if (!term_specs()[t.spec].monotonic && !term_specs()[t.spec].takagi_sugeno)
          out.push_back({o.origin, fmt::format("term '{}' of output '{}' is not monotonic, so its Tsukamoto defuzzifier cannot invert it: "
                                               "fuzzylite takes the term's membership at the activation degree instead, and so does fuzzc",
                                               t.name, o.name)});
    const auto grid = grid_of(o.defuzzifier);
    if (!grid || !std::isfinite(o.low + o.high)) continue;
    const double beyond = 1e-9 * (o.high - o.low);
    for (const Term& t : o.terms) {
      for (const double edge : {o.low, o.high}) {
        const double x = edge == o.low ? edge - beyond : edge + beyond;
        const double mu = t.membership(x, context);
        if (mu > cut_off_warning)
          out.push_back({o.origin, fmt::format("term '{}' of output '{}' is {:.3g} just beyond the range's end at {}: the defuzzifier "
                                               "leaves out the part of the set past it",
                                               t.name, o.name, mu, edge)});
      }
      const Support s = support(t, o, *grid, context);
      if (s.width > 0 && s.samples < min_samples) {
        const int needed = static_cast<int>(std::ceil(min_samples * (o.high - o.low) / s.width)) + (grid->ends ? 1 : 0);
        out.push_back({o.origin, fmt::format("{} {} samples term '{}' of output '{}' at {} point{} (it is {:.3g} wide); give at least {}",
                                             grid->ends ? "the number of points" : "resolution", grid->count, t.name, o.name, s.samples,
                                             s.samples == 1 ? "" : "s", s.width, needed)});
      }
    }
  }
  return out;
}

}  // namespace fuzzy
