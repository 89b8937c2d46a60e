#pragma once
// Membership shapes. Every shape is written as the clamp to [0, 1] of the
// smaller of two ramps, each ramp the affine function (x - anchor) * slope.
// That one form is what the interpreter, the branch-free evaluator and the
// generated headers all compute, so they agree to the bit; a new shape is one
// entry in `shape_specs` (its keyword, arity, ordering rule and ramps).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>

namespace fuzzy {

struct Ramp {
  double anchor = 0.0;  ///< where the ramp crosses 0
  double slope = 0.0;   ///< 1 / (run), negative for a falling edge

  template <class T>
  [[nodiscard]] constexpr T operator()(T x) const noexcept {
    return (x - static_cast<T>(anchor)) * static_cast<T>(slope);
  }
};

/// A shape with one edge repeats it: min(r, r) == r exactly.
using Ramps = std::array<Ramp, 2>;

/// A membership function as MATLAB's FIS format writes it.
struct FisShape {
  std::string_view type;  ///< "trimf", "trapmf"
  std::array<double, 4> parameters;
  std::size_t count;  ///< how many of `parameters` it takes
};

struct ShapeSpec {
  std::string_view keyword;     ///< as written in .fuzzy files
  std::string_view parameters;  ///< breakpoint names, for messages and docs
  std::string_view order;       ///< the ordering the breakpoints must satisfy
  std::size_t arity;
  bool (*ordered)(std::span<const double> p);
  Ramps (*ramps)(std::span<const double> p);
  std::string_view meaning;     ///< one line for `fuzzc --help` and the docs
  /// fuzzylite's term for it: class name and the breakpoints in its order ("Ramp", {1, 0}).
  std::string_view fll_class;
  std::array<std::size_t, 4> fll_order;
  /// The FIS membership function that equals the shape on [low, high], an
  /// interval that holds every breakpoint (FIS tools take inputs only there).
  FisShape (*fis)(std::span<const double> p, double low, double high);
};

namespace detail {
[[nodiscard]] constexpr Ramp rising(double from, double to) { return {from, 1.0 / (to - from)}; }
[[nodiscard]] constexpr Ramp falling(double from, double to) { return {to, -1.0 / (to - from)}; }
/// FIS has no shoulders: a trapezoid whose far edge lies beyond the range,
/// `run` wide (or one ulp if that vanishes), stands in for one.
[[nodiscard]] inline double beyond(double edge, double run) {
  const double far = edge + run;
  return far != edge ? far : std::nextafter(edge, run < 0 ? -INFINITY : INFINITY);
}
}  // namespace detail

inline constexpr std::array shape_specs{
    ShapeSpec{"triangle", "a, b, c", "a < b < c", 3,
              [](std::span<const double> p) { return p[0] < p[1] && p[1] < p[2]; },
              [](std::span<const double> p) { return Ramps{detail::rising(p[0], p[1]), detail::falling(p[1], p[2])}; },
              "0 outside (a, c), 1 at b, linear in between", "Triangle", {0, 1, 2, 0},
              [](std::span<const double> p, double, double) { return FisShape{"trimf", {p[0], p[1], p[2], 0}, 3}; }},
    ShapeSpec{"trapezoid", "a, b, c, d", "a < b <= c < d", 4,
              [](std::span<const double> p) { return p[0] < p[1] && p[1] <= p[2] && p[2] < p[3]; },
              [](std::span<const double> p) { return Ramps{detail::rising(p[0], p[1]), detail::falling(p[2], p[3])}; },
              "0 outside (a, d), 1 on [b, c], linear on the edges", "Trapezoid", {0, 1, 2, 3},
              [](std::span<const double> p, double, double) { return FisShape{"trapmf", {p[0], p[1], p[2], p[3]}, 4}; }},
    ShapeSpec{"shoulder_left", "a, b", "a < b", 2,
              [](std::span<const double> p) { return p[0] < p[1]; },
              [](std::span<const double> p) { return Ramps{detail::falling(p[0], p[1]), detail::falling(p[0], p[1])}; },
              "1 up to a, 0 from b on, linear in between", "Ramp", {1, 0, 0, 0},  // Ramp(start = b, end = a) falls
              [](std::span<const double> p, double low, double) {
                return FisShape{"trapmf", {detail::beyond(low, p[0] - p[1]), low, p[0], p[1]}, 4};
              }},
    ShapeSpec{"shoulder_right", "a, b", "a < b", 2,
              [](std::span<const double> p) { return p[0] < p[1]; },
              [](std::span<const double> p) { return Ramps{detail::rising(p[0], p[1]), detail::rising(p[0], p[1])}; },
              "0 up to a, 1 from b on, linear in between", "Ramp", {0, 1, 0, 0},
              [](std::span<const double> p, double, double high) {
                return FisShape{"trapmf", {p[0], p[1], high, detail::beyond(high, p[1] - p[0])}, 4};
              }},
};

/// min that keeps NaN when `a` is NaN (std::min returns its first argument
/// unless `b < a`); the generated code uses the same argument order.
template <class T>
[[nodiscard]] constexpr T min_keep_first(T a, T b) noexcept { return b < a ? b : a; }

/// μ(x) = clamp(min(r0(x), r1(x)), 0, 1). NaN maps to 0: a NaN input belongs to
/// no term. ±inf saturates like any value far beyond the breakpoints.
template <class T>
[[nodiscard]] constexpr T membership(const Ramps& r, T x) noexcept {
  const T edge = min_keep_first(r[0](x), r[1](x));
  const T capped = min_keep_first(edge, T(1));
  return std::max(T(0), capped);  // (0 < capped) ? capped : 0, so NaN -> 0
}

}  // namespace fuzzy
