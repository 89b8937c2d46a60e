// The 100 Hz loop's costs, side by side in one run (Google Benchmark):
//   step/*       one controller step of rules/segway.fuzzy, both wheels
//   iteration/*  one 100 Hz iteration: controller + plant update
//   chain/*      the header's step, each step's inputs waiting for the outputs of the one before
//   run24s/*     a whole 24 s closed-loop run, 2400 steps
//   batch4096/*  4096 states: a scalar loop against the two batch forms
//   sweep/*      (q, M1) closed-loop runs on every core, one at a time and batched
//   hold300s/*   what fuzzc tune scores a candidate by: the weakest of three
//                users' held torque over 300 s on the nonlinear plant (one
//                thread), through the tuner's evaluator and the generated header
// The inputs are a ring of realistic states (the fuzzy loop's own on the thesis
// scenario, q = 0.8, 1.0, 1.2), so no step sees the input of the one before.

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "anexo_b.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/plant/closed_loop.hpp"
#include "fuzzy/plant/generated_controller.hpp"
#include "fuzzy/plant/holding.hpp"
#include "fuzzy/plant/lqr.hpp"
#include "fuzzy/plant/nonlinear_loop.hpp"
#include "fuzzylite_engine.hpp"
#include "segway.hpp"
#include "segway_float.hpp"
#include "segway_tuned.hpp"
#include "segway.h"
#include "segway_q15.h"

namespace {

using namespace fuzzy::plant;
using Inputs5 = std::array<double, 5>;

const fuzzy::System& model() {
  static const fuzzy::System m = [] {
    fuzzy::dsl::Diagnostics diagnostics;
    auto loaded = fuzzy::dsl::load_system(fuzzy::dsl::read_source(FUZZC_SEGWAY_RULES), diagnostics);
    if (!loaded) throw std::runtime_error("cannot load " FUZZC_SEGWAY_RULES);
    return std::move(*loaded);
  }();
  return m;
}

std::array<double, 2> header_controller(const WheelInputs& w) {
  const auto o = segway::evaluate(segway::Inputs{w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv});
  return {o.e_right, o.e_left};
}

SampledPlant fuzzy_plant(double q) { return sample(linearise(thesis_parameters(q, bd_anexo_b))); }

constexpr std::size_t ring_size = 4096;  // a power of two: the index wraps with a mask

const std::vector<Inputs5>& ring() {
  static const std::vector<Inputs5> states = [] {
    std::vector<Inputs5> out;
    for (std::size_t k = 0; out.size() < ring_size; ++k) {
      const double q = 0.8 + 0.2 * static_cast<double>(k % 3);
      const auto scenario = thesis_scenario(q);
      const auto run = run_fuzzy(fuzzy_plant(q), scenario, header_controller);
      for (std::size_t j = k / 3; j < run.x.size() && out.size() < ring_size; j += 7) {
        const auto w = wheel_inputs(run.x[j], scenario.h[j], scenario.f[j]);
        out.push_back({w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv});
      }
    }
    return out;
  }();
  return states;
}

template <class Step>
void step_benchmark(benchmark::State& state, Step&& step) {
  const auto& states = ring();
  std::size_t i = 0;
  for (auto _ : state) {
    auto out = step(states[i]);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (ring_size - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void step_fuzzylite(benchmark::State& state) {
  bench::FuzzyliteEngine engine(model());
  std::array<double, 2> out{};
  step_benchmark(state, [&](const Inputs5& x) {
    engine.process(x, out);
    return out;
  });
}

void step_interpreter(benchmark::State& state) {
  const fuzzy::System system = model();
  fuzzy::SystemState memory = fuzzy::initial_state(system);
  fuzzy::SystemTrace trace;
  step_benchmark(state, [&](const Inputs5& x) {
    fuzzy::evaluate(system, x, memory, trace);
    return std::array{trace.outputs[0], trace.outputs[1]};
  });
}

void step_evaluator(benchmark::State& state) {
  fuzzy::Evaluator evaluator(fuzzy::compile(model()));
  std::array<double, 2> out{};
  step_benchmark(state, [&](const Inputs5& x) {
    evaluator.evaluate(x, out);
    return out;
  });
}

void step_header_double(benchmark::State& state) {
  step_benchmark(state, [](const Inputs5& x) { return segway::evaluate(segway::Inputs{x[0], x[1], x[2], x[3], x[4]}); });
}

/// The header's step as a chain: every input of a step waits for the step before's outputs
/// (plus e - e, which is 0 for the finite voltages: a subtraction and an addition, 3 cycles
/// each on AMD's Zen, added to the controller's own latency), as in the closed loop;
/// step/header_double is the same work with every step independent.
void chain_header_double(benchmark::State& state) {
  const auto& states = ring();
  std::size_t i = 0;
  segway::Outputs last{0.0, 0.0};
  for (auto _ : state) {
    const Inputs5& x = states[i];
    const double zero = last.e_right - last.e_right;
    last = segway::evaluate(segway::Inputs{x[0] + zero, x[1] + zero, x[2] + zero, x[3] + zero, x[4] + zero});
    i = (i + 1) & (ring_size - 1);
  }
  benchmark::DoNotOptimize(last);
  state.SetItemsProcessed(state.iterations());
}

void step_c_double(benchmark::State& state) {
  step_benchmark(state, [](const Inputs5& x) {
    const segway_inputs in{x[0], x[1], x[2], x[3], x[4]};
    return segway_evaluate(&in);
  });
}

/// The Q15 evaluator alone: the inputs are converted before timing.
void step_c_q15(benchmark::State& state) {
  std::vector<segway_q15_inputs> q;
  for (const auto& x : ring()) {
    const segway_q15_real_inputs real{x[0], x[1], x[2], x[3], x[4]};
    q.push_back(segway_q15_inputs_from_real(&real));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto out = segway_q15_evaluate(&q[i]);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (ring_size - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void step_header_float(benchmark::State& state) {
  std::vector<segway_float::Inputs> floats;
  for (const auto& x : ring())
    floats.push_back({static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]), static_cast<float>(x[3]),
                      static_cast<float>(x[4])});
  std::size_t i = 0;
  for (auto _ : state) {
    auto out = segway_float::evaluate(floats[i]);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (ring_size - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void step_anexo_b(benchmark::State& state) {
  step_benchmark(state, [](const Inputs5& x) { return oracle::anexo_b({x[0], x[1], x[2], x[3], x[4]}); });
}

// ---- the loop ----------------------------------------------------------------

void iteration_fuzzy(benchmark::State& state) {
  const auto plant = fuzzy_plant(1.0);
  const auto& states = ring();
  std::size_t i = 0;
  for (auto _ : state) {
    // A state from the ring, so the controller and the plant update see fresh values.
    const Inputs5& w = states[i];
    Vector6 x;
    x << 0.0, 0.0, w[0], w[1], w[2], w[3];
    const auto u = header_controller(wheel_inputs(x, 0.0, 0.0));
    Vector6 next = plant.G * x + plant.H * Eigen::Vector3d(u[0], u[1], 5.0);
    benchmark::DoNotOptimize(next);
    i = (i + 1) & (ring_size - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void run24s_fuzzy(benchmark::State& state) {
  const auto plant = fuzzy_plant(1.0);
  const auto scenario = thesis_scenario(1.0);
  Trajectory run;
  for (auto _ : state) {
    run_fuzzy(plant, scenario, header_controller, run);
    benchmark::DoNotOptimize(run.x.back());
  }
  state.SetItemsProcessed(state.iterations());
}

/// The same run on the nonlinear plant (±24 V), RK4 with the argument's steps
/// per sample: the target is within 20x of run24s/fuzzy.
void run24s_fuzzy_nonlinear(benchmark::State& state) {
  const Parameters p = thesis_parameters(1.0, bd_anexo_b);
  const auto scenario = thesis_scenario(1.0);
  Conditions conditions;
  conditions.voltage_limit = 24;
  conditions.substeps = static_cast<int>(state.range(0));
  const auto controller = [](const Vector6& x, double h, double f) { return header_controller(wheel_inputs(x, h, f)); };
  Trajectory run;
  for (auto _ : state) {
    run_nonlinear(p, scenario, controller, conditions, run);
    benchmark::DoNotOptimize(run.x.back());
  }
  state.SetItemsProcessed(state.iterations());
}

void run24s_lqr(benchmark::State& state) {
  const auto m = linearise(thesis_parameters(1.0, bd_anexo_a));
  const auto scenario = thesis_scenario(1.0);
  Trajectory run;
  for (auto _ : state) {
    run_lqr_observer(m, scenario, published_K(), published_observer_gain(), run);
    benchmark::DoNotOptimize(run.x.back());
  }
  state.SetItemsProcessed(state.iterations());
}

void run24s_lqr_discrete(benchmark::State& state) {
  const auto plant = sample(linearise(thesis_parameters(1.0, bd_anexo_a)));
  const Matrix26 K = dlqr(plant.G, plant.H.leftCols<2>(), thesis_Q(), thesis_R()).K;
  const auto scenario = thesis_scenario(1.0);
  Trajectory run;
  for (auto _ : state) {
    run_lqr_discrete(plant, scenario, K, run);
    benchmark::DoNotOptimize(run.x.back());
  }
  state.SetItemsProcessed(state.iterations());
}

// ---- batches -----------------------------------------------------------------

struct Batch {
  std::vector<segway::Inputs> aos;
  std::vector<double> columns[5];
  std::vector<segway::Outputs> out;
  std::vector<double> right, left;
  Batch() : out(ring_size), right(ring_size), left(ring_size) {
    for (const auto& x : ring()) {
      aos.push_back({x[0], x[1], x[2], x[3], x[4]});
      for (std::size_t i = 0; i < 5; ++i) columns[i].push_back(x[i]);
    }
  }
};

void batch4096_scalar_loop(benchmark::State& state) {
  Batch b;
  for (auto _ : state) {
    for (std::size_t k = 0; k < ring_size; ++k) b.out[k] = segway::evaluate(b.aos[k]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ring_size));
}

void batch4096_array_of_structs(benchmark::State& state) {
  Batch b;
  for (auto _ : state) {
    segway::evaluate(b.aos.data(), b.out.data(), ring_size);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ring_size));
}

void batch4096_struct_of_arrays(benchmark::State& state) {
  Batch b;
  const segway::InputArrays in{b.columns[0].data(), b.columns[1].data(), b.columns[2].data(), b.columns[3].data(), b.columns[4].data()};
  const segway::OutputArrays out{b.right.data(), b.left.data()};
  for (auto _ : state) {
    segway::evaluate(in, out, ring_size);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ring_size));
}

// ---- the (q, M1) sweep ---------------------------------------------------------

/// Nine users (q = 0.8 .. 1.2) by 64 constant torques (0 .. 12.6 N·m): each
/// thread takes every n-th run; one item is one 24 s closed-loop run.
void sweep_q_m1(benchmark::State& state) {
  constexpr int users = 9, torques = 64;
  std::vector<SampledPlant> plants;
  for (int u = 0; u < users; ++u) plants.push_back(fuzzy_plant(0.8 + 0.05 * u));
  std::vector<Scenario> scenarios;
  for (int t = 0; t < torques; ++t) scenarios.push_back(constant_torque(0.2 * t));
  int next = state.thread_index();
  Trajectory run;
  for (auto _ : state) {
    run_fuzzy(plants[static_cast<std::size_t>(next % users)], scenarios[static_cast<std::size_t>((next / users) % torques)],
              header_controller, run);
    benchmark::DoNotOptimize(run.x.back());
    next += state.threads();
  }
  state.SetItemsProcessed(state.iterations());
}

/// The same grid with sweep_fuzzy: per iteration one user's 64 torques advance
/// together through the structure-of-arrays header; threads take alternate users.
void sweep_q_m1_batched(benchmark::State& state) {
  constexpr int users = 9, torques = 64;
  std::vector<SampledPlant> plants;
  for (int u = 0; u < users; ++u) plants.push_back(fuzzy_plant(0.8 + 0.05 * u));
  std::vector<double> m1;
  for (int t = 0; t < torques; ++t) m1.push_back(0.2 * t);
  const BatchFuzzyController controller = generated_batch<segway::InputArrays, segway::OutputArrays>();
  int next = state.thread_index();
  for (auto _ : state) {
    auto runs = sweep_fuzzy(plants[static_cast<std::size_t>(next % users)], m1, 24.0, controller);
    benchmark::DoNotOptimize(runs.back().final_state);
    next += state.threads();
  }
  state.SetItemsProcessed(state.iterations() * torques);
}

// ---- the tuner's objective -------------------------------------------------------

/// plant::held_torques for q = 0.8, 1, 1.2 (weakest only, as the objective asks)
/// with rules/segway_tuned.fuzzy, its runs through `controller` on one thread.
void hold_benchmark(benchmark::State& state, const BatchFuzzyController& controller) {
  const std::vector<Parameters> users{thesis_parameters(0.8, bd_anexo_b), thesis_parameters(1.0, bd_anexo_b), thesis_parameters(1.2, bd_anexo_b)};
  HoldingTest test;
  test.conditions.voltage_limit = 24;
  std::size_t runs = 0;
  for (auto _ : state) {
    const auto held = held_torques(users, test, [&](const std::vector<HoldingRun>& batch) {
      runs += batch.size();
      return holds(batch, controller, test);
    }, true);
    benchmark::DoNotOptimize(held);
  }
  state.counters["runs"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kAvgIterations);
}

void hold300s_evaluator(benchmark::State& state) {
  fuzzy::dsl::Diagnostics diagnostics;
  const auto tuned = fuzzy::dsl::load_system(fuzzy::dsl::read_source(FUZZC_SEGWAY_TUNED_RULES), diagnostics);
  if (!tuned) throw std::runtime_error("cannot load " FUZZC_SEGWAY_TUNED_RULES);
  fuzzy::Evaluator evaluator(fuzzy::compile(*tuned));
  hold_benchmark(state, [&](std::size_t n, const std::array<const double*, 5>& in, const std::array<double*, 2>& out) {
    std::array<double, 5> x{};
    std::array<double, 2> e{};
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t i = 0; i < 5; ++i) x[i] = in[i][r];
      evaluator.evaluate(x, e);
      out[0][r] = e[0];
      out[1][r] = e[1];
    }
  });
}

void hold300s_header(benchmark::State& state) {
  hold_benchmark(state, generated_batch<segway_tuned::InputArrays, segway_tuned::OutputArrays>());
}

}  // namespace

BENCHMARK(step_fuzzylite)->Name("step/fuzzylite");
BENCHMARK(step_interpreter)->Name("step/interpreter");
BENCHMARK(step_evaluator)->Name("step/evaluator");
BENCHMARK(step_header_double)->Name("step/header_double");
BENCHMARK(step_header_float)->Name("step/header_float");
BENCHMARK(step_c_double)->Name("step/c_double");
BENCHMARK(step_c_q15)->Name("step/c_q15");
BENCHMARK(step_anexo_b)->Name("step/anexo_b");
BENCHMARK(chain_header_double)->Name("chain/header_double");
BENCHMARK(iteration_fuzzy)->Name("iteration/fuzzy");
BENCHMARK(run24s_fuzzy)->Name("run24s/fuzzy")->Unit(benchmark::kMicrosecond);
BENCHMARK(run24s_fuzzy_nonlinear)->Name("run24s/fuzzy_nonlinear")->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(run24s_lqr_discrete)->Name("run24s/lqr_discrete")->Unit(benchmark::kMicrosecond);
BENCHMARK(run24s_lqr)->Name("run24s/lqr")->Unit(benchmark::kMicrosecond);
BENCHMARK(batch4096_scalar_loop)->Name("batch4096/scalar_loop")->Unit(benchmark::kMicrosecond);
BENCHMARK(batch4096_array_of_structs)->Name("batch4096/array_of_structs")->Unit(benchmark::kMicrosecond);
BENCHMARK(batch4096_struct_of_arrays)->Name("batch4096/struct_of_arrays")->Unit(benchmark::kMicrosecond);
BENCHMARK(sweep_q_m1)->Name("sweep/q_m1")->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(hold300s_evaluator)->Name("hold300s/evaluator")->Unit(benchmark::kMillisecond);
BENCHMARK(hold300s_header)->Name("hold300s/header")->Unit(benchmark::kMillisecond);
BENCHMARK(sweep_q_m1_batched)->Name("sweep/q_m1_batched")->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

namespace {

/// Before timing anything: fuzzylite must compute what fuzzc computes on the
/// ring (within 1e-5: fuzzylite treats activations below 1e-6 as zero), and
/// every evaluator must agree with the interpreter.
void cross_check() {
  bench::FuzzyliteEngine engine(model());
  const fuzzy::System system = model();
  fuzzy::SystemState memory = fuzzy::initial_state(system);
  fuzzy::SystemTrace trace;
  std::array<double, 2> peer{};
  double worst = 0;
  for (const auto& x : ring()) {
    fuzzy::evaluate(system, x, memory, trace);
    engine.process(x, peer);
    const auto header = segway::evaluate(segway::Inputs{x[0], x[1], x[2], x[3], x[4]});
    if (header.e_right != trace.outputs[0] || header.e_left != trace.outputs[1])
      throw std::runtime_error("the generated header disagrees with the interpreter");
    for (int o = 0; o < 2; ++o) worst = std::max(worst, std::abs(peer[o] - trace.outputs[o]));
  }
  if (!(worst <= 1e-5)) throw std::runtime_error(fmt::format("fuzzylite differs from fuzzc by {} V on the ring", worst));
  benchmark::AddCustomContext("fuzzylite_agreement", fmt::format("{} states, largest difference {:.2e} V", ring().size(), worst));
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("model name")) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  cross_check();
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("build_flags", FUZZC_FLAGS);
  benchmark::AddCustomContext("compiler", FUZZC_COMPILER);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
