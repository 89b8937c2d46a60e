#include "fuzzy/engine/system_checks.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fuzzy {
namespace {

/// How many of the output's `resolution` sample points fall where the term
/// exceeds the tolerance, and how wide that stretch is, measured on a grid
/// 16 times finer.
struct Support {
  int samples = 0;
  double width = 0;
};

Support support(const Term& term, const SystemOutput& out, const TermContext& context) {
  const int n = out.defuzzifier.resolution;
  const double dx = (out.high - out.low) / n;
  Support s;
  for (int i = 0; i < n; ++i)
    if (term.membership(out.low + (i + 0.5) * dx, context) > context.tolerance.epsilon) ++s.samples;
  const int fine = 16 * n;
  const double fx = (out.high - out.low) / fine;
  for (int i = 0; i < fine; ++i)
    if (term.membership(out.low + (i + 0.5) * fx, context) > context.tolerance.epsilon) s.width += fx;
  return s;
}

}  // namespace

std::vector<SystemWarning> warnings(const System& system) {
  std::vector<SystemWarning> out;
  // Linear and Function terms read variables; sets on an integrated output rarely do, and 0 stands in for them here.
  const std::vector<double> inputs(system.inputs.size(), 0.0), outputs(system.outputs.size(), 0.0);
  const TermContext context{system.tolerance, inputs, outputs};
  for (const SystemOutput& o : system.outputs) {
    if (o.defuzzifier.family != Defuzzifier::Family::integral || !std::isfinite(o.low + o.high)) continue;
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
      const Support s = support(t, o, context);
      if (s.width > 0 && s.samples < min_samples) {
        const int needed = static_cast<int>(std::ceil(min_samples * (o.high - o.low) / s.width));
        out.push_back({o.origin, fmt::format("resolution {} samples term '{}' of output '{}' at {} point{} (it is {:.3g} wide); "
                                             "give at least {}",
                                             o.defuzzifier.resolution, t.name, o.name, s.samples, s.samples == 1 ? "" : "s", s.width, needed)});
      }
    }
  }
  return out;
}

}  // namespace fuzzy
