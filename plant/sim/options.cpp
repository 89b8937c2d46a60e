// segway-sim's command line: options, scenarios, and a run as CSV.

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "fuzzy/engine/csv.hpp"
#include "sim.hpp"

namespace segway_sim {
namespace {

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

}  // namespace

double number(std::string_view option, std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) throw Usage(fmt::format("{} takes a number, not '{}'", option, text));
  return v;
}

std::vector<std::string_view> listed(std::string_view text) {
  std::vector<std::string_view> names;
  for (std::size_t at = 0; at <= text.size();) {
    const auto comma = std::min(text.find(',', at), text.size());
    names.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return names;
}

Options parse(const std::vector<std::string_view>& args, std::initializer_list<std::string_view> allowed, bool several_controllers) {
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

}  // namespace segway_sim
