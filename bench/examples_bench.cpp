// fuzzylite's 18 shipped examples, side by side in one run: fuzzylite 6's
// Engine::process, fuzzc's reference interpreter, its in-process evaluator of
// the flat IR, and the header fuzzc compiled from the .fll at build time, one
// evaluation at a time and in its batch form (time per state), all on the
// inputs of each example's .fld (its 1024-row grid), fed in order.
//
//   build/bench/examples_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//       --benchmark_out=examples.json --benchmark_out_format=json
//   python3 bench/examples_report.py examples.json

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "examples_bench.hpp"
#include "fld_grid.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/engine/inference.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace {

namespace fs = std::filesystem;

struct Example {
  std::string name;
  std::string text;
  fuzzy::System system;
  fuzzy::SystemProgram program;
  bench::Points points;  ///< the .fld's input grid, as fuzzylite computed it
};

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}


std::vector<Example> examples() {
  const fs::path root = FUZZYLITE_EXAMPLES_DIR;
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const fs::path& p = entry.path();
    if (p.extension() == ".fll" && p.string().find("/original/") == std::string::npos && fs::exists(fs::path(p).replace_extension(".fld")))
      files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  if (files.size() != 18) throw std::runtime_error("expected fuzzylite's 18 examples with a .fld in " + root.string());
  std::vector<Example> out;
  for (const auto& p : files) {
    const std::string text = read(p);
    fuzzy::dsl::Diagnostics diagnostics;
    auto system = fuzzy::dsl::read_fll({p.string(), text}, diagnostics);
    if (!system) throw std::runtime_error("cannot read " + p.string());
    std::string name = fs::relative(p, root).replace_extension().string();
    std::replace(name.begin(), name.end(), '/', '.');
    auto points = conformance::fld_grid(*system);
    fuzzy::SystemProgram program = fuzzy::compile(*system);
    out.push_back({name, text, std::move(*system), std::move(program), {std::move(points)}});
  }
  return out;
}

void fuzzylite_process(benchmark::State& state, const Example* example) {
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(example->text));
  std::vector<fl::InputVariable*> inputs = engine->inputVariables();
  double sink = 0;
  std::size_t row = 0;
  for (auto _ : state) {
    const auto& x = example->points.rows[row];
    for (std::size_t i = 0; i < x.size(); ++i) inputs[i]->setValue(x[i]);
    engine->process();
    sink += engine->getOutputVariable(0)->getValue();
    row = row + 1 == example->points.rows.size() ? 0 : row + 1;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}

void fuzzc_interpreter(benchmark::State& state, const Example* example) {
  fuzzy::SystemState memory = fuzzy::initial_state(example->system);
  fuzzy::SystemTrace trace;
  double sink = 0;
  std::size_t row = 0;
  for (auto _ : state) {
    fuzzy::evaluate(example->system, example->points.rows[row], memory, trace);
    sink += trace.outputs[0];
    row = row + 1 == example->points.rows.size() ? 0 : row + 1;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}

void fuzzc_evaluator(benchmark::State& state, const Example* example) {
  fuzzy::ProgramState memory = fuzzy::initial_state(example->program);
  std::vector<double> slots;
  double sink = 0;
  std::size_t row = 0;
  for (auto _ : state) {
    fuzzy::evaluate(example->program, example->points.rows[row], memory, slots);
    sink += memory.values[0];
    row = row + 1 == example->points.rows.size() ? 0 : row + 1;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}

/// The C library calls one evaluation of tsukamoto.fll's header makes, on the arguments it
/// makes them with at each row (computed beforehand, as the header does): `pow` of each Bell
/// term's |x - c| / w to the 2 * slope, and `log` of 1 / w - 1 for each Sigmoid conclusion's
/// degree w. Timed alone, the three calls of one kind independent of each other, as they are in
/// the header: the least time the header can take with them (the numbers are tsukamoto.fll's).
struct TsukamotoCalls {
  std::vector<std::array<double, 3>> bases, logs;
};

TsukamotoCalls tsukamoto_arguments(const Example& example) {
  constexpr double centers[] = {-10.0, 0.0, 10.0}, width = 5.0;
  TsukamotoCalls calls;
  for (const auto& row : example.points.rows) {
    std::array<double, 3> base{}, log{};
    for (int t = 0; t < 3; ++t) {
      base[t] = std::fabs((row[0] - centers[t]) / width);
      const double w = 1.0 / (1.0 + std::pow(base[t], 2.0 * 3.0));
      log[t] = 1.0 / w - 1.0;
    }
    calls.bases.push_back(base);
    calls.logs.push_back(log);
  }
  return calls;
}

template <bool Pow>
void tsukamoto_calls(benchmark::State& state, const Example* example) {
  static const TsukamotoCalls calls = tsukamoto_arguments(*example);
  const auto& arguments = Pow ? calls.bases : calls.logs;
  std::size_t row = 0;
  for (auto _ : state) {
    for (const double a : arguments[row]) {
      double y = Pow ? std::pow(a, 2.0 * 3.0) : std::log(a);
      benchmark::DoNotOptimize(y);
    }
    row = row + 1 == arguments.size() ? 0 : row + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

namespace bench {
std::map<std::string, HeaderBenchmarks>& header_benchmarks() {
  static std::map<std::string, HeaderBenchmarks> all;
  return all;
}
}  // namespace bench

int main(int argc, char** argv) {
  static const std::vector<Example> all = examples();
  // A fixed number of iterations, for counting instructions (bench/count_example_instructions.sh).
  const char* fixed = std::getenv("FUZZC_BENCH_ITERATIONS");
  const auto add = [&](const std::string& name, auto function, const auto* argument) {
    auto* b = benchmark::RegisterBenchmark(name.c_str(), function, argument);
    if (fixed) b->Iterations(std::stoll(fixed));
  };
  for (const Example& e : all) {
    const auto header = bench::header_benchmarks().find(e.name);
    if (header == bench::header_benchmarks().end()) throw std::runtime_error("no generated header for " + e.name);
    add("example/" + e.name + "/fuzzylite", fuzzylite_process, &e);
    add("example/" + e.name + "/interpreter", fuzzc_interpreter, &e);
    add("example/" + e.name + "/evaluator", fuzzc_evaluator, &e);
    add("example/" + e.name + "/header", header->second.scalar, &e.points);
    add("example/" + e.name + "/batch", header->second.batch, &e.points);
    if (e.name == "tsukamoto.tsukamoto") {
      add("libm/" + e.name + "/pow", tsukamoto_calls<true>, &e);
      add("libm/" + e.name + "/log", tsukamoto_calls<false>, &e);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
