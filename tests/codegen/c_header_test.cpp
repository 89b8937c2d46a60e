// The C99 header against the C++ header: the same bits for the same scalar type.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "../points.hpp"
#include "../support.hpp"
#include "c_evaluate.h"
#include "segway.hpp"
#include "segway_float.hpp"

namespace {
template <class T>
bool same_bits(T a, T b) {
  if constexpr (sizeof(T) == 8) return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  else return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}
}  // namespace

TEST_CASE("the C header computes the C++ header's bits, double and float", "[codegen][c]") {
  std::size_t points = 0, mismatches = 0;
  const auto visit = [&](const std::vector<double>& x) {
    double c[2];
    c_segway_evaluate(x.data(), c);
    const auto cpp = segway::evaluate(segway::Inputs{x[0], x[1], x[2], x[3], x[4]});
    const float xf[5] = {static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]), static_cast<float>(x[3]),
                         static_cast<float>(x[4])};
    float cf[2];
    c_segway_float_evaluate(xf, cf);
    const auto cppf = segway_float::evaluate(segway_float::Inputs{xf[0], xf[1], xf[2], xf[3], xf[4]});
    const bool ok = same_bits(c[0], cpp.e_right) && same_bits(c[1], cpp.e_left) && same_bits(cf[0], cppf.e_right) &&
                    same_bits(cf[1], cppf.e_left);
    if (!ok && mismatches++ < 5)
      FAIL_CHECK(fmt::format("at ({}): C ({}, {}) / ({}, {}), C++ ({}, {}) / ({}, {})", fmt::join(x, ", "), c[0], c[1], cf[0], cf[1],
                             cpp.e_right, cpp.e_left, cppf.e_right, cppf.e_left));
    ++points;
  };
  test::for_each_probe_point(visit);
  for (const auto& x : test::random_points(20'000)) visit(x);
  for (std::size_t i = 0; i < 5; ++i) {  // a NaN input belongs to no term, in C too
    std::vector<double> x{0.003, -0.01, 0.2, -0.3, 0.05};
    x[i] = std::numeric_limits<double>::quiet_NaN();
    visit(x);
  }
  CHECK(mismatches == 0);
  CHECK(points >= 700'000);
}

TEST_CASE("the C header's structure-of-arrays form equals its scalar evaluation", "[codegen][c]") {
  const auto points = test::random_points(1000, 7);
  std::vector<double> columns[5], right(points.size()), left(points.size());
  for (const auto& x : points)
    for (int i = 0; i < 5; ++i) columns[i].push_back(x[static_cast<std::size_t>(i)]);
  const double* const in[5] = {columns[0].data(), columns[1].data(), columns[2].data(), columns[3].data(), columns[4].data()};
  double* const out[2] = {right.data(), left.data()};
  c_segway_evaluate_soa(in, out, points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    double y[2];
    c_segway_evaluate(points[k].data(), y);
    CHECK(same_bits(right[k], y[0]));
    CHECK(same_bits(left[k], y[1]));
  }
}

TEST_CASE("the fixed-point headers stay within their stated bounds of the double interpreter", "[codegen][c][fixed]") {
  // Q15 carries 2^-15 of each scale: memberships within half a step, the
  // quotient truncated, the output scale 24 V: 0.73 mV a step. The largest
  // differences seen on these points are 1.2 mV and 0.019 µV; the bounds leave room.
  test::Reference interpreter(test::segway_system());
  double worst15 = 0, worst31 = 0;
  std::size_t points = 0;
  const auto visit = [&](const std::vector<double>& x) {
    const auto reference = interpreter(x);
    double q15[2], q31[2];
    c_segway_q15_evaluate(x.data(), q15);
    c_segway_q31_evaluate(x.data(), q31);
    for (int o = 0; o < 2; ++o) {
      worst15 = std::max(worst15, std::abs(q15[o] - reference[static_cast<std::size_t>(o)]));
      worst31 = std::max(worst31, std::abs(q31[o] - reference[static_cast<std::size_t>(o)]));
    }
    ++points;
  };
  test::for_each_probe_point(visit);
  for (const auto& x : test::random_points(20'000)) visit(x);
  fmt::print("fixed point against the interpreter on {} points: Q15 {:.3g} V, Q31 {:.3g} V\n", points, worst15, worst31);
  CHECK(worst15 <= 5e-3);
  CHECK(worst31 <= 1e-6);
  CHECK(worst15 > 0);  // it is fixed point: exactness would mean the test ran on something else
}
