#include "fuzzy/tune/tuning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "controller.hpp"
#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/plant/parallel.hpp"

namespace fuzzy::tune {
namespace {

using dsl::NumberSite;

/// One user through the thesis scenario on the nonlinear plant.
UserScore scenario(const SystemEvaluator& program, const Wiring& wiring, const Settings& settings, const plant::Parameters& p, double q) {
  Controller controller(program, wiring);
  plant::Trajectory t;
  const plant::Scenario thesis = plant::thesis_scenario(q);
  plant::run_nonlinear(p, thesis, [&](const plant::Vector6& x, double h, double f) { return controller(plant::wheel_inputs(x, h, f)); },
                       settings.test.conditions, t);
  UserScore u;
  u.standing = !t.fell_at && !t.diverged_at;
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    const auto& x = t.x[k];
    u.peak_lean = std::max(u.peak_lean, std::abs(x[0] + x[2]));
    u.peak_trunk = std::max(u.peak_trunk, std::abs(x[0]));
    u.integral += (std::abs(x[0]) + std::abs(x[2])) * plant::sample_time;
    const plant::WheelInputs w = plant::wheel_inputs(x, thesis.h[k], thesis.f[k]);
    u.tracking += (std::abs(w.vel_right) + std::abs(w.vel_left)) * plant::sample_time;
    u.peak_voltage = std::max({u.peak_voltage, std::abs(t.u[k][0]), std::abs(t.u[k][1])});
    if (k > 0) u.chatter += std::abs(t.u[k][0] - t.u[k - 1][0]) + std::abs(t.u[k][1] - t.u[k - 1][1]);
  }
  return u;
}

/// holds() over the cores: run i on thread i mod threads, each with its own evaluator.
std::vector<char> spread(const SystemEvaluator& program, const Wiring& wiring, const Settings& settings, const std::vector<plant::HoldingRun>& runs) {
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, std::max<std::size_t>(runs.size(), 1));
  std::vector<char> verdict(runs.size());
  plant::parallel_for(threads, [&](std::size_t t) {
    std::vector<plant::HoldingRun> mine;
    for (std::size_t i = t; i < runs.size(); i += threads) mine.push_back(runs[i]);
    Controller controller(program, wiring);
    const auto held = plant::holds(mine, [&](std::size_t n, const auto& in, const auto& out) { controller.batch(n, in, out); }, settings.test);
    for (std::size_t j = 0; j < mine.size(); ++j) verdict[t + j * threads] = held[j];
  });
  return verdict;
}

}  // namespace

std::optional<Wiring> wiring_of(const System& model, std::string& why) {
  constexpr std::array<std::string_view, 5> inputs{"phi3", "phi3_dot", "vel_right", "vel_left", "curv"};
  constexpr std::array<std::string_view, 2> outputs{"e_right", "e_left"};
  Wiring w;
  if (model.inputs.size() != inputs.size()) {
    why = fmt::format("it reads {} input{}", model.inputs.size(), model.inputs.size() == 1 ? "" : "s");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto at = model.input_index(inputs[i]);
    if (!at) {
      why = fmt::format("no input '{}'", inputs[i]);
      return std::nullopt;
    }
    w.inputs[i] = *at;
  }
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const auto at = model.output_index(outputs[o]);
    if (!at) {
      why = fmt::format("no output '{}'", outputs[o]);
      return std::nullopt;
    }
    w.outputs[o] = *at;
  }
  return w;
}

double Score::worst_held() const {
  double worst = users.empty() ? std::nan("") : INFINITY;
  for (const auto& u : users) worst = std::isnan(u.held) ? u.held : std::min(worst, u.held);
  return worst;
}

Tuning::Tuning(dsl::Source source, std::vector<NumberSite> sites, std::vector<Group> groups, Settings settings, Wiring wiring)
    : source_(std::move(source)), sites_(std::move(sites)), groups_(std::move(groups)), settings_(std::move(settings)), wiring_(wiring) {
  for (const double q : settings_.users) people_.push_back(plant::thesis_parameters(q, settings_.bd));
}

std::vector<std::string> Tuning::texts(const std::vector<double>& factors) const {
  std::vector<std::string> out;
  for (const auto& s : sites_) out.push_back(s.number.text);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    for (const std::size_t s : groups_[g].sites) out[s] = dsl::rounded_text(sites_[s].number.value * factors[g], settings_.digits);
  return out;
}

std::string Tuning::text(const std::vector<double>& factors) const {
  const dsl::Source tuned{source_.name, dsl::with_numbers(source_, sites_, texts(factors))};
  dsl::Diagnostics ignored;
  const auto file = dsl::parse(tuned, ignored);
  return file ? dsl::formatted(*file, tuned) : tuned.text;
}

Score Tuning::score(const std::vector<double>& factors, bool every_user) const {
  Score s;
  const auto texts_now = texts(factors);
  if (!ordered(texts_now)) return s;
  dsl::Diagnostics diagnostics;
  const auto system = dsl::load_system({source_.name, dsl::with_numbers(source_, sites_, texts_now)}, diagnostics);
  if (!system) return s;
  const SystemEvaluator program(*system);
  s.users.resize(people_.size());
  plant::parallel_for(people_.size(), [&](std::size_t u) { s.users[u] = scenario(program, wiring_, settings_, people_[u], settings_.users[u]); });
  double excess = 0, integral = 0, tracking = 0, chatter = 0, voltage = 0;
  for (std::size_t u = 0; u < s.users.size(); ++u) {
    excess += s.users[u].standing ? 0.0 : 1.0;
    if (u < reference_.size())
      excess += std::max(0.0, s.users[u].peak_lean - reference_[u].peak_lean) + std::max(0.0, s.users[u].peak_trunk - reference_[u].peak_trunk);
    integral += s.users[u].integral / static_cast<double>(s.users.size());
    tracking += s.users[u].tracking / static_cast<double>(s.users.size());
    chatter += s.users[u].chatter / static_cast<double>(s.users.size());
    voltage = std::max(voltage, s.users[u].peak_voltage);
  }
  if (excess > 0) {
    s.value = -1000 - excess;
    return s;
  }
  double held = 0;
  if (settings_.held_torque) {
    const auto torques = plant::held_torques(
        people_, settings_.test, [&](const std::vector<plant::HoldingRun>& runs) { return spread(program, wiring_, settings_, runs); }, !every_user);
    for (std::size_t u = 0; u < torques.size(); ++u) s.users[u].held = torques[u];
    held = std::min(s.worst_held(), settings_.torque_target);
  }
  s.value = held - settings_.lean_weight * integral - settings_.tracking_weight * tracking - settings_.chatter_weight * chatter -
            settings_.voltage_weight * voltage;
  return s;
}

/// Whether every output's singletons keep their order.
bool Tuning::ordered(const std::vector<std::string>& texts) const {
  for (std::size_t i = 0; i < sites_.size(); ++i)
    for (std::size_t j = i + 1; j < sites_.size(); ++j) {
      if (sites_[i].kind != NumberSite::Kind::singleton || sites_[j].kind != NumberSite::Kind::singleton ||
          sites_[i].variable != sites_[j].variable)
        continue;
      const double before = sites_[i].number.value - sites_[j].number.value;
      const double after = std::strtod(texts[i].c_str(), nullptr) - std::strtod(texts[j].c_str(), nullptr);
      if ((before < 0) != (after < 0) || (before > 0) != (after > 0)) return false;
    }
  return true;
}

}  // namespace fuzzy::tune
