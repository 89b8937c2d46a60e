#include "fuzzy/tune/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace fuzzy::tune {
namespace {

std::string held_text(double held, double upper) {
  if (std::isnan(held)) return "-";
  return held >= upper ? fmt::format(">= {:.0f}", upper) : fmt::format("{:.2f}", held);
}

}  // namespace

std::string report(const std::string& file, const Tuning& tuning, const Search& search, const Score& before, const std::string& algorithms,
                   double seconds) {
  const Settings& settings = tuning.settings();
  const auto& best = search.visits[search.best];
  std::string out = fmt::format("# fuzzc tune {}\n\n", file);
  out += fmt::format("{} parameters; {}; {} evaluations in {:.0f} s ({:.2f} a second, {} threads).\n", tuning.groups().size(), algorithms,
                     search.visits.size(), seconds, static_cast<double>(search.visits.size()) / seconds,
                     std::max(1u, std::thread::hardware_concurrency()));
  out += fmt::format("Plant: nonlinear, 100 Hz, {} Runge-Kutta steps a sample, |e| <= {} V, bd = {}; users q = {}.\n",
                     settings.test.conditions.substeps, settings.test.conditions.voltage_limit, settings.bd, fmt::join(settings.users, ", "));
  out += fmt::format("Score: {}{:.3g} per rad·s of the thesis scenario's mean integral of |phi1| + |phi3|, {:.3g} per rad of that of "
                     "|vel_right| + |vel_left|, {:.3g} per volt of its total variation of e, {:.3g} per volt of its peak |e|.\n\n",
                     settings.held_torque ? fmt::format("the smallest torque held for {} s with every rung of {} N·m below it (to {} N·m{}) less ",
                                                        settings.test.seconds, settings.test.step, settings.test.tolerance,
                                                        std::isinf(settings.torque_target)
                                                            ? ""
                                                            : fmt::format("; counted up to {} N·m", settings.torque_target))
                                          : "minus ",
                     settings.lean_weight, settings.tracking_weight, settings.chatter_weight, settings.voltage_weight);
  out += "## Best score over the search\n\n| evaluation | phase | score | smallest torque held [N·m] |\n|---:|---|---:|---:|\n";
  double best_so_far = -INFINITY;
  for (std::size_t i = 0; i < search.visits.size(); ++i) {
    const auto& v = search.visits[i];
    if (!(v.score.value > best_so_far)) continue;
    best_so_far = v.score.value;
    out += fmt::format("| {} | {} | {:.4f} | {} |\n", i + 1, v.phase, v.score.value,
                       v.score.users.empty() ? "-" : held_text(v.score.worst_held(), settings.test.upper));
  }
  out += "\n## Parameters\n\n| parameter | factor | numbers (FILE → tuned) |\n|---|---:|---|\n";
  const std::vector<double> ones(tuning.groups().size(), 1.0);
  const auto was = tuning.texts(ones), now = tuning.texts(best.factors);
  for (std::size_t g = 0; g < tuning.groups().size(); ++g) {
    std::vector<std::string> changes;
    for (const std::size_t s : tuning.groups()[g].sites) {
      const std::string change = fmt::format("{} → {}", was[s], now[s]);
      if (std::find(changes.begin(), changes.end(), change) == changes.end()) changes.push_back(change);
    }
    out += fmt::format("| {} | {:.4f} | {} |\n", tuning.groups()[g].name, best.factors[g], fmt::join(changes, ", "));
  }
  out += "\n## Users (FILE → tuned; the thesis scenario but for the torque held)\n\n"
         "| q | torque held [N·m] | peak abs(phi1 + phi3) [rad] | peak abs(phi1) [rad] | ∫ abs(phi1) + abs(phi3) [rad·s] "
         "| ∫ abs(vel_right) + abs(vel_left) [rad] | Σ abs(Δe) [V] | peak abs(e) [V] |\n|---:|---|---|---|---|---|---|---|\n";
  for (std::size_t u = 0; u < best.score.users.size(); ++u) {
    const auto &a = before.users[u], &b = best.score.users[u];
    out += fmt::format("| {} | {} → {} | {:.4f} → {:.4f} | {:.4f} → {:.4f} | {:.4f} → {:.4f} | {:.3f} → {:.3f} | {:.0f} → {:.0f} | {:.2f} → {:.2f} |\n",
                       settings.users[u], held_text(a.held, settings.test.upper), held_text(b.held, settings.test.upper), a.peak_lean,
                       b.peak_lean, a.peak_trunk, b.peak_trunk, a.integral, b.integral, a.tracking, b.tracking, a.chatter, b.chatter,
                       a.peak_voltage, b.peak_voltage);
  }
  return out;
}

std::string history_csv(const Tuning& tuning, const Search& search) {
  std::string out = "evaluation,phase,score,best,smallest_held";
  for (const auto& g : tuning.groups()) out += fmt::format(",\"{}\"", g.name);
  out += '\n';
  double best = -INFINITY;
  for (std::size_t i = 0; i < search.visits.size(); ++i) {
    const auto& v = search.visits[i];
    best = std::max(best, v.score.value);
    out += fmt::format("{},{},{:.17g},{:.17g},{}", i + 1, v.phase, v.score.value, best,
                       v.score.users.empty() ? std::string("nan") : fmt::format("{:.17g}", v.score.worst_held()));
    for (const double f : v.factors) out += fmt::format(",{:.17g}", f);
    out += '\n';
  }
  return out;
}

}  // namespace fuzzy::tune
