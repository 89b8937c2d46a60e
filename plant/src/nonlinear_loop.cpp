#include "fuzzy/plant/nonlinear_loop.hpp"

#include <algorithm>

namespace fuzzy::plant {

Drive drive(const Parameters& p, const Vector6& x, const std::array<double, 2>& demanded, const Conditions& c) {
  Drive d;
  for (int w = 0; w < 2; ++w) d.e[static_cast<std::size_t>(w)] = std::clamp(demanded[static_cast<std::size_t>(w)], -c.voltage_limit, c.voltage_limit);
  d.i = motor_currents(p, x, d.e[0], d.e[1]);
  for (double& i : d.i) i = std::clamp(i, -c.current_limit, c.current_limit);
  return d;
}

void advance(const Parameters& p, PlantState& s, const std::array<double, 2>& demanded, double M1, const Conditions& c) {
  using Vector8 = Eigen::Matrix<double, 8, 1>;
  const auto f = [&](const Vector8& z) {
    const Vector6 x = z.head<6>();
    const Drive d = drive(p, x, demanded, c);
    Vector8 dz;
    dz << state_derivative_with_currents(p, x, d.i[0], d.i[1], M1), x[4] - x[3], x[5] - x[3];
    return dz;
  };
  Vector8 z;
  z << s.x, s.encoder[0], s.encoder[1];
  const double dt = sample_time / c.substeps;
  for (int step = 0; step < c.substeps; ++step) {
    const Vector8 k1 = f(z), k2 = f(z + dt / 2 * k1), k3 = f(z + dt / 2 * k2), k4 = f(z + dt * k3);
    z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  s.x = z.head<6>();
  s.encoder = {z[6], z[7]};
}

}  // namespace fuzzy::plant
