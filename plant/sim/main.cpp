// segway-sim: the thesis's closed loops on the built-in linearised plant.
//
//   segway-sim                      the main job: every controller, q = 0.8, 1.0, 1.2,
//                                   the thesis scenario; a comparison table and plots
//   segway-sim run ...              one run, as CSV and plots
//   segway-sim model ...            A, B, eigenvalues, ranks, the LQR recomputed
//   segway-sim limits ...           the largest constant M1 a controller holds
//   segway-sim sweep|rhs|montecarlo  (see --help)
// One file per command; sim.hpp is what they share.

#include <fmt/format.h>

#include "sim.hpp"

namespace {

using namespace segway_sim;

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
