#pragma once
// What segway-sim's commands share: the controllers and how a run drives the
// plant, the command line's options, and one function per command (each in
// its own file, main.cpp dispatching).

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/lqr.hpp"
#include "fuzzy/plant/nonlinear_loop.hpp"

namespace segway_sim {

using namespace fuzzy::plant;

inline constexpr int exit_ok = 0, exit_bad_input = 1, exit_usage = 2, exit_internal = 3;
inline constexpr std::array<std::string_view, 5> controllers{"fuzzy", "fuzzy-tuned", "lqr", "lqr-discrete", "lqr-corrected"};

/// A command line segway-sim cannot run: exit 2, with the message.
struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- controllers (controllers.cpp) ----

[[nodiscard]] bool is_fuzzy(std::string_view controller);
using FuzzyController = std::array<double, 2> (*)(const WheelInputs&);
/// The generated header of rules/segway.fuzzy (fuzzy) or rules/segway_tuned.fuzzy (fuzzy-tuned).
[[nodiscard]] FuzzyController fuzzy_controller(std::string_view controller);
/// The header's structure-of-arrays form, for runs advanced together.
[[nodiscard]] BatchFuzzyController fuzzy_batch(std::string_view controller);
/// The friction the thesis ran each controller with: Anexo B's for fuzzy, Anexo A's otherwise.
[[nodiscard]] double default_bd(std::string_view controller);
/// The state-feedback gain of an LQR controller.
[[nodiscard]] Matrix26 gain_of(std::string_view controller);
/// The linear model `name` names: Anexo A's (thesis) or the nonlinear plant's Jacobian at rest (linear).
[[nodiscard]] LinearModel linear_model(const std::string& name, const Parameters& p);

/// Which plant a run drives, and (for the nonlinear one) how.
struct PlantChoice {
  std::string model = "thesis";
  Conditions conditions;
};

[[nodiscard]] Trajectory simulate(std::string_view controller, const Parameters& p, const Scenario& scenario, const PlantChoice& plant);
[[nodiscard]] Trajectory simulate(std::string_view controller, double q, double bd, const Scenario& scenario, const PlantChoice& plant = {});

inline constexpr double limit_search_upper = 1000.0;
/// The largest constant M1 in [0, upper] held for `seconds`, by bisection to 0.01 N·m.
[[nodiscard]] double bisected_limit(std::string_view controller, double q, double bd, const PlantChoice& plant, double seconds = 24.0,
                                    double upper = limit_search_upper);
[[nodiscard]] std::string limit_string(double limit);

// ---- options (options.cpp) ----

struct Options {
  std::string controller;
  double q = 1.0;
  std::optional<double> bd;
  std::string scenario = "thesis";
  std::string csv, plots;
  std::string q_grid = "0.6:1.4:0.01", m1_grid = "0:40:0.25", plot;  // sweep
  PlantChoice plant;
  std::size_t runs = 200;  // montecarlo
  double spread = 0.1;
  double seconds = 24.0;  // limits
};

[[nodiscard]] double number(std::string_view option, std::string_view text);
/// The controllers of a comma-separated --controller.
[[nodiscard]] std::vector<std::string_view> listed(std::string_view text);
/// The options in `args`, each of which must be `allowed`; throws Usage.
[[nodiscard]] Options parse(const std::vector<std::string_view>& args, std::initializer_list<std::string_view> allowed,
                            bool several_controllers = false);
[[nodiscard]] Scenario scenario_named(const std::string& name, double q);
[[nodiscard]] std::string trajectory_csv(const Trajectory& t, const Scenario& s);
[[nodiscard]] std::string divergence_note(const Trajectory& t);

// ---- the commands, one file each ----

int main_job();
int run(const std::vector<std::string_view>& args);
int model(const std::vector<std::string_view>& args);
int sweep(const std::vector<std::string_view>& args);
int rhs(const std::vector<std::string_view>& args);
int montecarlo(std::vector<std::string_view> args);
int limits(const std::vector<std::string_view>& args);

}  // namespace segway_sim
