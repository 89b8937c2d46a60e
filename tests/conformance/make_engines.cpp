// Writes made-up FLL engines (engines.hpp's EngineMaker: every term class,
// hedge, norm, activation method and defuzzifier, chained rules, weights,
// disabled parts, lock-range, lock-previous) for the build to compile into
// headers: make_engines DIR COUNT SEED writes DIR/made_0.fll ... DIR/made_<COUNT-1>.fll.

#include <fstream>
#include <iostream>
#include <string>

#include "engines.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: make_engines DIR COUNT SEED\n";
    return 2;
  }
  const std::string dir = argv[1];
  const int count = std::stoi(argv[2]);
  conformance::EngineMaker maker(static_cast<unsigned>(std::stoul(argv[3])));
  for (int written = 0; written < count; ++written) {
    const std::string text = maker.make();
    const std::string path = dir + "/made_" + std::to_string(written) + ".fll";
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
      std::cerr << "cannot write " << path << "\n";
      return 1;
    }
  }
  return 0;
}
