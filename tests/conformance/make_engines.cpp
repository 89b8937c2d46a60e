// Writes one made-up FLL engine (engines.hpp's EngineMaker: every term class,
// hedge, norm, activation method and defuzzifier, chained rules, weights,
// disabled parts, lock-range, lock-previous) for the build to compile into a
// header: make_engines FILE INDEX SEED [rare] writes the seed's engine number
// INDEX (0 first); with `rare`, the sweep's draws too (EngineMaker::Draws). One file per run, so that each file is the output of one build
// rule: a rule writing them all, shared by every header's target, ran once per
// target, and a later run rewrote the files under headers already made.

#include <fstream>
#include <iostream>
#include <string>

#include "engines.hpp"

int main(int argc, char** argv) {
  if (argc != 4 && !(argc == 5 && std::string(argv[4]) == "rare")) {
    std::cerr << "usage: make_engines FILE INDEX SEED [rare]\n";
    return 2;
  }
  const std::string path = argv[1];
  const int index = std::stoi(argv[2]);
  conformance::EngineMaker maker(static_cast<unsigned>(std::stoul(argv[3])),
                                 argc == 5 ? conformance::EngineMaker::Draws::rare : conformance::EngineMaker::Draws::usual);
  std::string text;
  for (int k = 0; k <= index; ++k) text = maker.make();
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    std::cerr << "cannot write " << path << "\n";
    return 1;
  }
  return 0;
}
