#include "fuzzy/plant/scenario.hpp"

#include <cmath>

#include "fuzzy/engine/csv.hpp"

namespace fuzzy::plant {

Scenario thesis_scenario(double q) {
  constexpr std::size_t n = 2400;
  Scenario s;
  s.name = "thesis";
  for (std::size_t k = 0; k <= n; ++k) {
    // Scilab: M1 = M1 * propo^3.
    s.M1.push_back((k < 600 ? 5.0 : k < 1200 ? -5.0 : 0.0) * std::pow(q, 3));
    s.h.push_back(k >= 300 && k <= 900 ? 1.0 : k >= 1500 && k <= 2100 ? -1.0 : 0.0);
    s.f.push_back(k >= 600 && k < 1200 ? 3.0 : k >= 1200 && k <= 1800 ? -1.0 : 0.0);
  }
  return s;
}

Scenario constant_torque(double M1, double seconds) {
  const auto samples = static_cast<std::size_t>(std::lround(seconds / sample_time)) + 1;
  Scenario s;
  s.name = "m1:" + csv::format_number(M1);
  s.M1.assign(samples, M1);
  s.h.assign(samples, 0.0);
  s.f.assign(samples, 0.0);
  return s;
}

Scenario scenario_from_csv(const std::string& text, const std::string& name) {
  const auto table = csv::parse(text);
  const std::vector<std::string> columns{"t", "M1", "h", "f"};
  const auto rows = csv::numbers(table, columns);
  if (rows.empty()) throw csv::Error(0, "the profile has no rows");
  Scenario s;
  s.name = name;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double expected = static_cast<double>(k) * sample_time;
    if (!(std::abs(rows[k][0] - expected) <= 1e-9 * std::max(1.0, expected)))
      throw csv::Error(table.lines[k], "t = " + csv::format_number(rows[k][0]) + " but row " + std::to_string(k) +
                                            " should be at t = " + csv::format_number(expected) + " (one row per 0.01 s from 0)");
    for (const double v : rows[k])
      if (!std::isfinite(v)) throw csv::Error(table.lines[k], "values must be finite");
    s.M1.push_back(rows[k][1]);
    s.h.push_back(rows[k][2]);
    s.f.push_back(rows[k][3]);
  }
  return s;
}

}  // namespace fuzzy::plant
