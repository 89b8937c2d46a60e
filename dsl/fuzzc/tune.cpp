// fuzzc tune FILE.fuzzy --vary ...: a vehicle controller's numbers searched
// with NLopt on the nonlinear plant, the rules kept as they are.
//
// A candidate is FILE's text with new numbers in place, loaded like any file
// (in any semantics) and run by the in-process evaluator (fuzzy::SystemEvaluator):
// it reads the IR, so a candidate changes without recompiling, and it equals
// the generated header bit for bit (tests/engine), so the scores hold for the
// header too.

#include <fmt/format.h>

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "cli.hpp"
#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parameters.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/plant/holding.hpp"
#include "fuzzy/plant/parallel.hpp"

namespace fuzzc {

const std::string_view tune_help = R"(usage: fuzzc tune FILE.fuzzy --vary GROUP [--vary GROUP ...] -o OUT.fuzzy [OPTIONS]

Searches the numbers of a controller for the two-wheeled vehicle (a file that
reads phi3, phi3_dot, vel_right, vel_left and curv and sets e_right and
e_left, as rules/segway.fuzzy does, in fuzzc's own semantics or under
'semantics fuzzylite|matlab') on the nonlinear plant at 100 Hz, its rules
kept as they are: NLopt's global search, then a local one from the best point
found, seeded and reproducible. Writes FILE's text with only the numbers
changed (fmt-canonical) and prints a report of the search. An .fll or .fis
controller is tuned once imported (fuzzc import).

what may move:
  --vary TARGET[,TARGET...][=LOW:HIGH]
      one parameter: a factor in LOW..HIGH (default 0.25:4) on every number
      its targets name. TARGET is an input (its range and breakpoints), an
      output (its singletons) or VARIABLE.TERM (one term's numbers); either
      name may be a shell pattern ('e_*.?M': PM and NM of both outputs).
      Targets of one group move together: 'vel_right,vel_left' (or 'vel_*')
      keeps the wheels alike. No singleton passes the voltage limit and
      each output's singletons keep their order.
objective (maximised):
  --objective held-torque|scenario
      held-torque (default): the smallest over the users of the largest
      constant hip torque held for --hold-seconds from rest, with every
      smaller torque on a ladder of --step (N·m as on the vehicle, not scaled
      by q^3), less the penalties below;
      scenario: the penalties alone.
  --torque-target M   count the held torque only up to M N·m: once every user
                      holds M, the penalties decide (default: no target)
  --lean-weight W     per rad·s of the thesis scenario's integral of
                      |phi1| + |phi3|, averaged over the users (default 0.1)
  --tracking-weight W per rad of its integral of the wheel-speed errors the
                      controller reads, |vel_right| + |vel_left|, averaged
                      over the users (default 0.1)
  --chatter-weight W  per volt of its total variation of the voltages,
                      the sum of |e[k] - e[k-1]| over both motors, averaged
                      over the users (default 0.0001): a controller that
                      holds much by switching ±24 V at 100 Hz scores less
  --voltage-weight W  per volt of the scenario's largest |e| (default 0.01)
  Constraints: in the thesis scenario every user stays standing, with peaks
  of |phi1 + phi3| (the trunk from vertical) and |phi1| (against the frame)
  no larger than under FILE's own numbers. A candidate breaking one scores
  -1000 less its excess (radians; 1 for each fall).
plant:
  --users 0.8,1,1.2   the users' sizes q
  --bd BD             motor friction (default 0.0035, Anexo B)
  --saturation V      the voltage limit (default 24)
  --hold-seconds S    how long a torque must be held (default 300)
  --upper M           the largest torque tried, N·m (default 40)
  --step M            the ladder of torques that must all hold, N·m (default 0.25)
  --tolerance M       how closely the limit is found above it, N·m (default 0.01)
  --substeps N        Runge-Kutta steps a sample (default 2)
search:
  --global crs2|isres|none       (default crs2)
  --global-evaluations N         (default 1500)
  --local bobyqa|cobyla|none     (default bobyqa)
  --local-evaluations N          (default 200)
  --seed N                       NLopt's random seed (default 1)
  --digits D   significant digits of each number written (default 3); every
               candidate is scored with the numbers as they would be written
output:
  -o OUT.fuzzy       the tuned file (through a temporary file and a rename;
                     '-': standard output, and the report goes to stderr)
  --report OUT.md    the report (also printed) as a file
  --history OUT.csv  every evaluation: number, phase, score, best so far, factors
)";

namespace {

namespace plant = fuzzy::plant;
using fuzzy::dsl::NumberSite;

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

Wiring wiring_of(const fuzzy::System& model, const std::string& path) {
  constexpr std::array<std::string_view, 5> inputs{"phi3", "phi3_dot", "vel_right", "vel_left", "curv"};
  constexpr std::array<std::string_view, 2> outputs{"e_right", "e_left"};
  Wiring w;
  const auto fail = [&](const std::string& why) {
    fmt::print(stderr, "{}: error: {}; tune drives the vehicle: its controller reads phi3, phi3_dot, vel_right, vel_left and curv "
                       "and sets e_right and e_left\n", path, why);
    throw InputError(path);
  };
  if (model.inputs.size() != inputs.size())
    fail(fmt::format("it reads {} input{}", model.inputs.size(), model.inputs.size() == 1 ? "" : "s"));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto at = model.input_index(inputs[i]);
    if (!at) fail(fmt::format("no input '{}'", inputs[i]));
    w.inputs[i] = *at;
  }
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const auto at = model.output_index(outputs[o]);
    if (!at) fail(fmt::format("no output '{}'", outputs[o]));
    w.outputs[o] = *at;
  }
  return w;
}

/// A candidate's controller: the evaluator of its program, wired to the vehicle.
class Controller {
 public:
  Controller(fuzzy::SystemEvaluator evaluator, Wiring wiring)
      : evaluator_(std::move(evaluator)), wiring_(wiring), in_(evaluator_.input_count()), out_(evaluator_.output_count()) {}

  std::array<double, 2> operator()(const plant::WheelInputs& w) {
    const std::array<double, 5> signals{w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv};
    for (std::size_t i = 0; i < signals.size(); ++i) in_[wiring_.inputs[i]] = signals[i];
    evaluator_.evaluate(in_, out_);
    return {out_[wiring_.outputs[0]], out_[wiring_.outputs[1]]};
  }
  void batch(std::size_t n, const std::array<const double*, 5>& in, const std::array<double*, 2>& out) {
    for (std::size_t r = 0; r < n; ++r) {
      const auto e = (*this)({in[0][r], in[1][r], in[2][r], in[3][r], in[4][r]});
      out[0][r] = e[0];
      out[1][r] = e[1];
    }
  }

 private:
  fuzzy::SystemEvaluator evaluator_;
  Wiring wiring_;
  std::vector<double> in_, out_;
};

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
  [[nodiscard]] double worst_held() const {
    double worst = users.empty() ? std::nan("") : INFINITY;
    for (const auto& u : users) worst = std::isnan(u.held) ? u.held : std::min(worst, u.held);
    return worst;
  }
};

/// The search's view of the file: its numbers, the groups, and the score of any factors.
class Tuning {
 public:
  Tuning(fuzzy::dsl::Source source, std::vector<NumberSite> sites, std::vector<Group> groups, Settings settings, Wiring wiring)
      : source_(std::move(source)), sites_(std::move(sites)), groups_(std::move(groups)), settings_(std::move(settings)), wiring_(wiring) {
    for (const double q : settings_.users) people_.push_back(plant::thesis_parameters(q, settings_.bd));
  }

  [[nodiscard]] const std::vector<Group>& groups() const noexcept { return groups_; }
  [[nodiscard]] const std::vector<NumberSite>& sites() const noexcept { return sites_; }

  /// Each site's text under `factors` (one per group): rounded as written.
  [[nodiscard]] std::vector<std::string> texts(const std::vector<double>& factors) const {
    std::vector<std::string> out;
    for (const auto& s : sites_) out.push_back(s.number.text);
    for (std::size_t g = 0; g < groups_.size(); ++g)
      for (const std::size_t s : groups_[g].sites) out[s] = fuzzy::dsl::rounded_text(sites_[s].number.value * factors[g], settings_.digits);
    return out;
  }

  /// The file as it would be written under `factors`, in the canonical layout.
  [[nodiscard]] std::string text(const std::vector<double>& factors) const {
    const fuzzy::dsl::Source tuned{source_.name, fuzzy::dsl::with_numbers(source_, sites_, texts(factors))};
    fuzzy::dsl::Diagnostics ignored;
    const auto file = fuzzy::dsl::parse(tuned, ignored);
    return file ? fuzzy::dsl::formatted(*file, tuned) : tuned.text;
  }

  /// The peak leans the constraint compares with (FILE's own controller's).
  void set_reference(const Score& s) { reference_ = s.users; }

  /// The score of `factors`; the held torque of every user, or (what the
  /// objective needs) only of the weakest, the others' then lower bounds.
  [[nodiscard]] Score score(const std::vector<double>& factors, bool every_user = false) const {
    Score s;
    const auto texts_now = texts(factors);
    if (!ordered(texts_now)) return s;
    fuzzy::dsl::Diagnostics diagnostics;
    const auto system = fuzzy::dsl::load_system({source_.name, fuzzy::dsl::with_numbers(source_, sites_, texts_now)}, diagnostics);
    if (!system) return s;
    const fuzzy::SystemEvaluator program(*system);
    s.users.resize(people_.size());
    plant::parallel_for(people_.size(), [&](std::size_t u) { s.users[u] = scenario(program, people_[u], settings_.users[u]); });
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
          people_, settings_.test, [&](const std::vector<plant::HoldingRun>& runs) { return spread(program, runs); }, !every_user);
      for (std::size_t u = 0; u < torques.size(); ++u) s.users[u].held = torques[u];
      held = std::min(s.worst_held(), settings_.torque_target);
    }
    s.value = held - settings_.lean_weight * integral - settings_.tracking_weight * tracking - settings_.chatter_weight * chatter -
              settings_.voltage_weight * voltage;
    return s;
  }

 private:
  /// Whether every output's singletons keep their order.
  [[nodiscard]] bool ordered(const std::vector<std::string>& texts) const {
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

  [[nodiscard]] UserScore scenario(const fuzzy::SystemEvaluator& program, const plant::Parameters& p, double q) const {
    Controller controller(program, wiring_);
    plant::Trajectory t;
    const plant::Scenario thesis = plant::thesis_scenario(q);
    plant::run_nonlinear(p, thesis,
                         [&](const plant::Vector6& x, double h, double f) { return controller(plant::wheel_inputs(x, h, f)); },
                         settings_.test.conditions, t);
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
  [[nodiscard]] std::vector<char> spread(const fuzzy::SystemEvaluator& program, const std::vector<plant::HoldingRun>& runs) const {
    const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, std::max<std::size_t>(runs.size(), 1));
    std::vector<char> verdict(runs.size());
    plant::parallel_for(threads, [&](std::size_t t) {
      std::vector<plant::HoldingRun> mine;
      for (std::size_t i = t; i < runs.size(); i += threads) mine.push_back(runs[i]);
      Controller controller(program, wiring_);
      const auto held = plant::holds(mine, [&](std::size_t n, const auto& in, const auto& out) { controller.batch(n, in, out); },
                                     settings_.test);
      for (std::size_t j = 0; j < mine.size(); ++j) verdict[t + j * threads] = held[j];
    });
    return verdict;
  }

  fuzzy::dsl::Source source_;
  std::vector<NumberSite> sites_;
  std::vector<Group> groups_;
  Settings settings_;
  Wiring wiring_;
  std::vector<plant::Parameters> people_;
  std::vector<UserScore> reference_;
};

double number_option(const CommandLine& line, std::string_view option, double fallback) {
  const std::string text = line.value(option);
  if (text.empty()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) throw UsageError(fmt::format("tune: {} takes a number, not '{}'", option, text));
  return v;
}

std::vector<double> numbers_list(std::string_view option, const std::string& text) {
  std::vector<double> values;
  for (std::size_t at = 0; at <= text.size();) {
    const auto comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !(v > 0)) throw UsageError(fmt::format("tune: {} takes positive numbers, not '{}'", option, text));
    values.push_back(v);
    at = comma + 1;
  }
  return values;
}

/// --vary TARGET[,TARGET...][=LOW:HIGH], each site in one group at most.
std::vector<Group> groups_of(const CommandLine& line, const std::vector<NumberSite>& sites, double voltage_limit) {
  std::vector<Group> groups;
  std::map<std::size_t, std::string> taken;
  for (const auto& spec : line.values("--vary")) {
    Group g;
    const auto equals = spec.find('=');
    g.name = spec.substr(0, equals);
    if (equals != std::string::npos) {
      const std::string bounds = spec.substr(equals + 1);
      const auto colon = bounds.find(':');
      char* end = nullptr;
      g.low = std::strtod(bounds.c_str(), &end);
      const bool low_ok = colon != std::string::npos && end == bounds.c_str() + colon;
      const std::string high = colon == std::string::npos ? "" : bounds.substr(colon + 1);
      g.high = std::strtod(high.c_str(), &end);
      if (!low_ok || high.empty() || end != high.c_str() + high.size() || !(g.low > 0) || !(g.high >= g.low) || !std::isfinite(g.high))
        throw UsageError(fmt::format("tune: --vary {}: the factor's bounds are LOW:HIGH with 0 < LOW <= HIGH", spec));
    }
    for (std::size_t at = 0; at <= g.name.size();) {
      const auto comma = std::min(g.name.find(',', at), g.name.size());
      const std::string target = g.name.substr(at, comma - at);
      const auto named = fuzzy::dsl::sites_named(sites, target);
      if (named.empty()) throw UsageError(fmt::format("tune: --vary {}: '{}' names no number (an input, an output, or VARIABLE.TERM)", spec, target));
      for (const std::size_t s : named) {
        if (const auto [it, fresh] = taken.emplace(s, g.name); !fresh)
          throw UsageError(fmt::format("tune: --vary {}: '{}' moves already with --vary {}", spec, target, it->second));
        g.sites.push_back(s);
        if (sites[s].kind == NumberSite::Kind::singleton && sites[s].number.value != 0)
          g.high = std::min(g.high, voltage_limit / std::abs(sites[s].number.value));
      }
      at = comma + 1;
    }
    if (g.high < g.low)
      throw UsageError(fmt::format("tune: --vary {}: its singletons pass the {} V limit for every factor from {}", spec, voltage_limit, g.low));
    std::sort(g.sites.begin(), g.sites.end());
    groups.push_back(std::move(g));
  }
  if (groups.empty()) throw UsageError("tune: what may move? give at least one --vary (see 'fuzzc tune --help')");
  return groups;
}

nlopt::algorithm algorithm_named(std::string_view option, const std::string& name, bool global) {
  if (global && name == "crs2") return nlopt::GN_CRS2_LM;
  if (global && name == "isres") return nlopt::GN_ISRES;
  if (!global && name == "bobyqa") return nlopt::LN_BOBYQA;
  if (!global && name == "cobyla") return nlopt::LN_COBYLA;
  throw UsageError(fmt::format("tune: {} takes {}|none, not '{}'", option, global ? "crs2|isres" : "bobyqa|cobyla", name));
}

/// One evaluation, as the history keeps it.
struct Visit {
  std::string phase;
  std::vector<double> factors;
  Score score;
};

struct Search {
  const Tuning* tuning = nullptr;
  std::string phase;
  std::vector<Visit> visits;
  std::size_t best = 0;
};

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

void run_phase(Search& search, nlopt::algorithm algorithm, std::string phase, std::size_t evaluations, std::vector<double>& x,
               const std::vector<Group>& groups) {
  if (evaluations == 0) return;
  nlopt::opt opt(algorithm, static_cast<unsigned>(x.size()));
  std::vector<double> low, high;
  for (const auto& g : groups) {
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

std::string held_text(double held, double upper) {
  if (std::isnan(held)) return "-";
  return held >= upper ? fmt::format(">= {:.0f}", upper) : fmt::format("{:.2f}", held);
}

std::string report(const std::string& file, const Tuning& tuning, const Settings& settings, const Search& search, const Score& before,
                   const std::string& algorithms, double seconds) {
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

}  // namespace

int run_tune(Args args) {
  const CommandLine line("tune", args,
                         {"--vary", "-o", "--objective", "--lean-weight", "--voltage-weight", "--tracking-weight", "--chatter-weight", "--torque-target", "--users", "--bd", "--saturation", "--hold-seconds",
                          "--upper", "--step", "--tolerance", "--substeps", "--global", "--global-evaluations", "--local", "--local-evaluations", "--seed",
                          "--digits", "--report", "--history"});
  const std::string path = line.file();
  const std::string output = line.value("-o");
  if (output.empty()) throw UsageError("tune: where should the tuned file go? give -o OUT.fuzzy");

  Settings settings;
  if (const auto users = line.value("--users"); !users.empty()) settings.users = numbers_list("--users", users);
  settings.bd = number_option(line, "--bd", settings.bd);
  settings.test.conditions.voltage_limit = number_option(line, "--saturation", 24.0);
  settings.test.seconds = number_option(line, "--hold-seconds", settings.test.seconds);
  settings.test.upper = number_option(line, "--upper", settings.test.upper);
  settings.test.step = number_option(line, "--step", settings.test.step);
  settings.test.tolerance = number_option(line, "--tolerance", settings.test.tolerance);
  settings.test.conditions.substeps = std::max(1, static_cast<int>(number_option(line, "--substeps", 2)));
  settings.lean_weight = number_option(line, "--lean-weight", settings.lean_weight);
  settings.voltage_weight = number_option(line, "--voltage-weight", settings.voltage_weight);
  settings.tracking_weight = number_option(line, "--tracking-weight", settings.tracking_weight);
  settings.chatter_weight = number_option(line, "--chatter-weight", settings.chatter_weight);
  settings.torque_target = number_option(line, "--torque-target", settings.torque_target);
  settings.digits = std::clamp(static_cast<int>(number_option(line, "--digits", settings.digits)), 1, 17);
  if (const auto o = line.value("--objective"); !o.empty() && o != "held-torque" && o != "scenario")
    throw UsageError(fmt::format("tune: --objective takes held-torque|scenario, not '{}'", o));
  settings.held_torque = line.value("--objective") != "scenario";
  if (!(settings.test.seconds > 0 && settings.test.upper > 0 && settings.test.tolerance > 0 && settings.test.step > 0 && settings.test.conditions.voltage_limit > 0 &&
        settings.bd >= 0))
    throw UsageError("tune: --hold-seconds, --upper, --step, --tolerance and --saturation must be positive, --bd not negative");
  const std::string global = line.value("--global").empty() ? "crs2" : line.value("--global");
  const std::string local = line.value("--local").empty() ? "bobyqa" : line.value("--local");
  const auto global_evaluations = global == "none" ? 0 : static_cast<std::size_t>(std::max(0.0, number_option(line, "--global-evaluations", 1500)));
  const auto local_evaluations = local == "none" ? 0 : static_cast<std::size_t>(std::max(0.0, number_option(line, "--local-evaluations", 200)));
  const auto global_algorithm = global == "none" ? nlopt::GN_CRS2_LM : algorithm_named("--global", global, true);
  const auto local_algorithm = local == "none" ? nlopt::LN_BOBYQA : algorithm_named("--local", local, false);
  const auto seed = static_cast<unsigned long>(number_option(line, "--seed", 1));

  if (path.ends_with(".fll") || path.ends_with(".fis")) {
    fmt::print(stderr, "{}: error: tune writes a .fuzzy file with new numbers; import this one first (fuzzc import {} -o FILE.fuzzy)\n", path,
               path);
    throw InputError(path);
  }
  const fuzzy::System controller = load_system(path);
  const Wiring wiring = wiring_of(controller, path);
  if (fuzzy::SystemEvaluator(controller).stateful()) {
    fmt::print(stderr, "{}: error: its outputs keep state from one evaluation to the next (lock-previous, or a disabled output); tune runs "
                       "many vehicles through one evaluator and takes controllers without state only\n", path);
    throw InputError(path);
  }
  auto source = read_or_report(path);
  if (!source) throw InputError(path);
  fuzzy::dsl::Diagnostics diagnostics;
  const auto file = fuzzy::dsl::parse(*source, diagnostics);
  auto sites = fuzzy::dsl::number_sites(*file);
  auto groups = groups_of(line, sites, settings.test.conditions.voltage_limit);
  Tuning tuning(*source, std::move(sites), std::move(groups), settings, wiring);

  const auto started = std::chrono::steady_clock::now();
  const std::vector<double> ones(tuning.groups().size(), 1.0);
  const Score before = tuning.score(ones, true);
  if (before.users.empty() || std::any_of(before.users.begin(), before.users.end(), [](const UserScore& u) { return !u.standing; }))
    fmt::print(stderr, "{}: warning: its own numbers do not keep every user standing through the thesis scenario\n", path);
  tuning.set_reference(before);

  Search search;
  search.tuning = &tuning;
  std::vector<double> x;
  for (const auto& g : tuning.groups()) x.push_back(std::clamp(0.0, std::log(g.low), std::log(g.high)));
  nlopt::srand(seed);
  std::string algorithms;
  if (global_evaluations > 0) {
    run_phase(search, global_algorithm, global, global_evaluations, x, tuning.groups());
    algorithms = fmt::format("{} ({} evaluations)", global == "crs2" ? "CRS2 with local mutation" : "ISRES", global_evaluations);
  }
  if (local_evaluations > 0) {
    run_phase(search, local_algorithm, local, local_evaluations, x, tuning.groups());
    algorithms += fmt::format("{}{} ({} evaluations)", algorithms.empty() ? "" : " then ", local == "bobyqa" ? "BOBYQA" : "COBYLA", local_evaluations);
  }
  if (search.visits.empty()) throw UsageError("tune: --global none and --local none leave nothing to search");
  algorithms += fmt::format(", seed {}", seed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (const auto h = line.value("--history"); !h.empty())
    if (const int status = write_or_report(h, history_csv(tuning, search)); status != exit_ok) return status;
  auto& best = search.visits[search.best];
  if (!(best.score.value > -1000)) {
    fmt::print(stderr, "{}: error: no candidate met the constraints (the thesis scenario, every user standing, peak leans within FILE's)\n", path);
    return exit_bad_input;
  }
  best.score = tuning.score(best.factors, true);  // every user's held torque, for the report (the same score)
  const std::string text = report(path, tuning, settings, search, before, algorithms, seconds);
  fmt::print(output == "-" ? stderr : stdout, "{}", text);
  if (const int status = write_or_report(output, tuning.text(best.factors)); status != exit_ok) return status;
  if (const auto r = line.value("--report"); !r.empty())
    return write_or_report(r, text);
  return exit_ok;
}

}  // namespace fuzzc
