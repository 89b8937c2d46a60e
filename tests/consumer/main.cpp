// Reads phi3,phi3_dot,vel_right,vel_left,curv rows and prints them with the two
// voltages, in the format of `fuzzc eval`, using only the generated header.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "segway.hpp"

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
  if (line != "phi3,phi3_dot,vel_right,vel_left,curv") return 1;
  std::string out = "phi3,phi3_dot,vel_right,vel_left,curv,e_right,e_left\n";
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double x[5];
    std::string cell;
    for (double& v : x) {
      std::getline(row, cell, ',');
      v = std::stod(cell);
    }
    const segway::Outputs y = segway::evaluate(segway::Inputs{x[0], x[1], x[2], x[3], x[4]});
    for (const double v : x) out += text(v) + ",";
    out += text(y.e_right) + "," + text(y.e_left) + "\n";
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
