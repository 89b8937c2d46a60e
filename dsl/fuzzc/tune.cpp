// fuzzc tune FILE.fuzzy --vary ...: a vehicle controller's numbers searched
// with NLopt on the nonlinear plant, the rules kept as they are.
//
// The search itself is tune/ (fuzzy::tune): here, its options and what it writes.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "cli.hpp"
#include "fuzzy/dsl/parameters.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/tune/report.hpp"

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

using fuzzy::dsl::NumberSite;
using namespace fuzzy::tune;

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
  if (const auto algorithm = fuzzy::tune::algorithm_named(name, global)) return *algorithm;
  throw UsageError(fmt::format("tune: {} takes {}|none, not '{}'", option, global ? "crs2|isres" : "bobyqa|cobyla", name));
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
  std::string why;
  const auto wiring = wiring_of(controller, why);
  if (!wiring) {
    fmt::print(stderr, "{}: error: {}; tune drives the vehicle: its controller reads phi3, phi3_dot, vel_right, vel_left and curv "
                       "and sets e_right and e_left\n", path, why);
    throw InputError(path);
  }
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
  Tuning tuning(*source, std::move(sites), std::move(groups), settings, *wiring);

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
    run_phase(search, global_algorithm, global, global_evaluations, x);
    algorithms = fmt::format("{} ({} evaluations)", global == "crs2" ? "CRS2 with local mutation" : "ISRES", global_evaluations);
  }
  if (local_evaluations > 0) {
    run_phase(search, local_algorithm, local, local_evaluations, x);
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
  const std::string text = report(path, tuning, search, before, algorithms, seconds);
  fmt::print(output == "-" ? stderr : stdout, "{}", text);
  if (const int status = write_or_report(output, tuning.text(best.factors)); status != exit_ok) return status;
  if (const auto r = line.value("--report"); !r.empty())
    return write_or_report(r, text);
  return exit_ok;
}

}  // namespace fuzzc
