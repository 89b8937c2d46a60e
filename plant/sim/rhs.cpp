// segway-sim rhs: the state derivative of a model at the rows of a CSV.

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "fuzzy/engine/csv.hpp"
#include "sim.hpp"

namespace segway_sim {
int rhs(const std::vector<std::string_view>& args) {
  const Options o = parse(args, {"--model", "--q", "--bd", "--csv"});
  if (o.csv.empty()) throw Usage("rhs: give the states with --csv IN.csv");
  const Parameters p = thesis_parameters(o.q, o.bd.value_or(bd_anexo_a));
  std::ifstream in(o.csv, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: error: cannot open file", o.csv));
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> columns{"phi1", "phi1_dot", "phi3", "phi3_dot", "alphaD_dot", "alphaE_dot", "eD", "eE", "M1"};
  std::vector<std::vector<double>> rows;
  try {
    rows = fuzzy::csv::numbers(fuzzy::csv::parse(text.str()), columns);
  } catch (const fuzzy::csv::Error& e) {
    throw std::runtime_error(e.line() ? fmt::format("{}:{}: error: {}", o.csv, e.line(), e.what()) : fmt::format("{}: error: {}", o.csv, e.what()));
  }
  const LinearModel linear = linear_model(o.plant.model, p);
  std::string out = "phi1,phi1_dot,phi3,phi3_dot,alphaD_dot,alphaE_dot,eD,eE,M1,d_phi1,d_phi1_dot,d_phi3,d_phi3_dot,d_alphaD_dot,d_alphaE_dot\n";
  for (const auto& row : rows) {
    const Vector6 x = Eigen::Map<const Vector6>(row.data());
    const Vector6 dx = o.plant.model == "nonlinear" ? state_derivative(p, x, row[6], row[7], row[8])
                                              : Vector6(linear.A * x + linear.B * Eigen::Vector2d(row[6], row[7]) + linear.N.col(0) * row[8]);
    for (const double v : row) out += fmt::format("{:.17g},", v);
    for (int i = 0; i < 6; ++i) out += fmt::format("{:.17g}{}", dx[i], i == 5 ? "\n" : ",");
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return exit_ok;
}

}  // namespace segway_sim
