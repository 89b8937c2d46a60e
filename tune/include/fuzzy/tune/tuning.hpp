#pragma once
// A vehicle controller's numbers as a search sees them: groups of numbers that
// move by one factor each, and the score of any factors on the nonlinear plant
// (the thesis scenario for each user, then the largest torque each holds).
//
// A candidate is the file's text with new numbers in place, loaded like any file
// (in any semantics) and run by the in-process evaluator (fuzzy::SystemEvaluator):
// it reads the IR, so a candidate changes without recompiling, and it equals the
// generated header bit for bit (tests/engine), so the scores hold for the header too.

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fuzzy/dsl/parameters.hpp"
#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/system.hpp"
#include "fuzzy/plant/holding.hpp"

namespace fuzzy::tune {

/// One parameter: a factor on some numbers of the file.
struct Group {
  std::string name;
  std::vector<std::size_t> sites;
  double low = 0.25, high = 4.0;
};

/// Where the vehicle's signals sit in the model's inputs and outputs.
struct Wiring {
  std::array<std::size_t, 5> inputs{};  ///< in WheelInputs order
  std::array<std::size_t, 2> outputs{};  ///< e_right, e_left
};
/// The wiring of a controller that reads phi3, phi3_dot, vel_right, vel_left and curv and
/// sets e_right and e_left; nullopt, with `why`, for any other.
[[nodiscard]] std::optional<Wiring> wiring_of(const System& model, std::string& why);

struct Settings {
  std::vector<double> users{0.8, 1.0, 1.2};
  double bd = plant::bd_anexo_b;
  plant::HoldingTest test;
  bool held_torque = true;
  double lean_weight = 0.1, voltage_weight = 0.01, tracking_weight = 0.1, chatter_weight = 1e-4;
  int digits = 3;
  double torque_target = INFINITY;  ///< N·m: held torque beyond it earns nothing
};

/// How one user fares under a candidate.
struct UserScore {
  bool standing = false;     ///< through the thesis scenario
  double peak_lean = 0;      ///< max |phi1 + phi3| in it (the trunk from vertical), rad
  double peak_trunk = 0;     ///< max |phi1| in it (the trunk against the frame), rad
  double integral = 0;       ///< of |phi1| + |phi3| over it, rad·s
  double tracking = 0;       ///< of |vel_right| + |vel_left| over it, rad
  double chatter = 0;        ///< sum of |e[k] - e[k-1]| over it and both motors, V
  double peak_voltage = 0;   ///< max |e| in it, V
  double held = std::nan("");  ///< the largest constant torque held, N·m (when it was searched)
};

struct Score {
  double value = -2000;  ///< what the search maximises
  std::vector<UserScore> users;
  [[nodiscard]] double worst_held() const;
};

/// The search's view of the file: its numbers, the groups, and the score of any factors.
class Tuning {
 public:
  Tuning(dsl::Source source, std::vector<dsl::NumberSite> sites, std::vector<Group> groups, Settings settings, Wiring wiring);

  [[nodiscard]] const std::vector<Group>& groups() const noexcept { return groups_; }
  [[nodiscard]] const std::vector<dsl::NumberSite>& sites() const noexcept { return sites_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }

  /// Each site's text under `factors` (one per group): rounded as written.
  [[nodiscard]] std::vector<std::string> texts(const std::vector<double>& factors) const;
  /// The file as it would be written under `factors`, in the canonical layout.
  [[nodiscard]] std::string text(const std::vector<double>& factors) const;
  /// The peak leans the constraint compares with (FILE's own controller's).
  void set_reference(const Score& s) { reference_ = s.users; }
  /// The score of `factors`; the held torque of every user, or (what the
  /// objective needs) only of the weakest, the others' then lower bounds.
  [[nodiscard]] Score score(const std::vector<double>& factors, bool every_user = false) const;

 private:
  [[nodiscard]] bool ordered(const std::vector<std::string>& texts) const;

  dsl::Source source_;
  std::vector<dsl::NumberSite> sites_;
  std::vector<Group> groups_;
  Settings settings_;
  Wiring wiring_;
  std::vector<plant::Parameters> people_;
  std::vector<UserScore> reference_;
};

}  // namespace fuzzy::tune
