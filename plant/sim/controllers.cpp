// segway-sim's controllers: the generated fuzzy headers and the LQRs, and a run of one on a plant.

#include <fmt/format.h>

#include "sim.hpp"
#include "segway.hpp"        // generated from rules/segway.fuzzy at build time
#include "segway_tuned.hpp"  // and from rules/segway_tuned.fuzzy (fuzzc tune)

namespace segway_sim {
namespace {

/// The 100 Hz LQR gain, designed once like K_ot: q = 1, Anexo A's friction.
const Matrix26& discrete_gain() {
  static const Matrix26 K = [] {
    const auto plant = sample(linearise(thesis_parameters(1.0, bd_anexo_a)));
    return Matrix26(dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R()).K);
  }();
  return K;
}

/// The 100 Hz LQR gain designed like discrete_gain() on the corrected linear model.
const Matrix26& corrected_gain() {
  static const Matrix26 K = [] {
    const auto plant = sample(linearise_at_rest(thesis_parameters(1.0, bd_anexo_a)));
    return Matrix26(dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R()).K);
  }();
  return K;
}

/// Whether `controller` holds a constant M1 for `seconds`: no state past the bound, the user not fallen.
bool holds(std::string_view controller, double q, double bd, double M1, const PlantChoice& plant, double seconds) {
  const Trajectory t = simulate(controller, q, bd, constant_torque(M1, seconds), plant);
  return !t.diverged_at && !t.fell_at;
}

}  // namespace

bool is_fuzzy(std::string_view controller) { return controller.starts_with("fuzzy"); }

FuzzyController fuzzy_controller(std::string_view controller) {
  return controller == "fuzzy-tuned" ? generated_voltages<segway_tuned::Inputs> : generated_voltages<segway::Inputs>;
}

BatchFuzzyController fuzzy_batch(std::string_view controller) {
  return controller == "fuzzy-tuned" ? generated_batch<segway_tuned::InputArrays, segway_tuned::OutputArrays>()
                                     : generated_batch<segway::InputArrays, segway::OutputArrays>();
}

double default_bd(std::string_view controller) { return is_fuzzy(controller) ? bd_anexo_b : bd_anexo_a; }

Matrix26 gain_of(std::string_view controller) {
  return controller == "lqr" ? published_K() : controller == "lqr-discrete" ? discrete_gain() : corrected_gain();
}

Trajectory simulate(std::string_view controller, const Parameters& p, const Scenario& scenario, const PlantChoice& plant) {
  Trajectory t;
  if (plant.model == "nonlinear") {
    const Matrix62 S = command_offsets();
    const Matrix26 K = gain_of(controller);
    if (is_fuzzy(controller))
      run_nonlinear(p, scenario, [fuzzy = fuzzy_controller(controller)](const Vector6& x, double h, double f) { return fuzzy(wheel_inputs(x, h, f)); },
                    plant.conditions, t);
    else
      run_nonlinear(p, scenario, [&](const Vector6& x, double h, double f) {
        const Eigen::Vector2d u = K * (x + S * Eigen::Vector2d(h, f));
        return std::array<double, 2>{u[0], u[1]};
      }, plant.conditions, t);
    t.controller = controller;
  } else {
    const LinearModel model = plant.model == "linear" ? linearise_at_rest(p) : linearise(p);
    if (is_fuzzy(controller)) {
      t = run_fuzzy(sample(model), scenario, fuzzy_controller(controller));
      t.controller = controller;
    }
    else if (controller == "lqr") t = run_lqr_observer(model, scenario, published_K(), published_observer_gain());
    else if (controller == "lqr-discrete") t = run_lqr_discrete(sample(model), scenario, discrete_gain());
    else {
      t = run_lqr_discrete(sample(model), scenario, corrected_gain());
      t.controller = controller;
    }
  }
  t.q = p.q;
  t.bd = p.bd;
  return t;
}

Trajectory simulate(std::string_view controller, double q, double bd, const Scenario& scenario, const PlantChoice& plant) {
  return simulate(controller, thesis_parameters(q, bd), scenario, plant);
}

LinearModel linear_model(const std::string& name, const Parameters& p) { return name == "linear" ? linearise_at_rest(p) : linearise(p); }

double bisected_limit(std::string_view controller, double q, double bd, const PlantChoice& plant, double seconds, double upper) {
  return largest_bounded_torque([&](double m) { return holds(controller, q, bd, m, plant, seconds); }, upper);
}

std::string limit_string(double limit) {
  return limit >= limit_search_upper ? fmt::format(">= {:.0f}", limit_search_upper) : fmt::format("{:.2f}", limit);
}

}  // namespace segway_sim
