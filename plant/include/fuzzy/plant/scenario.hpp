#pragma once
// What the user does: hip torque M1 and the turn and forward commands h, f,
// one value per sample k = 0 .. N at T = 0.01 s.

#include <string>
#include <vector>

namespace fuzzy::plant {

inline constexpr double sample_time = 0.01;  ///< T, both listings

struct Scenario {
  std::string name;
  std::vector<double> M1, h, f;  ///< per sample, equally long
  [[nodiscard]] std::size_t samples() const noexcept { return M1.size(); }
};

/// Sections 6.1-6.3 (digest §7), sample-exact, for 24 s (k = 0 .. 2400):
/// M1 = 5 for k < 600, -5 for 600 <= k < 1200, 0 after, times q³;
/// h = 1 for 300 <= k <= 900, -1 for 1500 <= k <= 2100;
/// f = 3 for 600 <= k < 1200, -1 for 1200 <= k <= 1800.
[[nodiscard]] Scenario thesis_scenario(double q);

/// A constant hip torque with h = f = 0, for `seconds` (24 s: the thesis's test of limits).
[[nodiscard]] Scenario constant_torque(double M1, double seconds = 24.0);

/// A user profile from CSV text with columns t, M1, h, f (others ignored) and
/// one row per sample, t = k T. Throws csv::Error naming the line when a row's t is off.
[[nodiscard]] Scenario scenario_from_csv(const std::string& text, const std::string& name);

}  // namespace fuzzy::plant
