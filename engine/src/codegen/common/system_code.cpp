#include "common/system_code.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace fuzzy::system_code {
namespace {

// The helpers take x (a value of the arithmetic O: one lane or a vector of
// states) and the term's numbers as scalars; branches on those numbers are on
// constants and fold away once inlined. O::lt and the like are fuzzylite's
// comparisons through the tolerance; c_lt and the like the same on scalars.
constexpr Width trapezoid_widths[] = {{0, 1, true}, {2, 3, false}};
constexpr Width triangle_widths[] = {{0, 1, true}, {1, 2, false}};

constexpr double infinity = std::numeric_limits<double>::infinity();
using Support = std::optional<std::pair<double, double>>;
/// The helpers below are above +0 only on a rise (x > a), a fall (x < c, or d), or where x is
/// within the margin of a peak or a plateau, b to c: inside (a, d) where the peak is more than
/// the margin from each finite foot. (An infinite foot's side is h: the support reaches it,
/// and no further than any other support that reaches it.)
Support trapezoid_support(std::span<const double> n, double h, double margin) {
  const double a = n[0], b = n[1], c = n[2], d = n[3];
  const bool rise = a == -infinity || b - a > margin, fall = d == infinity || d - c > margin;
  if (!(h >= 0.0 && h < infinity && a <= b && b <= c && c <= d && rise && fall)) return std::nullopt;
  return std::pair{a, d};
}
Support triangle_support(std::span<const double> n, double h, double margin) {
  return trapezoid_support(std::array{n[0], n[1], n[1], n[2]}, h, margin);
}
constexpr std::array terms{
    TermCode{"Bell", R"(template <class O, class T>
FUZZC_INLINE T bell(T x, scalar center, scalar width, scalar slope, scalar h) noexcept {
  const T r = h * (1.0 / (1.0 + O::pow(O::fabs((x - center) / width), O::splat(2.0 * slope))));
  return O::pick(O::isnan(x), O::splat(nan), r);
})", "pow fabs"},
    TermCode{"Binary", R"(template <class O, class T>
FUZZC_INLINE T binary(T x, scalar start, scalar direction, scalar h) noexcept {
  typename O::mask one = O::never();
  if (direction > start) one = O::either(one, O::ge(x, O::splat(start)));
  if (direction < start) one = O::either(one, O::le(x, O::splat(start)));
  return O::pick(O::isnan(x), O::splat(nan), O::pick(one, O::splat(h * 1.0), O::splat(h * 0.0)));
})", ""},
    TermCode{"Concave", R"(template <class O, class T>
FUZZC_INLINE T concave(T x, scalar i, scalar e, scalar h) noexcept {
  T r = O::splat(h * 1.0);
  if (c_le(i, e)) r = O::pick(O::lt(x, O::splat(e)), h * (e - i) / (2.0 * e - i - x), r);
  else r = O::pick(O::gt(x, O::splat(e)), h * (i - e) / (i - 2.0 * e + x), r);
  return O::pick(O::isnan(x), O::splat(nan), r);
})", ""},
    TermCode{"Constant", "", ""},
    TermCode{"Cosine", R"(template <class O, class T>
FUZZC_INLINE T cosine(T x, scalar center, scalar width, scalar h) noexcept {
  const T r = h * (0.5 * (1.0 + O::cos(2.0 / width * pi * (x - center))));
  const auto outside = O::either(O::lt(x, O::splat(center - 0.5 * width)), O::gt(x, O::splat(center + 0.5 * width)));
  return O::pick(O::isnan(x), O::splat(nan), O::pick(outside, O::splat(h * 0.0), r));
})", "cos"},
    TermCode{"Discrete", R"(/// The pairs are in ascending x (the generator checks): then std::lower_bound
/// and upper_bound, as fuzzylite searches, are counts of the xs below x. The
/// arrays hold one copy more of the first and of the last pair, so that every
/// count from 0 to N reads within them without a clamp.
template <class O, std::size_t N, class T>
FUZZC_INLINE T discrete(T x, const scalar (&xs)[N + 2], const scalar (&ys)[N + 2], scalar h) noexcept {
  // Counts, plus 1 (indices into the padded arrays), as integers: a true mask lane is -1.
  typename O::mask lower = O::never() + 1, upper = O::never() + 1;
#pragma GCC unroll 256  // straight-line: the counts need no loop
  for (std::size_t i = 1; i <= N; ++i) {
    lower -= O::splat(xs[i]) < x;
    upper -= O::negate(x < O::splat(xs[i]));
  }
  const T at_lower = h * O::gather(ys, lower);
  const typename O::mask below = lower - 1;
  const T x0 = O::gather(xs, below), x1 = O::gather(xs, upper), y0 = O::gather(ys, below), y1 = O::gather(ys, upper);
  T r = h * ((y1 - y0) / (x1 - x0) * (x - x0) + y0);
  r = O::pick(O::eq(x, O::gather(xs, lower)), at_lower, r);
  r = O::pick(O::ge(x, O::splat(xs[N])), O::splat(h * ys[N]), r);
  r = O::pick(O::le(x, O::splat(xs[1])), O::splat(h * ys[1]), r);
  return O::pick(O::isnan(x), O::splat(nan), r);
})", ""},
    TermCode{"Function", "", ""},
    TermCode{"Gaussian", R"(template <class O, class T>
FUZZC_INLINE T gaussian(T x, scalar mean, scalar sd, scalar h) noexcept {
  const T r = h * O::exp((-(x - mean) * (x - mean)) / (2.0 * sd * sd));
  return O::pick(O::isnan(x), O::splat(nan), r);
})", "exp"},
    TermCode{"GaussianProduct", R"(template <class O, class T>
FUZZC_INLINE T gaussianproduct(T x, scalar mean_a, scalar sd_a, scalar mean_b, scalar sd_b, scalar h) noexcept {
  const T a = O::pick(O::lt(x, O::splat(mean_a)), O::exp((-(x - mean_a) * (x - mean_a)) / (2.0 * sd_a * sd_a)), O::splat(1.0));
  const T b = O::pick(O::gt(x, O::splat(mean_b)), O::exp((-(x - mean_b) * (x - mean_b)) / (2.0 * sd_b * sd_b)), O::splat(1.0));
  return O::pick(O::isnan(x), O::splat(nan), h * a * b);
})", "exp"},
    TermCode{"Linear", "", ""},
    TermCode{"PiShape", R"(template <class O, class T>
FUZZC_INLINE T pishape(T x, scalar bottom_left, scalar top_left, scalar top_right, scalar bottom_right, scalar h) noexcept {
  const T r = h * s_curve<O>(x, bottom_left, top_left) * z_curve<O>(x, top_right, bottom_right);
  return O::pick(O::isnan(x), O::splat(nan), r);
})", ""},
    TermCode{"Ramp", R"(template <class O, class T>
FUZZC_INLINE T ramp(T x, scalar start, scalar end, scalar h) noexcept {
  T r = O::splat(h * 0.0);
  if (c_lt(start, end))
    r = O::pick(O::le(x, O::splat(start)), O::splat(h * 0.0), O::pick(O::ge(x, O::splat(end)), O::splat(h * 1.0), h * (x - start) / (end - start)));
  else if (!c_eq(start, end))
    r = O::pick(O::ge(x, O::splat(start)), O::splat(h * 0.0), O::pick(O::le(x, O::splat(end)), O::splat(h * 1.0), h * (start - x) / (start - end)));
  return O::pick(O::isnan(x), O::splat(nan), r);
})", ""},
    TermCode{"Rectangle", R"(template <class O, class T>
FUZZC_INLINE T rectangle(T x, scalar start, scalar end, scalar h) noexcept {
  const auto in = O::both(O::ge(x, O::splat(start)), O::le(x, O::splat(end)));
  return O::pick(O::isnan(x), O::splat(nan), O::pick(in, O::splat(h * 1.0), O::splat(h * 0.0)));
})", ""},
    TermCode{"SShape", R"(template <class O, class T>
FUZZC_INLINE T sshape(T x, scalar start, scalar end, scalar h) noexcept {
  return O::pick(O::isnan(x), O::splat(nan), h * s_curve<O>(x, start, end));
})", ""},
    TermCode{"Sigmoid", R"(template <class O, class T>
FUZZC_INLINE T sigmoid(T x, scalar inflection, scalar slope, scalar h) noexcept {
  const T r = h * 1.0 / (1.0 + O::exp(-slope * (x - inflection)));
  return O::pick(O::isnan(x), O::splat(nan), r);
})", "exp"},
    TermCode{"SigmoidDifference", R"(template <class O, class T>
FUZZC_INLINE T sigmoiddifference(T x, scalar left, scalar rising, scalar falling, scalar right, scalar h) noexcept {
  const T a = 1.0 / (1.0 + O::exp(-rising * (x - left)));
  const T b = 1.0 / (1.0 + O::exp(-falling * (x - right)));
  return O::pick(O::isnan(x), O::splat(nan), h * O::fabs(a - b));
})", "exp fabs"},
    TermCode{"SigmoidProduct", R"(template <class O, class T>
FUZZC_INLINE T sigmoidproduct(T x, scalar left, scalar rising, scalar falling, scalar right, scalar h) noexcept {
  const T a = 1.0 + O::exp(-rising * (x - left));
  const T b = 1.0 + O::exp(-falling * (x - right));
  return O::pick(O::isnan(x), O::splat(nan), h * 1.0 / (a * b));
})", "exp"},
    TermCode{"Spike", R"(template <class O, class T>
FUZZC_INLINE T spike(T x, scalar center, scalar width, scalar h) noexcept {
  return O::pick(O::isnan(x), O::splat(nan), h * O::exp(-O::fabs(10.0 / width * (x - center))));
})", "exp fabs"},
    TermCode{"Trapezoid", R"(template <class O, divisor D, class T, class P>
FUZZC_INLINE T trapezoid(T x, P a, P b, P c, P d, P h, const near<P>& at_a, const near<P>& at_b, const near<P>& at_c,
                         const near<P>& at_d) noexcept {
  // fuzzylite divides on the side x is on: one division of the picked side's numbers, the
  // rise min(1, (x - a) / (b - a)) under the height, the fall h * (d - x) / (d - c). P is
  // scalar, or a vector of two terms' numbers (then each ?: on them picks lane by lane).
  const auto rising = x <= O::splat(at_b.below);  // lt(x, b)
  const T rise_numerator = a == -inf ? O::splat(1.0) : x - a;
  const T fall_numerator = d == inf ? O::splat(h * 1.0) : h * (d - x);
  const T ratio = over_width<O, D>(O::pick(rising, rise_numerator, fall_numerator), rising, a == -inf ? O::splat(1.0) : O::splat(b - a),
                                   d == inf ? O::splat(1.0) : O::splat(d - c));
  const T rise = a == -inf ? O::splat(h * 1.0) : h * O::min_skip_nan(O::splat(1.0), ratio);
  T r = d == inf ? O::splat(h * 1.0) : O::splat(h * 0.0);
  r = O::pick(x <= O::splat(at_d.below), ratio, r);  // lt(x, d)
  r = O::pick(x <= O::splat(at_c.high), O::splat(h * 1.0), r);  // le(x, c), x a number (NaN is picked last)
  r = O::pick(rising, rise, r);
  r = O::pick(O::either(x <= O::splat(at_a.below), x >= O::splat(at_d.above)), O::splat(h * 0.0), r);  // lt(x, a) or gt(x, d)
  return O::pick(O::isnan(x), O::splat(nan), r);
})", "", true, true, trapezoid_widths, trapezoid_support},
    TermCode{"Triangle", R"(template <class O, divisor D, class T, class P>
FUZZC_INLINE T triangle(T x, P a, P b, P c, P h, const near<P>& at_a, const near<P>& at_b, const near<P>& at_c) noexcept {
  // fuzzylite divides on the side x is on: one division of the picked side's numbers (an
  // infinite foot's side is h * 1.0 / 1.0, exact). P as for the trapezoid.
  const auto rising = x <= O::splat(at_b.below);  // lt(x, b)
  const T rise_numerator = a == -inf ? O::splat(h * 1.0) : h * (x - a);
  const T fall_numerator = c == inf ? O::splat(h * 1.0) : h * (c - x);
  T r = over_width<O, D>(O::pick(rising, rise_numerator, fall_numerator), rising, a == -inf ? O::splat(1.0) : O::splat(b - a),
                         c == inf ? O::splat(1.0) : O::splat(c - b));
  r = O::pick(O::both(x >= O::splat(at_b.low), x <= O::splat(at_b.high)), O::splat(h * 1.0), r);  // eq(x, b)
  r = O::pick(O::either(x <= O::splat(at_a.below), x >= O::splat(at_c.above)), O::splat(h * 0.0), r);  // lt(x, a) or gt(x, c)
  return O::pick(O::isnan(x), O::splat(nan), r);
})", "", true, true, triangle_widths, triangle_support},
    TermCode{"ZShape", R"(template <class O, class T>
FUZZC_INLINE T zshape(T x, scalar start, scalar end, scalar h) noexcept {
  return O::pick(O::isnan(x), O::splat(nan), h * z_curve<O>(x, start, end));
})", ""},
};

constexpr std::array inverses{
    TermCode{"Concave", R"(template <class O, class T>
FUZZC_INLINE T concave_tsukamoto(T w, scalar i, scalar e, scalar h, scalar, scalar) noexcept {
  return (i - e) / concave<O>(w, i, e, h) + 2 * e - i;
})", ""},
    TermCode{"Ramp", R"(template <class O, class T>
FUZZC_INLINE T ramp_tsukamoto(T w, scalar start, scalar end, scalar, scalar, scalar) noexcept {
  return (end - start) / (1.0 - 0.0) * (w - 0.0) + start;
})", ""},
    TermCode{"SShape", R"(template <class O, class T>
FUZZC_INLINE T sshape_tsukamoto(T w, scalar start, scalar end, scalar h, scalar, scalar) noexcept {
  const scalar difference = end - start;
  const T a = start + O::sqrt(0.5 * w * difference * difference);
  const T b = end + O::sqrt(-0.5 * (w - 1.0) * difference * difference);
  // b is end plus a square root: end or above, or NaN. Where fuzzylite's comparisons call every
  // such x above the middle (end - middle >= tolerance), the curve is 1 there: sshape(b) is h.
  const T at_b = !c_le(end, 0.5 * (start + end)) ? O::pick(O::isnan(b), O::splat(nan), O::splat(h * 1.0)) : sshape<O>(b, start, end, h);
  return O::pick(O::fabs(w - sshape<O>(a, start, end, h)) < O::fabs(w - at_b), a, b);
})", "sqrt fabs"},
    TermCode{"Sigmoid", R"(template <class O, class T>
FUZZC_INLINE T sigmoid_tsukamoto(T w, scalar inflection, scalar slope, scalar, scalar low, scalar high) noexcept {
  const T r = inflection + (O::log(1.0 / w - 1.0) / -slope);
  const bool rising = c_ge(slope, 0.0);
  return O::pick(O::eq(w, O::splat(1.0)), O::splat(rising ? high : low), O::pick(O::eq(w, O::splat(0.0)), O::splat(rising ? low : high), r));
})", "log"},
    TermCode{"ZShape", R"(template <class O, class T>
FUZZC_INLINE T zshape_tsukamoto(T w, scalar start, scalar end, scalar h, scalar, scalar) noexcept {
  const scalar difference = end - start;
  const T a = start + O::sqrt(-0.5 * (w - 1.0) * difference * difference);
  const T b = end + O::sqrt(0.5 * w * difference * difference);
  // As for the SShape: past the middle by the tolerance, the curve is 0 from end on.
  const T at_b = !c_le(end, 0.5 * (start + end)) ? O::pick(O::isnan(b), O::splat(nan), O::splat(h * 0.0)) : zshape<O>(b, start, end, h);
  return O::pick(O::fabs(w - zshape<O>(a, start, end, h)) < O::fabs(w - at_b), a, b);
})", "sqrt fabs"},
};

constexpr std::array hedges{
    ExpressionCode{"any", "O::splat(1.0)", ""},
    ExpressionCode{"extremely", "O::pick(O::le({a}, O::splat(0.5)), 2.0 * {a} * {a}, (1.0 - 2.0 * (1.0 - {a}) * (1.0 - {a})))", ""},
    ExpressionCode{"not", "1.0 - {a}", ""},
    ExpressionCode{"power", "O::pow({a}, O::splat({e}))", "pow"},
    ExpressionCode{"seldom", "O::pick(O::le({a}, O::splat(0.5)), O::sqrt(0.5 * {a}), (1.0 - O::sqrt(0.5 * (1.0 - {a}))))", "sqrt"},
    ExpressionCode{"somewhat", "O::sqrt({a})", "sqrt"},
    ExpressionCode{"very", "{a} * {a}", ""},
};

constexpr std::array tnorms{
    ExpressionCode{"AlgebraicProduct", "{a} * {b}", ""},
    ExpressionCode{"BoundedDifference", "O::max_skip_nan(O::splat(0.0), {a} + {b} - 1.0)", ""},
    ExpressionCode{"DrasticProduct", "O::pick(O::eq(O::max_skip_nan({a}, {b}), O::splat(1.0)), O::min_skip_nan({a}, {b}), O::splat(0.0))", ""},
    ExpressionCode{"EinsteinProduct", "({a} * {b}) / (2.0 - ({a} + {b} - {a} * {b}))", ""},
    ExpressionCode{"HamacherProduct", "O::pick(O::eq({a} + {b}, O::splat(0.0)), O::splat(0.0), ({a} * {b}) / ({a} + {b} - {a} * {b}))", ""},
    ExpressionCode{"Minimum", "O::min_skip_nan({a}, {b})", ""},
    ExpressionCode{"NilpotentMinimum", "O::pick(O::gt({a} + {b}, O::splat(1.0)), O::min_skip_nan({a}, {b}), O::splat(0.0))", ""},
};

constexpr std::array snorms{
    ExpressionCode{"AlgebraicSum", "{a} + {b} - ({a} * {b})", ""},
    ExpressionCode{"BoundedSum", "O::min_skip_nan(O::splat(1.0), {a} + {b})", ""},
    ExpressionCode{"DrasticSum", "O::pick(O::eq(O::min_skip_nan({a}, {b}), O::splat(0.0)), O::max_skip_nan({a}, {b}), O::splat(1.0))", ""},
    // From +0 both are (0 + b) / 1 for finite b (0 * b is a zero, 0 + b never -0) and NaN for
    // infinite or NaN b (0 * b is NaN): (0 + b) + 0 * b, without the division.
    ExpressionCode{"EinsteinSum", "({a} + {b}) / (1.0 + {a} * {b})", "", "(0.0 + {b}) + 0.0 * {b}"},
    ExpressionCode{"HamacherSum", "O::pick(O::eq({a} * {b}, O::splat(1.0)), O::splat(1.0), ({a} + {b} - 2.0 * {a} * {b}) / (1.0 - {a} * {b}))", "",
                   "(0.0 + {b}) + 0.0 * {b}"},
    ExpressionCode{"Maximum", "O::max_skip_nan({a}, {b})", ""},
    ExpressionCode{"NilpotentMaximum", "O::pick(O::lt({a} + {b}, O::splat(1.0)), O::max_skip_nan({a}, {b}), O::splat(1.0))", ""},
    ExpressionCode{"NormalizedSum", "({a} + {b}) / O::max_skip_nan(O::splat(1.0), {a} + {b})", ""},
    ExpressionCode{"UnboundedSum", "{a} + {b}", ""},
};

constexpr std::array comparisons{
    ExpressionCode{"<", "O::lt({a}, {b})", ""},  ExpressionCode{"<=", "O::le({a}, {b})", ""},
    ExpressionCode{"==", "O::eq({a}, {b})", ""}, ExpressionCode{"!=", "O::negate(O::eq({a}, {b}))", ""},
    ExpressionCode{">=", "O::ge({a}, {b})", ""}, ExpressionCode{">", "O::gt({a}, {b})", ""},
};

constexpr std::array formulas{
    ExpressionCode{"!", "O::pick(O::eq({a}, O::splat(1.0)), O::splat(0.0), O::splat(1.0))", ""},
    ExpressionCode{"~", "(-{a})", ""},
    ExpressionCode{"^", "O::pow({a}, {b})", "pow"},
    ExpressionCode{"*", "({a} * {b})", ""},
    ExpressionCode{"/", "({a} / {b})", ""},
    ExpressionCode{"%", "O::fmod({a}, {b})", "fmod"},
    ExpressionCode{"+", "({a} + {b})", ""},
    ExpressionCode{"-", "({a} - {b})", ""},
    ExpressionCode{"and", "O::pick(O::both(O::eq({a}, O::splat(1.0)), O::eq({b}, O::splat(1.0))), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"or", "O::pick(O::either(O::eq({a}, O::splat(1.0)), O::eq({b}, O::splat(1.0))), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"gt", "O::pick(O::gt({a}, {b}), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"ge", "O::pick(O::ge({a}, {b}), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"eq", "O::pick(O::eq({a}, {b}), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"neq", "O::pick(O::eq({a}, {b}), O::splat(0.0), O::splat(1.0))", ""},
    ExpressionCode{"le", "O::pick(O::le({a}, {b}), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"lt", "O::pick(O::lt({a}, {b}), O::splat(1.0), O::splat(0.0))", ""},
    ExpressionCode{"min", "O::min_skip_nan({a}, {b})", ""},
    ExpressionCode{"max", "O::max_skip_nan({a}, {b})", ""},
    ExpressionCode{"acos", "O::acos({a})", "acos"},
    ExpressionCode{"asin", "O::asin({a})", "asin"},
    ExpressionCode{"atan", "O::atan({a})", "atan"},
    ExpressionCode{"ceil", "O::ceil({a})", "ceil"},
    ExpressionCode{"cos", "O::cos({a})", "cos"},
    ExpressionCode{"cosh", "O::cosh({a})", "cosh"},
    ExpressionCode{"exp", "O::exp({a})", "exp"},
    ExpressionCode{"abs", "O::fabs({a})", "fabs"},
    ExpressionCode{"fabs", "O::fabs({a})", "fabs"},
    ExpressionCode{"floor", "O::floor({a})", "floor"},
    ExpressionCode{"log", "O::log({a})", "log"},
    ExpressionCode{"log10", "O::log10({a})", "log10"},
    ExpressionCode{"round", "O::pick({a} > O::splat(0.0), O::floor({a} + 0.5), O::ceil({a} - 0.5))", "floor ceil"},
    ExpressionCode{"sin", "O::sin({a})", "sin"},
    ExpressionCode{"sinh", "O::sinh({a})", "sinh"},
    ExpressionCode{"sqrt", "O::sqrt({a})", "sqrt"},
    ExpressionCode{"tan", "O::tan({a})", "tan"},
    ExpressionCode{"tanh", "O::tanh({a})", "tanh"},
    ExpressionCode{"log1p", "O::log1p({a})", "log1p"},
    ExpressionCode{"acosh", "O::acosh({a})", "acosh"},
    ExpressionCode{"asinh", "O::asinh({a})", "asinh"},
    ExpressionCode{"atanh", "O::atanh({a})", "atanh"},
    ExpressionCode{"pow", "O::pow({a}, {b})", "pow"},
    ExpressionCode{"atan2", "O::atan2({a}, {b})", "atan2"},
    ExpressionCode{"fmod", "O::fmod({a}, {b})", "fmod"},
};

constexpr std::array libm{
    LibmCode{"acos", "std::acos(v)", 1},   LibmCode{"acosh", "std::acosh(v)", 1}, LibmCode{"asin", "std::asin(v)", 1},
    LibmCode{"asinh", "std::asinh(v)", 1}, LibmCode{"atan", "std::atan(v)", 1},   LibmCode{"atan2", "std::atan2(v, w)", 2},
    LibmCode{"atanh", "std::atanh(v)", 1}, LibmCode{"ceil", "std::ceil(v)", 1},   LibmCode{"cos", "std::cos(v)", 1},
    LibmCode{"cosh", "std::cosh(v)", 1},   LibmCode{"exp", "std::exp(v)", 1},     LibmCode{"fabs", "std::fabs(v)", 1},
    LibmCode{"floor", "std::floor(v)", 1}, LibmCode{"fmod", "std::fmod(v, w)", 2}, LibmCode{"log", "std::log(v)", 1},
    LibmCode{"log10", "std::log10(v)", 1}, LibmCode{"log1p", "std::log1p(v)", 1}, LibmCode{"pow", "std::pow(v, w)", 2},
    LibmCode{"sin", "std::sin(v)", 1},     LibmCode{"sinh", "std::sinh(v)", 1},   LibmCode{"sqrt", "std::sqrt(v)", 1},
    LibmCode{"tan", "std::tan(v)", 1},     LibmCode{"tanh", "std::tanh(v)", 1},
};

template <class List>
auto find(const List& list, std::string_view keyword) -> std::optional<typename List::value_type> {
  for (const auto& entry : list)
    if (entry.keyword == keyword) return entry;
  return std::nullopt;
}

}  // namespace

std::optional<TermCode> term_code(std::string_view keyword) { return find(terms, keyword); }
std::optional<TermCode> tsukamoto_code(std::string_view keyword) { return find(inverses, keyword); }
std::optional<ExpressionCode> hedge_code(std::string_view keyword) { return find(hedges, keyword); }
std::optional<ExpressionCode> tnorm_code(std::string_view keyword) { return find(tnorms, keyword); }
std::optional<ExpressionCode> snorm_code(std::string_view keyword) { return find(snorms, keyword); }
std::optional<ExpressionCode> comparison_code(std::string_view keyword) { return find(comparisons, keyword); }
std::optional<ExpressionCode> formula_code(std::string_view keyword) { return find(formulas, keyword); }
std::optional<LibmCode> libm_code(std::string_view name) {
  for (const auto& entry : libm)
    if (entry.name == name) return entry;
  return std::nullopt;
}

const std::string_view rule_lanes_code = R"(/// Rules side by side take vectors of at most 32 bytes: with AVX-512's 64 its masks cost more
/// than the wider vectors save (one evaluation of fuzzylite's takagi-sugeno examples, GCC 12).
typedef scalar rule_vector __attribute__((vector_size(FUZZC_BATCH_BYTES < 32 ? FUZZC_BATCH_BYTES : 32)));
/// What a group of rules in lanes gives an output's weighted average, in the first lane of T:
/// Σ w·z and Σ w over the rules that fired.
template <class T>
struct rule_sums {
  T moment, weight;
};
/// f(i) for the first rule i of each vector of rules: the calls written out (no loop).
template <class W, class F, std::size_t... V>
FUZZC_INLINE void each_vector(F& f, std::index_sequence<V...>) noexcept {
  (f(V * W::width), ...);
}
/// The sum of a vector's lanes, halves added to halves: where all of them but two are +0, the
/// sum in any order. (No lane is -0.0, being a sum from +0.0: nor is the sum, as fuzzylite's.)
typedef scalar lanes_2 __attribute__((vector_size(2 * sizeof(scalar))));
typedef scalar lanes_4 __attribute__((vector_size(4 * sizeof(scalar))));
typedef scalar lanes_8 __attribute__((vector_size(8 * sizeof(scalar))));
typedef scalar lanes_16 __attribute__((vector_size(16 * sizeof(scalar))));
template <class Half, class V>
FUZZC_INLINE Half halves_added(const V& v) noexcept {
  Half low, high;
  __builtin_memcpy(&low, &v, sizeof low);
  __builtin_memcpy(&high, reinterpret_cast<const char*>(&v) + sizeof low, sizeof high);
  return low + high;
}
template <class V>  // by reference: no vector wider than the target's passes by value
FUZZC_INLINE scalar sum_lanes(const V& v) noexcept {
  if constexpr (sizeof(V) == sizeof(lanes_2)) return v[0] + v[1];
  else if constexpr (sizeof(V) == sizeof(lanes_4)) return sum_lanes(halves_added<lanes_2>(v));
  else if constexpr (sizeof(V) == sizeof(lanes_8)) return sum_lanes(halves_added<lanes_4>(v));
  else return sum_lanes(halves_added<lanes_8>(v));
})";

const std::string_view ranking_code = R"(/// fuzzylite's Highest (Greatest) and Lowest: the rules that fire (degree > 0 by the
/// tolerance) pushed in rule order onto libstdc++'s std::priority_queue and popped, step by
/// step as its push_heap and pop_heap go, but without a jump: every step of a sift is a
/// select, and a sift takes as many steps as the heap can be deep. Equal degrees come out
/// in the order that heap gives them, as in fuzzylite.
template <bool Greatest, std::size_t N>
struct ranking {
  static constexpr int depth(int i) noexcept { return i > 0 ? 1 + depth((i - 1) / 2) : 0; }  // the steps from index i up
  scalar key[N]{};    // each rule's degree
  int heap[N + 1]{};  // rule numbers (always some rule's: stale entries are read and not used)
  int place[N]{};
  int size = 0;

  // c ? a : b as and/or, the mask hidden from the optimiser (clang makes a select it sees
  // into a jump over a load).
  static FUZZC_INLINE int choose(bool c, int a, int b) noexcept {
    int m = -static_cast<int>(c);
    __asm__("" : "+r"(m));
    return (a & m) | (b & ~m);
  }
  // The queue's comparison: rule a below a rule of degree d.
  FUZZC_INLINE bool below(int a, scalar d) const noexcept { return Greatest ? key[a] < d : key[a] > d; }
  // __push_heap: the hole rises while its parent is below the value; where it stops.
  template <int Steps>
  FUZZC_INLINE int rise(int hole, bool going, int value) noexcept {
    if constexpr (Steps == 0) {
      return hole;
    } else {
      const int parent = (hole - 1) / 2;
      going = (going & (hole > 0) & below(heap[parent], key[value])) != 0;
      heap[hole] = choose(going, heap[parent], heap[hole]);
      return rise<Steps - 1>(choose(going, parent, hole), going, value);
    }
  }
  // __adjust_heap's loop: the hole goes down to the child that is not below the other.
  template <int Steps>
  FUZZC_INLINE void sink(int& hole, int& second, bool going, int len) noexcept {
    if constexpr (Steps > 0) {
      const bool step = (going & (second < (len - 1) / 2)) != 0;
      const int right = choose(step, 2 * (second + 1), 1);
      const int child = right - static_cast<int>(step & below(heap[right], key[heap[right - 1]]));
      heap[hole] = choose(step, heap[child], heap[hole]);
      hole = choose(step, child, hole);
      second = choose(step, child, second);
      sink<Steps - 1>(hole, second, going, len);
    }
  }
  template <int Rule>
  FUZZC_INLINE void push() noexcept {
    const bool fires = key[Rule] >= tolerance;  // Op::isGt(degree, 0.0)
    heap[rise<depth(Rule)>(size, fires, Rule)] = Rule;  // one that does not fire: past the heap
    size += static_cast<int>(fires);
  }
  // top() is placed; pop_heap (more than one left) takes the last and sifts it from the top.
  template <int Place>
  FUZZC_INLINE void pop() noexcept {
    const bool live = size > 0;
    place[heap[0]] = choose(live, Place, place[heap[0]]);
    const int len = size - 1, value = heap[choose(live, len, 0)];
    const bool going = (live & (size > 1)) != 0;
    int hole = 0, second = 0;
    sink<depth(static_cast<int>(N))>(hole, second, going, len);
    const bool tail = (going & ((len & 1) == 0) & (second == (len - 2) / 2)) != 0;
    const int child = choose(tail, 2 * second + 1, 0);
    heap[hole] = choose(tail, heap[child], heap[hole]);
    const int at = rise<depth(static_cast<int>(N))>(choose(tail, child, hole), going, value);
    heap[at] = choose(going, value, heap[at]);
    size -= static_cast<int>(live);
  }
  template <class T, std::size_t... R, std::size_t... P>
  static FUZZC_INLINE void run(const T (&degree)[N], T (&places)[N], std::size_t k, std::index_sequence<R...>,
                               std::index_sequence<P...>) noexcept {
    ranking r;
    ((r.key[R] = degree[R][k]), ...);
    ((r.place[R] = static_cast<int>(N)), ...);
    (r.template push<static_cast<int>(R)>(), ...);
    (r.template pop<static_cast<int>(P)>(), ...);
    ((places[R][k] = static_cast<scalar>(r.place[R])), ...);
  }
};

/// place[r]: the pop (0 first) at which rule r triggers, or N where it does not in Places pops.
template <class O, bool Greatest, std::size_t Places, class T, std::size_t N>
FUZZC_INLINE void rank(const T (&degree)[N], T (&place)[N]) noexcept {
  for (std::size_t k = 0; k < O::width; ++k)
    ranking<Greatest, N>::run(degree, place, k, std::make_index_sequence<N>{}, std::make_index_sequence<Places>{});
}
)";

}  // namespace fuzzy::system_code
