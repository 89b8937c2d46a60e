// Evaluates the generated header N times over a ring of states, for counting
// instructions per step with callgrind (bench/count_instructions.sh).
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "segway.hpp"

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 1000;
  std::vector<segway::Inputs> ring;
  for (int k = 0; k < 1024; ++k) {  // states spread over every input's sets
    const double u = (k % 97) / 48.0 - 1.0, v = (k % 89) / 44.0 - 1.0;
    ring.push_back({0.02 * u, 0.15 * v, 1.5 * u * v, -1.2 * v, 0.5 * u});
  }
  double sum = 0;
  for (long i = 0; i < n; ++i) {
    const auto out = segway::evaluate(ring[static_cast<std::size_t>(i) & 1023]);
    sum += out.e_right + out.e_left;
  }
  std::printf("%.17g\n", sum);
  return 0;
}
