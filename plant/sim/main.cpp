// segway-sim: the thesis's closed loops on the built-in linearised plant.
//
//   segway-sim                      the main job: every controller, q = 0.8, 1.0, 1.2,
//                                   the thesis scenario; a comparison table and plots
//   segway-sim run ...              one run, as CSV and plots
//   segway-sim model ...            A, B, eigenvalues, ranks, the LQR recomputed
//   segway-sim limits ...           the largest constant M1 a controller holds

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <random>
#include <fstream>
#include <optional>
#include <sstream>

#include "fuzzy/engine/csv.hpp"
#include "fuzzy/engine/output_file.hpp"
#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/lqr.hpp"
#include "fuzzy/plant/nonlinear_loop.hpp"
#include "fuzzy/plant/parallel.hpp"
#include "fuzzy/plot/svg.hpp"
#include "plots.hpp"
#include "segway.hpp"        // generated from rules/segway.fuzzy at build time
#include "segway_tuned.hpp"  // and from rules/segway_tuned.fuzzy (fuzzc tune)

namespace {

using namespace fuzzy::plant;

constexpr int exit_ok = 0, exit_bad_input = 1, exit_usage = 2, exit_internal = 3;
constexpr std::array<std::string_view, 5> controllers{"fuzzy", "fuzzy-tuned", "lqr", "lqr-discrete", "lqr-corrected"};

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr std::string_view help = R"(usage: segway-sim [COMMAND] [OPTIONS]

The closed loops of Kiyohara (2011) on the built-in linearised vehicle + user,
sampled at 100 Hz. With no command: every controller for users q = 0.8, 1.0,
1.2 on the thesis's 24 s scenario; prints the comparison and writes plots to
./plots.

commands:
  run --controller C [--q Q] [--bd BD]
      [--scenario thesis|m1:VALUE|FILE.csv] [--csv OUT.csv] [--plots DIR]
  model [--model thesis|linear] [--q Q] [--bd BD]
      A, B, N, eigenvalues, ranks and the LQR recomputed beside K_ot; linear is
      the nonlinear plant's Jacobian at rest (the corrected linearisation)
  montecarlo [--controller C] [--runs 200] [--spread 0.1] [--q Q] [--noise ...]
      [--scenario ...] [--seed N] ...   the probability of a fall (or divergence)
      when every mass and inertia is off by up to ±spread (each its own uniform
      factor) and the sensors are noisy; the nonlinear plant at ±24 V unless
      --model / --saturation say otherwise; every controller unless --controller
  rhs --model thesis|linear|nonlinear [--q Q] [--bd BD] --csv IN.csv
      x_dot at each row of IN.csv (columns phi1,phi1_dot,phi3,phi3_dot,
      alphaD_dot,alphaE_dot,eD,eE,M1; M1 physical, not scaled by q^3), as CSV
  limits --controller C [--q Q] [--bd BD] [--seconds 24]
      the largest constant M1 held for that long (--model ... as below)
  sweep --controller C[,C...] [--q 0.6:1.4:0.01] [--m1 0:40:0.25] [--seconds 24]
      [--bd BD] [--csv OUT.csv] [--plot OUT.svg]
      every (q, constant M1) for that long: bounded or not, with the peak lean,
      as CSV and as heatmaps, one per controller side by side

controllers:
  fuzzy         rules/segway.fuzzy (compiled by fuzzc), reading the state directly (Anexo B)
  fuzzy-tuned   rules/segway_tuned.fuzzy: the same rules, numbers from 'fuzzc tune'
  lqr           the published K_ot with the published observer K_o, continuous (Anexo A)
  lqr-discrete  state feedback held over each sample, K from the discrete Riccati
                equation at 100 Hz with Section 6.1's weights (designed at q = 1)
  lqr-corrected the same, designed on the corrected linear model (--model linear)
On the nonlinear plant the LQRs are state feedback held over each sample (lqr:
K_ot), reading the measured state.

plant (run, limits, sweep):
  --model thesis|linear|nonlinear   Anexo A (default); the nonlinear plant's
      Jacobian at rest; the nonlinear plant (docs/plant.md). On the nonlinear one:
  --saturation V      armature voltages clamped to ±V (Table 2: 24)
  --current-limit A   armature currents clamped to ±A
  --noise S | S1,...,S6   standard deviation of the noise on the measured state(s)
  --encoder COUNTS    wheel speeds from encoders of COUNTS per revolution
  --delay 1           the voltages act one sample after they are computed
  --seed N            the noise's seed (default 1)
  --substeps N        Runge-Kutta steps per sample (default 2)

--bd defaults to the friction the thesis ran each controller with: 0.0035 for
fuzzy (Anexo B), 0.00035 otherwise (Anexo A, which reproduces Section 6.1).
A FILE.csv scenario has columns t,M1,h,f, one row per 0.01 s from t = 0.
'segway-sim --version' prints the version and how this build was compiled.
Exit status: 0 success, 1 bad input, 2 bad usage, 3 an internal error (a bug:
please report it). An output file is written whole or not at all.
)";

bool is_fuzzy(std::string_view controller) { return controller.starts_with("fuzzy"); }

using FuzzyController = std::array<double, 2> (*)(const WheelInputs&);
FuzzyController fuzzy_controller(std::string_view controller) {
  return controller == "fuzzy-tuned" ? generated_voltages<segway_tuned::Inputs> : generated_voltages<segway::Inputs>;
}

/// The header's structure-of-arrays form, for runs advanced together.
BatchFuzzyController fuzzy_batch(std::string_view controller) {
  return controller == "fuzzy-tuned" ? generated_batch<segway_tuned::InputArrays, segway_tuned::OutputArrays>()
                                     : generated_batch<segway::InputArrays, segway::OutputArrays>();
}

double default_bd(std::string_view controller) { return is_fuzzy(controller) ? bd_anexo_b : bd_anexo_a; }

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

/// The state-feedback gain of an LQR controller.
Matrix26 gain_of(std::string_view controller) {
  return controller == "lqr" ? published_K() : controller == "lqr-discrete" ? discrete_gain() : corrected_gain();
}

/// Which plant a run drives, and (for the nonlinear one) how.
struct PlantChoice {
  std::string model = "thesis";
  Conditions conditions;
};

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

Trajectory simulate(std::string_view controller, double q, double bd, const Scenario& scenario, const PlantChoice& plant = {}) {
  return simulate(controller, thesis_parameters(q, bd), scenario, plant);
}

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


double number(std::string_view option, std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) throw Usage(fmt::format("{} takes a number, not '{}'", option, text));
  return v;
}

/// "S" (every state) or "S1,...,S6": the noise's standard deviations.
std::array<double, 6> noise_levels(std::string_view option, std::string_view text) {
  std::array<double, 6> levels{};
  std::vector<double> given;
  for (std::size_t at = 0; at <= text.size();) {
    const auto comma = std::min(text.find(',', at), text.size());
    given.push_back(number(option, text.substr(at, comma - at)));
    at = comma + 1;
  }
  if (given.size() != 1 && given.size() != 6) throw Usage(fmt::format("{} takes one number or six, not '{}'", option, text));
  for (std::size_t i = 0; i < 6; ++i) levels[i] = given.size() == 1 ? given[0] : given[i];
  for (const double v : levels)
    if (v < 0) throw Usage(fmt::format("{}: a standard deviation cannot be negative", option));
  return levels;
}

/// The controllers of a comma-separated --controller.
std::vector<std::string_view> listed(std::string_view text) {
  std::vector<std::string_view> names;
  for (std::size_t at = 0; at <= text.size();) {
    const auto comma = std::min(text.find(',', at), text.size());
    names.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return names;
}

Options parse(const std::vector<std::string_view>& args, std::initializer_list<std::string_view> allowed, bool several_controllers = false) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto option = args[i];
    if (std::find(allowed.begin(), allowed.end(), option) == allowed.end()) throw Usage(fmt::format("unknown option '{}'", option));
    if (i + 1 == args.size()) throw Usage(fmt::format("{} needs a value", option));
    const auto value = args[++i];
    if (option == "--controller") o.controller = value;
    if (option == "--q" && value.find(':') == std::string_view::npos) o.q = number(option, value);
    if (option == "--bd") o.bd = number(option, value);
    if (option == "--scenario") o.scenario = value;
    if (option == "--csv") o.csv = value;
    if (option == "--plots") o.plots = value;
    if (option == "--q" && value.find(':') != std::string_view::npos) o.q_grid = value;
    if (option == "--m1") o.m1_grid = value;
    if (option == "--plot") o.plot = value;
    if (option == "--model") o.plant.model = value;
    if (option == "--runs") o.runs = static_cast<std::size_t>(std::max(1.0, number(option, value)));
    if (option == "--spread") o.spread = std::clamp(number(option, value), 0.0, 0.9);
    if (option == "--saturation") o.plant.conditions.voltage_limit = number(option, value);
    if (option == "--current-limit") o.plant.conditions.current_limit = number(option, value);
    if (option == "--noise") o.plant.conditions.noise = noise_levels(option, value);
    if (option == "--encoder") o.plant.conditions.encoder_counts = static_cast<int>(number(option, value));
    if (option == "--delay") o.plant.conditions.delay = number(option, value) != 0;
    if (option == "--seed") o.plant.conditions.seed = static_cast<unsigned>(number(option, value));
    if (option == "--seconds") o.seconds = number(option, value);
    if (option == "--substeps") o.plant.conditions.substeps = std::max(1, static_cast<int>(number(option, value)));
  }
  if (!(o.q > 0)) throw Usage("--q must be positive");
  if (o.plant.model != "thesis" && o.plant.model != "linear" && o.plant.model != "nonlinear")
    throw Usage(fmt::format("unknown model '{}'; use thesis, linear or nonlinear", o.plant.model));
  if (std::find(allowed.begin(), allowed.end(), "--controller") != allowed.end()) {
    if (o.controller.empty()) throw Usage("which --controller? fuzzy, fuzzy-tuned, lqr, lqr-discrete or lqr-corrected");
    const auto names = listed(o.controller);
    if (names.size() > 1 && !several_controllers) throw Usage(fmt::format("--controller '{}': this command runs one controller", o.controller));
    for (const auto name : names)
      if (std::find(controllers.begin(), controllers.end(), name) == controllers.end())
        throw Usage(fmt::format("unknown controller '{}'; use fuzzy, fuzzy-tuned, lqr, lqr-discrete or lqr-corrected", name));
  }
  return o;
}

Scenario scenario_named(const std::string& name, double q) {
  if (name == "thesis") return thesis_scenario(q);
  if (name.starts_with("m1:")) return constant_torque(number("--scenario m1:", name.substr(3)));
  std::ifstream in(name, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: error: cannot open file", name));
  std::stringstream text;
  text << in.rdbuf();
  try {
    return scenario_from_csv(text.str(), name);
  } catch (const fuzzy::csv::Error& e) {
    throw std::runtime_error(e.line() ? fmt::format("{}:{}: error: {}", name, e.line(), e.what()) : fmt::format("{}: error: {}", name, e.what()));
  }
}

std::string trajectory_csv(const Trajectory& t, const Scenario& s) {
  std::string out = "t,phi1,phi1_dot,phi3,phi3_dot,alphaD_dot,alphaE_dot,e_right,e_left,M1,h,f\n";
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    out += fuzzy::csv::format_number(static_cast<double>(k) * sample_time);
    const auto field = [&out](double v) { (out += ',') += fuzzy::csv::format_number(v); };
    for (int i = 0; i < 6; ++i) field(t.x[k][i]);
    for (const double v : {t.u[k][0], t.u[k][1], s.M1[k], s.h[k], s.f[k]}) field(v);
    out += '\n';
  }
  return out;
}

std::string divergence_note(const Trajectory& t) {
  if (t.fell_at) return fmt::format("fell at t = {:.2f} s (past horizontal)", *t.fell_at);
  return t.diverged_at ? fmt::format("diverged at t = {:.2f} s (a state passed ±{})", *t.diverged_at, divergence_bound) : "";
}

/// Whether `controller` holds a constant M1 for `seconds`: no state past the bound, the user not fallen.
bool holds(std::string_view controller, double q, double bd, double M1, const PlantChoice& plant, double seconds) {
  const Trajectory t = simulate(controller, q, bd, constant_torque(M1, seconds), plant);
  return !t.diverged_at && !t.fell_at;
}

constexpr double limit_search_upper = 1000.0;

/// The largest constant M1 in [0, upper] held for `seconds`, by bisection to 0.01 N·m.
double bisected_limit(std::string_view controller, double q, double bd, const PlantChoice& plant, double seconds = 24.0,
                      double upper = limit_search_upper) {
  return largest_bounded_torque([&](double m) { return holds(controller, q, bd, m, plant, seconds); }, upper);
}

std::string limit_string(double limit) {
  return limit >= limit_search_upper ? fmt::format(">= {:.0f}", limit_search_upper) : fmt::format("{:.2f}", limit);
}

std::string seconds(const std::optional<double>& t, double window) {
  return t ? fmt::format("{:.2f} s", *t) : fmt::format("> {:.2f} s", window);
}

/// The comparison table; with `held_seconds`, a column of the largest constant M1 held that long too.
void print_table(const std::vector<std::string_view>& rows, const PlantChoice& plant, const std::string& dir, const std::string& prefix,
                 std::optional<double> held_seconds = std::nullopt) {
  const std::string held_head = held_seconds ? fmt::format(" {:>12}", fmt::format("held {:.0f} s", *held_seconds)) : "";
  fmt::print("{:<13} {:>4} {:>8} {:>12} {:>12} {:>10} {:>10} {:>9} {:>12}{}\n", "controller", "q", "bd", "forward", "turn",
             "|phi1| max", "|phi3| max", "|u| max", "M1 limit", held_head);
  fmt::print("{:<13} {:>4} {:>8} {:>12} {:>12} {:>10} {:>10} {:>9} {:>12}{}\n", "", "", "", "response", "response", "[rad]", "[rad]", "[V]",
             "[N·m]", held_seconds ? fmt::format(" {:>12}", "[N·m]") : "");
  for (const auto controller : rows) {
    for (const double q : {0.8, 1.0, 1.2}) {
      const double bd = default_bd(controller);
      const Scenario scenario = thesis_scenario(q);
      const Trajectory t = simulate(controller, q, bd, scenario, plant);
      const Summary s = summarise(t);
      // A stable linear loop holds every constant M1.
      const bool any = !is_fuzzy(controller) && plant.model != "nonlinear";
      const double limit = any ? INFINITY : bisected_limit(controller, q, bd, plant);
      // Held longer, never more: the 24 s limit bounds the search.
      const std::string held =
          held_seconds ? fmt::format(" {:>12}", limit_string(bisected_limit(controller, q, bd, plant, *held_seconds, limit))) : "";
      fmt::print("{:<13} {:>4.1f} {:>8} {:>12} {:>12} {:>10.4f} {:>10.5f} {:>9.2f} {:>12}{}  {}\n", controller, q, bd,
                 seconds(s.forward_response, 6.0), seconds(s.turn_response, 3.0), s.peak_phi1, s.peak_phi3, s.peak_voltage,
                 any ? "any (linear)" : limit_string(limit), held, divergence_note(t));
      fuzzy::write_atomically(fmt::format("{}/{}{}_q{:.1f}.svg", dir, prefix, controller, q), segway_sim::figure(t, scenario));
    }
  }
}

int main_job() {
  const std::string dir = "plots";
  std::filesystem::create_directories(dir);
  fmt::print("Kiyohara (2011): the thesis scenario (24 s, T = 0.01 s) on the linearised plant.\n");
  fmt::print("Response: time for the signal to stay within 5% of the step: the mean wheel speed after f\n");
  fmt::print("goes -1 -> 0 (t = 18.01 s), the turn rate (alphaD_dot - alphaE_dot)/2 after h goes 0 -> 1 (t = 3 s).\n");
  fmt::print("M1 limit: the largest constant hip torque (h = f = 0) with every state within ±{} for 24 s.\n\n", divergence_bound);
  print_table({"fuzzy", "lqr", "lqr-discrete"}, {}, dir, "");

  PlantChoice nonlinear{"nonlinear", {}};
  nonlinear.conditions.voltage_limit = 24;
  fmt::print("\nThe same on the nonlinear plant (docs/plant.md), voltages saturated at ±24 V; lqr is K_ot as\n");
  fmt::print("state feedback, lqr-corrected the 100 Hz LQR designed on the corrected linear model. M1 limit:\n");
  fmt::print("also without the user falling (|phi3| or |phi1 + phi3| past pi/2); held 300 s: the same over 300 s.\n");
  fmt::print("fuzzy-tuned: rules/segway_tuned.fuzzy, the thesis's rules with the numbers 'fuzzc tune' found (docs/simulation.md).\n\n");
  print_table({"fuzzy", "fuzzy-tuned", "lqr", "lqr-corrected"}, nonlinear, dir, "nonlinear_", 300.0);
  fmt::print("\nPlots: {0}/<controller>_q<q>.svg and {0}/nonlinear_<controller>_q<q>.svg (angles, wheel speeds,\n"
             "voltages, commands, the user's silhouette).\n", dir);
  return exit_ok;
}

int run(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--bd", "--scenario", "--csv", "--plots", "--model", "--saturation", "--current-limit",
                                  "--noise", "--encoder", "--delay", "--seed", "--substeps"});
  const Scenario scenario = scenario_named(o.scenario, o.q);
  const Trajectory t = simulate(o.controller, o.q, o.bd.value_or(default_bd(o.controller)), scenario, o.plant);
  if (!o.csv.empty()) fuzzy::write_atomically(o.csv, trajectory_csv(t, scenario));
  if (!o.plots.empty()) {
    std::filesystem::create_directories(o.plots);
    fuzzy::write_atomically(fmt::format("{}/{}_q{:.1f}.svg", o.plots, o.controller, o.q), segway_sim::figure(t, scenario));
  }
  const Summary s = summarise(t);
  fmt::print("{} q = {} bd = {} scenario {}: {} samples; |phi1| max {:.4f} rad, |phi3| max {:.5f} rad, |u| max {:.2f} V\n", o.controller,
             o.q, t.bd, scenario.name, t.x.size(), s.peak_phi1, s.peak_phi3, s.peak_voltage);
  if (t.diverged_at || t.fell_at) fmt::print("{}\n", divergence_note(t));
  return exit_ok;
}

std::string matrix_text(const Eigen::MatrixXd& M) {
  std::string out;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out += "  ";
    for (Eigen::Index j = 0; j < M.cols(); ++j) out += fmt::format("{:>14.7g}", M(i, j));
    out += '\n';
  }
  return out;
}

std::string poles_text(const std::vector<std::complex<double>>& poles) {
  std::string out;
  for (const auto& p : poles) out += p.imag() == 0 ? fmt::format("  {:.7f}", p.real()) : fmt::format("  {:.7f}{:+.7f}i", p.real(), p.imag());
  return out;
}

/// The linear model `name` names: Anexo A's (thesis) or the nonlinear plant's Jacobian at rest (linear).
LinearModel linear_model(const std::string& name, const Parameters& p) { return name == "linear" ? linearise_at_rest(p) : linearise(p); }

int model(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--q", "--bd", "--model"});
  if (o.plant.model == "nonlinear") throw Usage("model prints a linear model: --model thesis or linear");
  const double bd = o.bd.value_or(bd_anexo_a);
  const LinearModel m = linear_model(o.plant.model, thesis_parameters(o.q, bd));
  fmt::print("{}, q = {}, bd = {}\n\nA =\n{}\nB =\n{}\nN (M1) =\n{}\n",
             o.plant.model == "linear" ? "The nonlinear plant linearised at rest (docs/plant.md)" : "Linearised vehicle + user (Anexo A)", o.q, bd,
             matrix_text(m.A), matrix_text(m.B), matrix_text(m.N.col(0)));
  fmt::print("open-loop eigenvalues:{}\n", poles_text(eigenvalues(m.A)));
  fmt::print("rank of controllability {}, of observability {}\n\n", controllability_rank(m.A, m.B), observability_rank(m.A, m.C));
  const auto lqr_result = lqr(m.A, m.B, thesis_Q(), thesis_R());
  fmt::print("LQR with Section 6.1's Q and R (Riccati residual {:.1e}):\nK =\n{}published K_ot =\n{}", lqr_result.residual,
             matrix_text(lqr_result.K), matrix_text(published_K()));
  const double rel = ((lqr_result.K - published_K()).cwiseAbs().array() / published_K().cwiseAbs().array()).maxCoeff();
  fmt::print("largest relative difference {:.2e}\n", rel);
  fmt::print("closed-loop poles, recomputed K:{}\n", poles_text(lqr_result.closed_loop_poles));
  fmt::print("closed-loop poles, published K_ot:{}\n", poles_text(eigenvalues(m.A + m.B * published_K())));
  fmt::print("observer poles, published K_o:{}\n", poles_text(eigenvalues(m.A - published_observer_gain() * m.C)));
  const auto plant = sample(m);
  const auto d = dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R());
  fmt::print("\n100 Hz LQR (discrete Riccati residual {:.1e}):\nK =\n{}closed-loop poles (z):{}\n", d.residual, matrix_text(d.K),
             poles_text(d.closed_loop_poles));
  return exit_ok;
}

/// "low:high:step" as the values low, low + step, ... up to high (within a hundredth of a step).
std::vector<double> grid(std::string_view option, std::string_view text) {
  const auto first = text.find(':'), second = text.rfind(':');
  if (first == std::string_view::npos || first == second) throw Usage(fmt::format("{} takes LOW:HIGH:STEP, not '{}'", option, text));
  const double low = number(option, text.substr(0, first)), high = number(option, text.substr(first + 1, second - first - 1)),
               step = number(option, text.substr(second + 1));
  if (!(step > 0) || high < low || (high - low) / step > 1e5) throw Usage(fmt::format("{}: '{}' is not a grid LOW <= HIGH, STEP > 0", option, text));
  std::vector<double> values;
  for (long k = 0; low + static_cast<double>(k) * step <= high + step * 0.01; ++k) values.push_back(low + static_cast<double>(k) * step);
  return values;
}

/// One controller's map: each (q, M1) run, bounded or not, with its peak lean.
struct SweepCell {
  const char* status = "bounded";
  double lean = 0;  ///< the trunk from vertical, |phi1 + phi3|
};

std::vector<SweepCell> sweep_cells(std::string_view controller, const std::vector<double>& qs, const std::vector<double>& torques, double bd,
                                   const PlantChoice& plant, double seconds) {
  std::vector<SweepCell> cells(qs.size() * torques.size());
  if (is_fuzzy(controller) && plant.model != "nonlinear") {
    // A user's torques advance together through the header's structure-of-arrays form.
    const BatchFuzzyController batch = fuzzy_batch(controller);
    parallel_for(qs.size(), [&](std::size_t row) {
      const Parameters p = thesis_parameters(qs[row], bd);
      const auto runs = sweep_fuzzy(sample(linear_model(plant.model, p)), torques, seconds, batch);
      for (std::size_t c = 0; c < runs.size(); ++c)
        cells[row * torques.size() + c] = {runs[c].diverged_at ? "diverged" : "bounded", runs[c].peak_lean};
    });
    return cells;
  }
  // Each (q, M1) run on its own: spread over the cores, gathered in grid order.
  parallel_for(cells.size(), [&](std::size_t i) {
    const Trajectory t = simulate(controller, qs[i / torques.size()], bd, constant_torque(torques[i % torques.size()], seconds), plant);
    for (const auto& x : t.x) cells[i].lean = std::max(cells[i].lean, std::abs(x[0] + x[2]));
    cells[i].status = t.fell_at ? "fell" : t.diverged_at ? "diverged" : "bounded";
  });
  return cells;
}

int sweep(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--m1", "--bd", "--csv", "--plot", "--model", "--saturation", "--current-limit", "--noise",
                                  "--encoder", "--delay", "--seed", "--substeps", "--seconds"}, true);
  const auto qs = grid("--q", o.q_grid), torques = grid("--m1", o.m1_grid);
  std::string csv = "controller,q,M1,status,peak_lean\n";
  std::vector<fuzzy::plot::Panel> panels;
  for (const auto controller : listed(o.controller)) {
    const double bd = o.bd.value_or(default_bd(controller));
    const auto cells = sweep_cells(controller, qs, torques, bd, o.plant, o.seconds);
    fuzzy::plot::Heatmap map;
    map.x = {torques.front(), torques.back()};
    map.y = {qs.front(), qs.back()};
    map.columns = torques.size();
    map.rows = qs.size();
    map.label = "peak lean [rad]";
    map.diverging = false;
    std::size_t bounded = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool held = std::string_view(cells[i].status) == "bounded";
      bounded += held;
      map.values.push_back(held ? cells[i].lean : std::nan(""));
      csv += fmt::format("{},{},{},{},{}\n", controller, fuzzy::csv::format_number(qs[i / torques.size()]),
                         fuzzy::csv::format_number(torques[i % torques.size()]), cells[i].status, fuzzy::csv::format_number(cells[i].lean));
    }
    fmt::print("{} bd = {}{}: {} of {} runs (q {} x M1 {}, {} s each) bounded, the rest {}\n", controller, bd,
               o.plant.model == "thesis" ? "" : ", " + o.plant.model + " plant", bounded, cells.size(), o.q_grid, o.m1_grid, o.seconds,
               o.plant.model == "nonlinear" ? "fell or diverged" : "diverged");
    auto panel = fuzzy::plot::panel(fmt::format("{} (bd = {})", controller, bd), "constant M1 [N·m]", "q (user's size)");
    panel.heatmap = std::move(map);
    panels.push_back(std::move(panel));
  }
  // One colour scale for every map, so that side by side they compare.
  fuzzy::plot::Interval leans{0, 0};
  for (const auto& p : panels)
    for (const double v : p.heatmap->values)
      if (std::isfinite(v)) leans.high = std::max(leans.high, v);
  for (auto& p : panels) p.heatmap->scale = leans;
  if (!o.csv.empty()) fuzzy::write_atomically(o.csv, csv);
  if (!o.plot.empty())
    fuzzy::write_atomically(o.plot, fuzzy::plot::render_svg(fmt::format("Peak lean |phi1 + phi3| under a constant hip torque held {} s, {} plant (grey: {})",
                                                           o.seconds, o.plant.model,
                                                           o.plant.model == "nonlinear" ? "fell or diverged" : "diverged"),
                                               panels, {static_cast<int>(panels.size()), 820, 560}));
  return exit_ok;
}

/// segway-sim rhs: ẋ of a model at the rows of a CSV, for checking the plant against another derivation.
int rhs(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--model", "--q", "--bd", "--csv"});
  if (o.csv.empty()) throw Usage("rhs: give the states with --csv IN.csv");
  const Parameters p = thesis_parameters(o.q, o.bd.value_or(bd_anexo_a));
  std::ifstream in(o.csv, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: error: cannot open file", o.csv));
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> columns{"phi1", "phi1_dot", "phi3", "phi3_dot", "alphaD_dot", "alphaE_dot", "eD", "eE", "M1"};
  std::vector<std::vector<double>> rows;
  try {
    rows = fuzzy::csv::numbers(fuzzy::csv::parse(text.str()), columns);
  } catch (const fuzzy::csv::Error& e) {
    throw std::runtime_error(e.line() ? fmt::format("{}:{}: error: {}", o.csv, e.line(), e.what()) : fmt::format("{}: error: {}", o.csv, e.what()));
  }
  const LinearModel linear = linear_model(o.plant.model, p);
  std::string out = "phi1,phi1_dot,phi3,phi3_dot,alphaD_dot,alphaE_dot,eD,eE,M1,d_phi1,d_phi1_dot,d_phi3,d_phi3_dot,d_alphaD_dot,d_alphaE_dot\n";
  for (const auto& row : rows) {
    const Vector6 x = Eigen::Map<const Vector6>(row.data());
    const Vector6 dx = o.plant.model == "nonlinear" ? state_derivative(p, x, row[6], row[7], row[8])
                                              : Vector6(linear.A * x + linear.B * Eigen::Vector2d(row[6], row[7]) + linear.N.col(0) * row[8]);
    for (const double v : row) out += fmt::format("{:.17g},", v);
    for (int i = 0; i < 6; ++i) out += fmt::format("{:.17g}{}", dx[i], i == 5 ? "\n" : ",");
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

/// The thesis's parameters for `q` with every mass and inertia scaled by its own
/// factor, uniform in [1 - spread, 1 + spread].
Parameters spread_parameters(double q, double bd, double spread, std::mt19937_64& rng) {
  Parameters p = thesis_parameters(q, bd);
  std::uniform_real_distribution<double> factor(1 - spread, 1 + spread);
  for (double* v : {&p.m1, &p.m2, &p.m3, &p.md, &p.Iy1, &p.Iz1, &p.Iy2, &p.Iz2, &p.Iy3, &p.Iz3, &p.Iyd, &p.Izd, &p.Im}) *v *= factor(rng);
  return p;
}

/// Wilson's 95 % interval for k successes in n trials.
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n) {
  const double z = 1.96, nn = static_cast<double>(n), phat = static_cast<double>(k) / nn;
  const double centre = (phat + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(phat * (1 - phat) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

/// segway-sim montecarlo: the probability of a fall over the spread of the users' bodies and the sensors' noise.
int montecarlo(std::vector<std::string_view> args) {
  // the vehicle as it moves, with Table 2's voltage limit, unless the command line says otherwise
  if (std::find(args.begin(), args.end(), "--model") == args.end()) args.insert(args.end(), {"--model", "nonlinear"});
  if (std::find(args.begin(), args.end(), "--saturation") == args.end()) args.insert(args.end(), {"--saturation", "24"});
  const bool every_controller = std::find(args.begin(), args.end(), "--controller") == args.end();
  if (every_controller) args.insert(args.end(), {"--controller", "fuzzy"});
  const Options o = parse(args, {"--controller", "--q", "--bd", "--scenario", "--model", "--saturation", "--current-limit", "--noise", "--encoder",
                                  "--delay", "--seed", "--substeps", "--runs", "--spread"});
  const Scenario scenario = scenario_named(o.scenario, o.q);
  fmt::print("{} runs of scenario {} at q = {}, {} plant; every mass and inertia scaled by its own factor in [{}, {}], noise seeded {} + run\n",
             o.runs, scenario.name, o.q, o.plant.model, 1 - o.spread, 1 + o.spread, o.plant.conditions.seed);
  fmt::print("{:<14} {:>6} {:>8}  {}\n", "controller", "falls", "P(fall)", "95 % interval (Wilson)");
  const std::vector<std::string_view> rows = every_controller ? std::vector<std::string_view>{"fuzzy", "lqr", "lqr-corrected"}
                                                              : std::vector<std::string_view>{o.controller};
  for (const auto controller : rows) {
    std::vector<char> fell(o.runs, 0);
    parallel_for(o.runs, [&](std::size_t r) {
      std::mt19937_64 rng(o.plant.conditions.seed + r);
      PlantChoice plant = o.plant;
      plant.conditions.seed = static_cast<unsigned>(o.plant.conditions.seed + r);
      const Trajectory t = simulate(controller, spread_parameters(o.q, o.bd.value_or(default_bd(controller)), o.spread, rng), scenario, plant);
      fell[r] = t.fell_at || t.diverged_at;
    });
    const auto falls = static_cast<std::size_t>(std::count(fell.begin(), fell.end(), 1));
    const auto [low, high] = wilson_interval(falls, o.runs);
    fmt::print("{:<14} {:>6} {:>8.3f}  {:.3f} .. {:.3f}\n", controller, falls, static_cast<double>(falls) / static_cast<double>(o.runs), low, high);
  }
  return exit_ok;
}

int limits(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--controller", "--q", "--bd", "--model", "--saturation", "--current-limit", "--noise", "--encoder", "--delay",
                                  "--seed", "--substeps", "--seconds"});
  const double bd = o.bd.value_or(default_bd(o.controller));
  fmt::print("{} q = {} bd = {}: largest constant M1 with every state within ±{}{} for {} s (h = f = 0), by bisection to 0.01 N·m:\n",
             o.controller, o.q, bd, divergence_bound, o.plant.model == "nonlinear" ? " and the user standing" : "", o.seconds);
  fmt::print("  {} N·m\n", limit_string(bisected_limit(o.controller, o.q, bd, o.plant, o.seconds)));
  if (!is_fuzzy(o.controller) && o.plant.model != "nonlinear") {
    const LinearModel m = linear_model(o.plant.model, thesis_parameters(o.q, bd));
    const Matrix26 K = gain_of(o.controller);
    const Vector6 steady = -(m.A + m.B * K).inverse() * m.N.col(0);
    fmt::print("  the loop is linear and stable: every M1 stays bounded; phi1 settles at {:.4f} rad per N·m ({:.2f} rad at 30 N·m)\n",
               steady[0], 30 * steady[0]);
  }
  return exit_ok;
}

/// A bug of segway-sim's, not the user's: one line, exit 3 (each output is written whole or not at all).
int internal_error(std::string_view what) {
  fmt::print(stderr, "segway-sim: internal error: {} (please report, with the command line)\n", what.substr(0, what.find('\n')));
  return exit_internal;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  try {
    if (args.empty()) return main_job();
    const std::vector<std::string_view> rest(args.begin() + 1, args.end());
    if (args[0] == "-h" || args[0] == "--help") {
      fmt::print("{}", help);
      return exit_ok;
    }
    if (args[0] == "--version") {
      fmt::print("segway-sim {}\nbuilt with {} ({}): {}\n", FUZZC_VERSION, FUZZC_COMPILER, FUZZC_BUILD_TYPE, FUZZC_FLAGS);
      return exit_ok;
    }
    if (args[0] == "run") return run(rest);
    if (args[0] == "model") return model(rest);
    if (args[0] == "limits") return limits(rest);
    if (args[0] == "sweep") return sweep(rest);
    if (args[0] == "rhs") return rhs(rest);
    if (args[0] == "montecarlo") return montecarlo(rest);
    throw Usage(fmt::format("unknown command '{}'", args[0]));
  } catch (const Usage& e) {
    fmt::print(stderr, "segway-sim: {}\n(see 'segway-sim --help')\n", e.what());
    return exit_usage;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    return internal_error(e.what());
  } catch (...) {
    return internal_error("an exception of unknown type");
  }
}
