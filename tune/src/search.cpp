#include "fuzzy/tune/search.hpp"

#include <cmath>

namespace fuzzy::tune {
namespace {

double objective(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
  auto& search = *static_cast<Search*>(data);
  std::vector<double> factors;
  for (const double v : x) factors.push_back(std::exp(v));
  Score s = search.tuning->score(factors);
  const double value = s.value;
  search.visits.push_back({search.phase, std::move(factors), std::move(s)});
  if (value > search.visits[search.best].score.value) search.best = search.visits.size() - 1;
  return value;
}

}  // namespace

std::optional<nlopt::algorithm> algorithm_named(std::string_view name, bool global) {
  if (global && name == "crs2") return nlopt::GN_CRS2_LM;
  if (global && name == "isres") return nlopt::GN_ISRES;
  if (!global && name == "bobyqa") return nlopt::LN_BOBYQA;
  if (!global && name == "cobyla") return nlopt::LN_COBYLA;
  return std::nullopt;
}

void run_phase(Search& search, nlopt::algorithm algorithm, std::string phase, std::size_t evaluations, std::vector<double>& x) {
  if (evaluations == 0) return;
  nlopt::opt opt(algorithm, static_cast<unsigned>(x.size()));
  std::vector<double> low, high;
  for (const auto& g : search.tuning->groups()) {
    low.push_back(std::log(g.low));
    high.push_back(std::log(g.high));
  }
  opt.set_lower_bounds(low);
  opt.set_upper_bounds(high);
  opt.set_max_objective(objective, &search);
  opt.set_maxeval(static_cast<int>(evaluations));
  // The numbers are written to a few digits: steps below that change nothing.
  opt.set_xtol_abs(1e-4);
  search.phase = std::move(phase);
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // it stopped where rounding hides further progress; the best visit stands
  }
  x.clear();
  for (const double f : search.visits[search.best].factors) x.push_back(std::log(f));
}

}  // namespace fuzzy::tune
