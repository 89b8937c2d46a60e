// A scan for the smallest, largest or mean of maximum over a set that is a number at every
// sample compares each sample with a threshold: O::gt_from(y), the least value that
// fuzzylite's gt calls greater than y (fl(x - y) >= tolerance). The header tests check whole
// scans against the interpreter; this one checks the threshold against its definition where
// the roundings of y + tolerance and x - y meet: next to powers of two, where the sum lands on
// one, at the ends of the range and on random numbers. Laundry's header (double and float;
// in the wide tests' binary, compiled with -mavx2) carries the function.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include FUZZC_THRESHOLD_HEADER
#ifdef FUZZC_THRESHOLD_FLOAT_HEADER
#include FUZZC_THRESHOLD_FLOAT_HEADER
#endif

namespace {

/// Numbers >= -0.0 where the threshold's three candidates are at their closest calls.
template <class F>
std::vector<F> probes(F tolerance) {
  using Bits = std::conditional_t<sizeof(F) == 8, std::uint64_t, std::uint32_t>;
  const F inf = std::numeric_limits<F>::infinity();
  std::vector<F> ys{F(0), F(-0.0), std::numeric_limits<F>::denorm_min(), std::numeric_limits<F>::min(), tolerance,
                    F(0.5), F(1), F(1) - tolerance, F(2), std::numeric_limits<F>::max() / 2, std::numeric_limits<F>::max()};
  const auto around = [&](F centre) {
    F below = centre, above = centre;
    for (int k = 0; k < 4; ++k) {
      below = std::nextafter(below, -inf);
      above = std::nextafter(above, inf);
      if (below >= F(0)) ys.push_back(below);
      ys.push_back(above);
    }
    ys.push_back(centre);
  };
  around(tolerance);
  for (int e = -40; e <= 40; ++e) {
    const F power = std::ldexp(F(1), e);
    around(power);
    if (power > tolerance) around(power - tolerance);  // y + tolerance at a power of two
  }
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 200000; ++k) ys.push_back(static_cast<F>(unit(rng)));
  const Bits largest = std::bit_cast<Bits>(std::numeric_limits<F>::max());
  for (int k = 0; k < 50000; ++k) ys.push_back(std::bit_cast<F>(static_cast<Bits>(rng() % (largest + 1))));
  return ys;
}

/// Every probe in every lane of Ops's vectors: the threshold holds gt, the number below it not.
template <class Ops, class F>
void check_thresholds(F tolerance) {
  using V = typename Ops::value;
  constexpr std::size_t lanes = sizeof(V) / sizeof(F);
  const auto gt = [&](F x, F y) { return F(x - y) >= tolerance; };
  const std::vector<F> ys = probes(tolerance);
  std::size_t wrong = 0;
  for (std::size_t at = 0; at + lanes <= ys.size(); at += lanes) {
    const V thresholds = Ops::gt_from(Ops::load(ys.data() + at));
    for (std::size_t k = 0; k < lanes; ++k) {
      const F y = ys[at + k], x = thresholds[k];
      if (!gt(x, y) || gt(std::nextafter(x, -std::numeric_limits<F>::infinity()), y)) {
        if (++wrong <= 5) UNSCOPED_INFO("y = " << y << ": threshold " << x);
      }
    }
  }
  CHECK(wrong == 0);
}

}  // namespace

TEST_CASE("a scan's threshold is the least value fuzzylite's gt calls greater than the sample", "[conformance][header]") {
  namespace detail = FUZZC_THRESHOLD_NAMESPACE::detail;
  SECTION("in double, one evaluation's lanes") { check_thresholds<detail::vector_ops<detail::lane>>(detail::tolerance); }
  SECTION("in double, the batch's lanes") { check_thresholds<detail::vector_ops<detail::wide>>(detail::tolerance); }
#ifdef FUZZC_THRESHOLD_FLOAT_HEADER
  namespace single = FUZZC_THRESHOLD_FLOAT_NAMESPACE::detail;
  SECTION("in float, one evaluation's lanes") { check_thresholds<single::vector_ops<single::lane>>(single::tolerance); }
  SECTION("in float, the batch's lanes") { check_thresholds<single::vector_ops<single::wide>>(single::tolerance); }
#endif
}
