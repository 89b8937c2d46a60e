// Reads Load,Dirt rows and prints them with Laundry's Detergent and Cycle, in
// the format of `fuzzc eval` (rows in order on one stream), using only the
// header fuzzc_generate() made from fuzzylite's Laundry.fll.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "Laundry.hpp"

namespace {
std::string text(double v) {
  char buffer[32];
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream in(argv[1]);
  std::string line;
  std::getline(in, line);
  if (line != "Load,Dirt") return 1;
  std::string out = "Load,Dirt,Detergent,Cycle\n";
  Laundry::State state;  // Laundry reads no previous value: an empty State, passed all the same
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string load, dirt;
    std::getline(row, load, ',');
    std::getline(row, dirt, ',');
    const Laundry::Inputs x{std::stod(load), std::stod(dirt)};
    const Laundry::Outputs y = Laundry::evaluate(x, state);
    out += text(x.Load) + "," + text(x.Dirt) + "," + text(y.Detergent) + "," + text(y.Cycle) + "\n";
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
