// One made-up engine's header against fuzzylite 6 (sweep.sh compiles this once per
// engine, with FUZZC_HEADER naming the header `fuzzc compile --namespace sweep` wrote):
// 3000 points in one stream through both, at random in and beyond each input's range, at
// and next to its terms' numbers, NaN and ±inf; every output bit for bit. Then the batch form on
// the same points against the header's one evaluation from a new state each.
//   driver FILE.fll SEED      (exit 1 if any output differs)
#include FUZZC_HEADER

#include <fl/Headers.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr std::size_t input_count = sizeof(sweep::Inputs) / sizeof(sweep::scalar);
constexpr std::size_t output_count = sizeof(sweep::Outputs) / sizeof(sweep::scalar);

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

/// An input's value: mostly at random over its range and a fifth of it either side, else one
/// of the range's ends, a number of one of its terms or that number's neighbour, NaN or ±inf.
double draw(fl::InputVariable& v, std::mt19937_64& rng) {
  const double low = v.getMinimum(), high = v.getMaximum(), width = high - low;
  const auto kind = rng() % 50;
  if (kind == 0) return std::nan("");
  if (kind == 8) return (rng() & 1) != 0 ? INFINITY : -INFINITY;
  if (kind == 1) return low;
  if (kind == 2) return high;
  if (kind < 8 && v.numberOfTerms() > 0) {
    std::istringstream numbers(v.getTerm(rng() % v.numberOfTerms())->parameters());
    std::vector<double> found;
    for (std::string word; numbers >> word;) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (end != word.c_str() && *end == '\0') found.push_back(x);
    }
    if (!found.empty()) {
      const double x = found[rng() % found.size()];
      return kind == 6 ? std::nextafter(x, INFINITY) : kind == 7 ? std::nextafter(x, -INFINITY) : x;
    }
  }
  return std::uniform_real_distribution<double>(low - 0.2 * width, high + 0.2 * width)(rng);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: driver FILE.fll SEED\n");
    return 2;
  }
  std::ifstream file(argv[1]);
  std::stringstream text;
  text << file.rdbuf();
  const std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(text.str()));
  if (engine->numberOfInputVariables() != input_count || engine->numberOfOutputVariables() != output_count) {
    std::printf("%s: the header has %zu inputs and %zu outputs, fuzzylite's engine %zu and %zu\n", argv[1], input_count, output_count,
                engine->numberOfInputVariables(), engine->numberOfOutputVariables());
    return 1;
  }
  std::mt19937_64 rng(std::stoull(argv[2]));
  constexpr std::size_t points = 3000;
  std::vector<std::vector<double>> in(input_count, std::vector<double>(points)), alone(output_count, std::vector<double>(points));
  sweep::State state{};
  std::size_t differing = 0, finite = 0;
  for (std::size_t p = 0; p < points; ++p) {
    sweep::scalar x[input_count + 1];
    for (std::size_t i = 0; i < input_count; ++i) {
      x[i] = in[i][p] = draw(*engine->getInputVariable(i), rng);
      engine->getInputVariable(i)->setValue(x[i]);
    }
    engine->process();
    sweep::Inputs inputs;
    std::memcpy(&inputs, x, sizeof inputs);
    const sweep::Outputs outputs = sweep::evaluate(inputs, state);
    sweep::State fresh{};
    const sweep::Outputs from_new = sweep::evaluate(inputs, fresh);
    sweep::scalar y[output_count], y_alone[output_count];
    std::memcpy(y, &outputs, sizeof outputs);
    std::memcpy(y_alone, &from_new, sizeof from_new);
    for (std::size_t o = 0; o < output_count; ++o) {
      alone[o][p] = y_alone[o];
      const double theirs = engine->getOutputVariable(o)->getValue();
      if (std::isfinite(theirs)) ++finite;
      if (same(theirs, y[o])) continue;
      if (differing++ < 3) {
        std::printf("  at (");
        for (std::size_t i = 0; i < input_count; ++i) std::printf("%s%.17g", i ? ", " : "", x[i]);
        std::printf("): %s: fuzzylite %.17g, header %.17g\n", engine->getOutputVariable(o)->getName().c_str(), theirs, y[o]);
      }
    }
  }
  std::vector<std::vector<double>> out(output_count, std::vector<double>(points));
  const sweep::scalar* in_arrays[input_count + 1];
  sweep::scalar* out_arrays[output_count];
  for (std::size_t i = 0; i < input_count; ++i) in_arrays[i] = in[i].data();
  for (std::size_t o = 0; o < output_count; ++o) out_arrays[o] = out[o].data();
  sweep::InputArrays batch_in;
  sweep::OutputArrays batch_out;
  std::memcpy(&batch_in, in_arrays, sizeof batch_in);
  std::memcpy(&batch_out, out_arrays, sizeof batch_out);
  std::vector<sweep::State> states(points);
  sweep::evaluate(batch_in, batch_out, points, states.data());
  std::size_t batch_differing = 0;
  for (std::size_t o = 0; o < output_count; ++o)
    for (std::size_t p = 0; p < points; ++p) batch_differing += !same(out[o][p], alone[o][p]);
  std::printf("%s: %zu of %zu outputs differ from fuzzylite's (%zu of its are numbers); the batch: %zu differ\n",
              std::filesystem::path(argv[1]).filename().c_str(), differing, points * output_count, finite, batch_differing);
  return differing == 0 && batch_differing == 0 ? 0 : 1;
}
