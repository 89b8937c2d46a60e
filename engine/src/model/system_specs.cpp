// The lists behind fuzzy/engine/system.hpp. Each formula is fuzzylite 6's
// (fuzzylite/src/term, hedge, norm, activation, defuzzifier at tag v6.0),
// written in the same operation order so that the results agree to the bit.

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

#include <fmt/format.h>
#include <string>

#include "fuzzy/engine/shortest.hpp"
#include "fuzzy/engine/spec_list.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy {
namespace {

using Context = const TermContext&;
using Tol = const Tolerance&;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double triangle(const Term& t, double x, Context c) {
  const auto& p = t.parameters;
  const double a = p[0], b = p[1], v = p[2], h = t.height;
  if (std::isnan(x)) return nan;
  if (c.tolerance.lt(x, a) || c.tolerance.gt(x, v)) return h * 0.0;
  if (c.tolerance.eq(x, b)) return h * 1.0;
  if (c.tolerance.lt(x, b)) return a == -inf ? h * 1.0 : h * (x - a) / (b - a);
  return v == inf ? h * 1.0 : h * (v - x) / (v - b);
}

double trapezoid(const Term& t, double x, Context c) {
  const auto& p = t.parameters;
  const double a = p[0], b = p[1], v = p[2], d = p[3], h = t.height;
  if (std::isnan(x)) return nan;
  if (c.tolerance.lt(x, a) || c.tolerance.gt(x, d)) return h * 0.0;
  if (c.tolerance.lt(x, b)) return a == -inf ? h * 1.0 : h * min_skip_nan(1.0, (x - a) / (b - a));
  if (c.tolerance.le(x, v)) return h * 1.0;
  if (c.tolerance.lt(x, d)) return d == inf ? h * 1.0 : h * (d - x) / (d - v);
  return d == inf ? h * 1.0 : h * 0.0;
}

double rectangle(const Term& t, double x, Context c) {
  if (std::isnan(x)) return nan;
  return c.tolerance.ge(x, t.parameters[0]) && c.tolerance.le(x, t.parameters[1]) ? t.height * 1.0 : t.height * 0.0;
}

double ramp(const Term& t, double x, Context c) {
  const double s = t.parameters[0], e = t.parameters[1], h = t.height;
  const Tolerance& q = c.tolerance;
  if (std::isnan(x)) return nan;
  if (q.eq(s, e)) return h * 0.0;
  if (q.lt(s, e)) {
    if (q.le(x, s)) return h * 0.0;
    if (q.ge(x, e)) return h * 1.0;
    return h * (x - s) / (e - s);
  }
  if (q.ge(x, s)) return h * 0.0;
  if (q.le(x, e)) return h * 1.0;
  return h * (s - x) / (s - e);
}

/// fuzzylite's Op::scale: (to_high - to_low) / (from_high - from_low) * (x - from_low) + to_low.
double scale(double x, double from_low, double from_high, double to_low, double to_high) {
  return (to_high - to_low) / (from_high - from_low) * (x - from_low) + to_low;
}

double discrete(const Term& t, double x, Context c) {
  // parameters: x1 y1 x2 y2 ..., in the order written (fuzzylite does not sort them)
  const auto& p = t.parameters;
  const std::size_t n = p.size() / 2;
  const auto px = [&](std::size_t i) { return p[2 * i]; };
  const auto py = [&](std::size_t i) { return p[2 * i + 1]; };
  if (std::isnan(x)) return nan;
  if (c.tolerance.le(x, px(0))) return t.height * py(0);
  if (c.tolerance.ge(x, px(n - 1))) return t.height * py(n - 1);
  // std::lower_bound / std::upper_bound on x alone, as fuzzylite searches its pairs
  std::size_t lower = 0, count = n;
  while (count > 0) {
    const std::size_t step = count / 2;
    if (px(lower + step) < x) { lower += step + 1; count -= step + 1; } else { count = step; }
  }
  if (c.tolerance.eq(x, px(lower))) return t.height * py(lower);
  std::size_t upper = 0;
  count = n;
  while (count > 0) {
    const std::size_t step = count / 2;
    if (!(x < px(upper + step))) { upper += step + 1; count -= step + 1; } else { count = step; }
  }
  --lower;
  return t.height * scale(x, px(lower), px(upper), py(lower), py(upper));
}

double bell(const Term& t, double x, Context) {
  const double center = t.parameters[0], width = t.parameters[1], slope = t.parameters[2];
  if (std::isnan(x)) return nan;
  return t.height * (1.0 / (1.0 + std::pow(std::abs((x - center) / width), 2.0 * slope)));
}

double binary(const Term& t, double x, Context c) {
  const double start = t.parameters[0], direction = t.parameters[1];
  if (std::isnan(x)) return nan;
  if (direction > start && c.tolerance.ge(x, start)) return t.height * 1.0;
  if (direction < start && c.tolerance.le(x, start)) return t.height * 1.0;
  return t.height * 0.0;
}

double concave(const Term& t, double x, Context c) {
  const double i = t.parameters[0], e = t.parameters[1], h = t.height;
  if (std::isnan(x)) return nan;
  if (c.tolerance.le(i, e)) {
    if (c.tolerance.lt(x, e)) return h * (e - i) / (2.0 * e - i - x);
  } else {
    if (c.tolerance.gt(x, e)) return h * (i - e) / (i - 2.0 * e + x);
  }
  return h * 1.0;
}

/// fuzzylite's own inversion: the membership is taken at x = w, not inverted.
double concave_tsukamoto(const Term& t, double w, double, double, Context c) {
  const double i = t.parameters[0], e = t.parameters[1];
  return (i - e) / concave(t, w, c) + 2 * e - i;
}

double cosine(const Term& t, double x, Context c) {
  const double center = t.parameters[0], width = t.parameters[1];
  if (std::isnan(x)) return nan;
  if (c.tolerance.lt(x, center - 0.5 * width) || c.tolerance.gt(x, center + 0.5 * width)) return t.height * 0.0;
  const double pi = 4.0 * std::atan(1.0);
  return t.height * (0.5 * (1.0 + std::cos(2.0 / width * pi * (x - center))));
}

double gaussian(const Term& t, double x, Context) {
  const double mean = t.parameters[0], sd = t.parameters[1];
  if (std::isnan(x)) return nan;
  return t.height * std::exp((-(x - mean) * (x - mean)) / (2.0 * sd * sd));
}

double gaussian_product(const Term& t, double x, Context c) {
  const auto& p = t.parameters;
  const double mean_a = p[0], sd_a = p[1], mean_b = p[2], sd_b = p[3];
  if (std::isnan(x)) return nan;
  double a = 1.0, b = 1.0;
  if (c.tolerance.lt(x, mean_a)) a = std::exp((-(x - mean_a) * (x - mean_a)) / (2.0 * sd_a * sd_a));
  if (c.tolerance.gt(x, mean_b)) b = std::exp((-(x - mean_b) * (x - mean_b)) / (2.0 * sd_b * sd_b));
  return t.height * a * b;
}

/// fuzzylite writes std::pow(q, 2), which the optimising compiler that built it makes q * q:
/// so does fuzzc, at every optimisation level (unoptimised, the call is the C library's pow,
/// whose last bit differs from q * q for about 1 q in 1,200).
double squared(double q) { return q * q; }

double s_curve(double x, double start, double end, const Tolerance& q) {
  if (q.le(x, start)) return 0.0;
  if (q.le(x, 0.5 * (start + end))) return 2.0 * squared((x - start) / (end - start));
  if (q.lt(x, end)) return 1.0 - 2.0 * squared((x - end) / (end - start));
  return 1.0;
}

double z_curve(double x, double start, double end, const Tolerance& q) {
  if (q.le(x, start)) return 1.0;
  if (q.le(x, 0.5 * (start + end))) return 1.0 - 2.0 * squared((x - start) / (end - start));
  if (q.lt(x, end)) return 2.0 * squared((x - end) / (end - start));
  return 0.0;
}

double pi_shape(const Term& t, double x, Context c) {
  const auto& p = t.parameters;
  if (std::isnan(x)) return nan;
  return t.height * s_curve(x, p[0], p[1], c.tolerance) * z_curve(x, p[2], p[3], c.tolerance);
}

double s_shape(const Term& t, double x, Context c) {
  if (std::isnan(x)) return nan;
  return t.height * s_curve(x, t.parameters[0], t.parameters[1], c.tolerance);
}

double z_shape(const Term& t, double x, Context c) {
  if (std::isnan(x)) return nan;
  return t.height * z_curve(x, t.parameters[0], t.parameters[1], c.tolerance);
}

/// fuzzylite's: two candidates (note the + in the second), the one whose
/// membership is nearer w; not the textbook inverse.
double s_shape_tsukamoto(const Term& t, double w, double, double, Context c) {
  const double start = t.parameters[0], end = t.parameters[1];
  const double difference = end - start;
  const double a = start + std::sqrt(0.5 * w * difference * difference);
  const double b = end + std::sqrt(-0.5 * (w - 1.0) * difference * difference);
  return std::abs(w - s_shape(t, a, c)) < std::abs(w - s_shape(t, b, c)) ? a : b;
}

double z_shape_tsukamoto(const Term& t, double w, double, double, Context c) {
  const double start = t.parameters[0], end = t.parameters[1];
  const double difference = end - start;
  const double a = start + std::sqrt(-0.5 * (w - 1.0) * difference * difference);
  const double b = end + std::sqrt(0.5 * w * difference * difference);
  return std::abs(w - z_shape(t, a, c)) < std::abs(w - z_shape(t, b, c)) ? a : b;
}

double sigmoid(const Term& t, double x, Context) {
  const double inflection = t.parameters[0], slope = t.parameters[1];
  if (std::isnan(x)) return nan;
  return t.height * 1.0 / (1.0 + std::exp(-slope * (x - inflection)));
}

double sigmoid_tsukamoto(const Term& t, double w, double low, double high, Context c) {
  const double inflection = t.parameters[0], slope = t.parameters[1];
  if (c.tolerance.eq(w, 1.0)) return c.tolerance.ge(slope, 0.0) ? high : low;
  if (c.tolerance.eq(w, 0.0)) return c.tolerance.ge(slope, 0.0) ? low : high;
  return inflection + (std::log(1.0 / w - 1.0) / -slope);
}

double sigmoid_difference(const Term& t, double x, Context) {
  const auto& p = t.parameters;
  if (std::isnan(x)) return nan;
  const double a = 1.0 / (1.0 + std::exp(-p[1] * (x - p[0])));
  const double b = 1.0 / (1.0 + std::exp(-p[2] * (x - p[3])));
  return t.height * std::abs(a - b);
}

double sigmoid_product(const Term& t, double x, Context) {
  const auto& p = t.parameters;
  if (std::isnan(x)) return nan;
  const double a = 1.0 + std::exp(-p[1] * (x - p[0]));
  const double b = 1.0 + std::exp(-p[2] * (x - p[3]));
  return t.height * 1.0 / (a * b);
}

double spike(const Term& t, double x, Context) {
  const double center = t.parameters[0], width = t.parameters[1];
  if (std::isnan(x)) return nan;
  return t.height * std::exp(-std::abs(10.0 / width * (x - center)));
}

double ramp_tsukamoto(const Term& t, double w, double, double, Context) {
  return scale(w, 0, 1, t.parameters[0], t.parameters[1]);  // the height plays no part
}

double constant(const Term& t, double, Context) { return t.parameters[0]; }

/// Σ c_i · input_i over the inputs, plus the last coefficient when there is one more than inputs.
double linear(const Term& t, double, Context c) {
  const auto& k = t.parameters;
  double result = 0.0;
  for (std::size_t i = 0; i < c.inputs.size(); ++i)
    if (i < k.size()) result += k[i] * c.inputs[i];
  if (k.size() > c.inputs.size()) result += k.back();
  return result;
}

double function(const Term& t, double x, Context c) { return evaluate(t.formula, x, c.inputs, c.outputs, c.tolerance); }

// The piecewise-linear classes as polylines. Infinite feet are left out (the next point's
// y then holds beyond it), as are the parts of Discrete's list fuzzylite never reaches.
Polyline finite_points(std::initializer_list<std::pair<double, double>> points) {
  Polyline out;
  for (const auto& p : points) {
    if (std::isnan(p.first) || std::isnan(p.second)) return {};
    if (std::isfinite(p.first)) out.push_back(p);
  }
  if (!std::is_sorted(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; })) return {};
  return out;
}
Polyline triangle_polyline(const Term& t) {
  const auto& p = t.parameters;
  return finite_points({{p[0], 0.0}, {p[1], t.height}, {p[2], 0.0}});
}
Polyline trapezoid_polyline(const Term& t) {
  const auto& p = t.parameters;
  return finite_points({{p[0], 0.0}, {p[1], t.height}, {p[2], t.height}, {p[3], 0.0}});
}
Polyline rectangle_polyline(const Term& t) {
  const auto& p = t.parameters;
  return finite_points({{p[0], 0.0}, {p[0], t.height}, {p[1], t.height}, {p[1], 0.0}});
}
Polyline ramp_polyline(const Term& t) {
  const double s = t.parameters[0], e = t.parameters[1];
  if (s == e) return finite_points({{s, 0.0}});
  return s < e ? finite_points({{s, 0.0}, {e, t.height}}) : finite_points({{e, t.height}, {s, 0.0}});
}
Polyline binary_polyline(const Term& t) {
  const double s = t.parameters[0], d = t.parameters[1];
  if (d > s) return finite_points({{s, 0.0}, {s, t.height}});
  if (d < s) return finite_points({{s, t.height}, {s, 0.0}});
  return finite_points({{s, 0.0}});
}
Polyline discrete_polyline(const Term& t) {
  Polyline out;
  for (std::size_t i = 0; i + 1 < t.parameters.size(); i += 2) {
    if (!std::isfinite(t.parameters[i]) || std::isnan(t.parameters[i + 1])) return {};
    out.emplace_back(t.parameters[i], t.height * t.parameters[i + 1]);
  }
  if (!std::is_sorted(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; })) return {};
  return out;
}
Polyline constant_polyline(const Term& t) { return finite_points({{0.0, t.parameters[0]}}); }

constexpr std::array terms{
    TermSpec{"Bell", "center width slope", TermArity::fixed, 3, true, false, bell, nullptr, false, false, "1 / (1 + |(x - center) / width|^(2 slope))"},
    TermSpec{"Binary", "start direction", TermArity::fixed, 2, true, true, binary, nullptr, false, false, "1 from start on towards direction (±inf), else 0", binary_polyline},
    TermSpec{"Concave", "inflection end", TermArity::fixed, 2, true, false, concave, concave_tsukamoto, true, false, "(end - inflection) / (2 end - inflection - x) before end, 1 from end on"},
    TermSpec{"Constant", "value", TermArity::fixed, 1, false, false, constant, nullptr, false, true, "value, whatever the argument (Takagi–Sugeno)", constant_polyline},
    TermSpec{"Cosine", "center width", TermArity::fixed, 2, true, false, cosine, nullptr, false, false, "0.5 (1 + cos(2π (x - center) / width)) within width / 2 of center"},
    TermSpec{"Discrete", "x1 y1 ... xn yn", TermArity::pairs, 0, true, false, discrete, nullptr, false, false, "linear between the points, their end values beyond", discrete_polyline},
    TermSpec{"Function", "formula", TermArity::formula, 0, false, false, function, nullptr, false, true, "an arithmetic formula over x and the variables"},
    TermSpec{"Gaussian", "mean deviation", TermArity::fixed, 2, true, false, gaussian, nullptr, false, false, "exp(-(x - mean)² / (2 deviation²))"},
    TermSpec{"GaussianProduct", "meanA deviationA meanB deviationB", TermArity::fixed, 4, true, false, gaussian_product, nullptr, false, false, "left half of Gaussian A, 1, right half of Gaussian B"},
    TermSpec{"Linear", "c1 ... cn [constant]", TermArity::coefficients, 0, false, false, linear, nullptr, false, true, "Σ c_i · input_i (+ constant) (first-order Takagi–Sugeno)"},
    TermSpec{"PiShape", "bottomLeft topLeft topRight bottomRight", TermArity::fixed, 4, true, false, pi_shape, nullptr, false, false, "SShape(bottomLeft, topLeft) · ZShape(topRight, bottomRight)"},
    TermSpec{"Ramp", "start end", TermArity::fixed, 2, true, false, ramp, ramp_tsukamoto, true, false, "0 at start, 1 at end, linear between, constant beyond", ramp_polyline},
    TermSpec{"Rectangle", "start end", TermArity::fixed, 2, true, false, rectangle, nullptr, false, false, "1 on [start, end], else 0", rectangle_polyline},
    TermSpec{"SShape", "start end", TermArity::fixed, 2, true, false, s_shape, s_shape_tsukamoto, true, false, "0 to 1 along two parabolas from start to end"},
    TermSpec{"Sigmoid", "inflection slope", TermArity::fixed, 2, true, false, sigmoid, sigmoid_tsukamoto, true, false, "1 / (1 + exp(-slope (x - inflection)))"},
    TermSpec{"SigmoidDifference", "left rising falling right", TermArity::fixed, 4, true, false, sigmoid_difference, nullptr, false, false, "|sigmoid(left, rising) - sigmoid(right, falling)|"},
    TermSpec{"SigmoidProduct", "left rising falling right", TermArity::fixed, 4, true, false, sigmoid_product, nullptr, false, false, "sigmoid(left, rising) · sigmoid(right, falling)"},
    TermSpec{"Spike", "center width", TermArity::fixed, 2, true, false, spike, nullptr, false, false, "exp(-|10 (x - center) / width|)"},
    TermSpec{"Trapezoid", "a b c d", TermArity::fixed, 4, true, true, trapezoid, nullptr, false, false, "0 outside (a, d), 1 on [b, c], linear on the edges", trapezoid_polyline},
    TermSpec{"Triangle", "a b c", TermArity::fixed, 3, true, true, triangle, nullptr, false, false, "0 outside (a, c), 1 at b, linear in between", triangle_polyline},
    TermSpec{"ZShape", "start end", TermArity::fixed, 2, true, false, z_shape, z_shape_tsukamoto, true, false, "1 to 0 along two parabolas from start to end"},
};

constexpr std::array hedges{
    HedgeSpec{"any", [](double, double, Tol) { return 1.0; }, true, false},
    HedgeSpec{"extremely", [](double x, double, Tol q) { return q.le(x, 0.5) ? 2.0 * x * x : (1.0 - 2.0 * (1.0 - x) * (1.0 - x)); }, false, false},
    HedgeSpec{"not", [](double x, double, Tol) { return 1.0 - x; }, false, false},
    HedgeSpec{"power", [](double x, double e, Tol) { return std::pow(x, e); }, false, true},
    HedgeSpec{"seldom", [](double x, double, Tol q) { return q.le(x, 0.5) ? std::sqrt(0.5 * x) : (1.0 - std::sqrt(0.5 * (1.0 - x))); }, false, false},
    HedgeSpec{"somewhat", [](double x, double, Tol) { return std::sqrt(x); }, false, false},
    HedgeSpec{"very", [](double x, double, Tol) { return x * x; }, false, false},
};

constexpr std::array tnorms{
    NormSpec{"AlgebraicProduct", [](double a, double b, Tol) { return a * b; }},
    NormSpec{"BoundedDifference", [](double a, double b, Tol) { return max_skip_nan(0.0, a + b - 1.0); }},
    NormSpec{"DrasticProduct", [](double a, double b, Tol q) { return q.eq(max_skip_nan(a, b), 1.0) ? min_skip_nan(a, b) : 0.0; }},
    NormSpec{"EinsteinProduct", [](double a, double b, Tol) { return (a * b) / (2.0 - (a + b - a * b)); }},
    NormSpec{"HamacherProduct", [](double a, double b, Tol q) { return q.eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b); }},
    NormSpec{"Minimum", [](double a, double b, Tol) { return min_skip_nan(a, b); }},
    NormSpec{"NilpotentMinimum", [](double a, double b, Tol q) { return q.gt(a + b, 1.0) ? min_skip_nan(a, b) : 0.0; }},
};

constexpr std::array snorms{
    NormSpec{"AlgebraicSum", [](double a, double b, Tol) { return a + b - (a * b); }},
    NormSpec{"BoundedSum", [](double a, double b, Tol) { return min_skip_nan(1.0, a + b); }},
    NormSpec{"DrasticSum", [](double a, double b, Tol q) { return q.eq(min_skip_nan(a, b), 0.0) ? max_skip_nan(a, b) : 1.0; }},
    NormSpec{"EinsteinSum", [](double a, double b, Tol) { return (a + b) / (1.0 + a * b); }},
    NormSpec{"HamacherSum", [](double a, double b, Tol q) { return q.eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b); }},
    NormSpec{"Maximum", [](double a, double b, Tol) { return max_skip_nan(a, b); }},
    NormSpec{"NilpotentMaximum", [](double a, double b, Tol q) { return q.lt(a + b, 1.0) ? max_skip_nan(a, b) : 1.0; }},
    NormSpec{"NormalizedSum", [](double a, double b, Tol) { return (a + b) / max_skip_nan(1.0, a + b); }},
    NormSpec{"UnboundedSum", [](double a, double b, Tol) { return a + b; }},
};

constexpr std::array comparisons{
    ThresholdComparison{"<", [](double d, double v, Tol q) { return q.lt(d, v); }},
    ThresholdComparison{"<=", [](double d, double v, Tol q) { return q.le(d, v); }},
    ThresholdComparison{"==", [](double d, double v, Tol q) { return q.eq(d, v); }},
    ThresholdComparison{"!=", [](double d, double v, Tol q) { return !q.eq(d, v); }},
    ThresholdComparison{">=", [](double d, double v, Tol q) { return q.ge(d, v); }},
    ThresholdComparison{">", [](double d, double v, Tol q) { return q.gt(d, v); }},
};

void activate_general(std::size_t rules, const ActivationParameters&, Tol, RuleFiring& block) {
  for (std::size_t r = 0; r < rules; ++r) block.trigger(r, block.degree(r));
}

// First and Last count the rules they trigger against an int, as fuzzylite does.
void activate_first(std::size_t rules, const ActivationParameters& p, Tol q, RuleFiring& block) {
  int activated = 0;
  for (std::size_t r = 0; r < rules; ++r) {
    const double d = block.degree(r);
    if (activated < static_cast<int>(p.count) && q.gt(d, 0.0) && q.ge(d, p.threshold)) {
      block.trigger(r, d);
      ++activated;
    }
  }
}

void activate_last(std::size_t rules, const ActivationParameters& p, Tol q, RuleFiring& block) {
  int activated = 0;
  for (std::size_t r = rules; r-- > 0;) {
    const double d = block.degree(r);
    if (activated < static_cast<int>(p.count) && q.gt(d, 0.0) && q.ge(d, p.threshold)) {
      block.trigger(r, d);
      ++activated;
    }
  }
}

template <bool GreatestFirst>
void activate_ranked(std::size_t rules, const ActivationParameters& p, Tol q, RuleFiring& block) {
  std::vector<double> degrees(rules);
  for (std::size_t r = 0; r < rules; ++r) degrees[r] = block.degree(r);
  const std::vector<std::size_t> order = ranked_rules(degrees, GreatestFirst, q);
  // fuzzylite: `activated++ < count`, counted in an int.
  for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < static_cast<int>(p.count); ++k) block.trigger(order[k], degrees[order[k]]);
}

void activate_proportional(std::size_t rules, const ActivationParameters&, Tol, RuleFiring& block) {
  std::vector<double> degrees(rules);
  double sum = 0.0;
  for (std::size_t r = 0; r < rules; ++r) sum += degrees[r] = block.degree(r);
  for (std::size_t r = 0; r < rules; ++r) block.trigger(r, degrees[r] / sum);
}

void activate_threshold(std::size_t rules, const ActivationParameters& p, Tol q, RuleFiring& block) {
  for (std::size_t r = 0; r < rules; ++r)
    if (const double d = block.degree(r); comparisons[p.comparison].passes(d, p.threshold, q)) block.trigger(r, d);
}

constexpr std::array activations{
    ActivationSpec{"General", "", activate_general},
    ActivationSpec{"First", "n threshold", activate_first},
    ActivationSpec{"Last", "n threshold", activate_last},
    ActivationSpec{"Highest", "n", activate_ranked<true>},
    ActivationSpec{"Lowest", "n", activate_ranked<false>},
    ActivationSpec{"Proportional", "", activate_proportional},
    ActivationSpec{"Threshold", "comparison value", activate_threshold},
};


/// fuzzylite's grid for the integral defuzzifiers, visited in order with the set's membership.
template <class Visit>
void for_each_sample(const SetSamples& set, double low, double high, int resolution, Visit visit) {
  for (int i = 0; i < resolution; ++i) visit(fuzzylite_sample(low, high, resolution, i), set.at(i));
}

double centroid(const SetSamples& set, double low, double high, int resolution, Tol) {
  if (!std::isfinite(low + high)) return nan;
  double area = 0, moment = 0;
  for_each_sample(set, low, high, resolution, [&](double x, double y) {
    moment += y * x;
    area += y;
  });
  return moment / area;
}

/// Fills from both ends towards the middle, one sample at a time on the side with less area.
double bisector(const SetSamples& set, double low, double high, int resolution, Tol q) {
  if (!std::isfinite(low + high)) return nan;
  int counter = resolution, left = 0, right = 0;
  double left_area = 0, right_area = 0, x_left = low, x_right = high;
  while (counter-- > 0) {
    if (q.le(left_area, right_area)) {
      x_left = fuzzylite_sample(low, high, resolution, left);
      left_area += set.at(left);
      ++left;
    } else {
      x_right = fuzzylite_sample_from_high(low, high, resolution, right);
      right_area += set.from_high(right);
      ++right;
    }
  }
  return (left_area * x_right + right_area * x_left) / (left_area + right_area);
}

double smallest_of_maximum(const SetSamples& set, double low, double high, int resolution, Tol q) {
  if (!std::isfinite(low + high)) return nan;
  double y_max = -1.0, x_smallest = low;
  for_each_sample(set, low, high, resolution, [&](double x, double y) {
    if (q.gt(y, y_max)) {
      x_smallest = x;
      y_max = y;
    }
  });
  return x_smallest;
}

/// fuzzylite raises its maximum to every sample not below it by the tolerance,
/// so on a slope shallower than the tolerance per sample the result drifts right.
double largest_of_maximum(const SetSamples& set, double low, double high, int resolution, Tol q) {
  if (!std::isfinite(low + high)) return nan;
  double y_max = -1.0, x_largest = high;
  for_each_sample(set, low, high, resolution, [&](double x, double y) {
    if (q.ge(y, y_max)) {
      y_max = y;
      x_largest = x;
    }
  });
  return x_largest;
}

/// The middle of the first plateau at the maximum.
double mean_of_maximum(const SetSamples& set, double low, double high, int resolution, Tol q) {
  if (!std::isfinite(low + high)) return nan;
  double y_max = -1.0, x_smallest = low, x_largest = high;
  bool same_plateau = false;
  for_each_sample(set, low, high, resolution, [&](double x, double y) {
    if (q.gt(y, y_max)) {
      y_max = y;
      x_smallest = x;
      x_largest = x;
      same_plateau = true;
    } else if (same_plateau && q.eq(y, y_max)) {
      x_largest = x;
    } else if (q.lt(y, y_max)) {
      same_plateau = false;
    }
  });
  return 0.5 * (x_largest + x_smallest);
}

constexpr std::array integral_defuzzifiers{
    IntegralDefuzzifierSpec{"Bisector", bisector},
    IntegralDefuzzifierSpec{"Centroid", centroid},
    IntegralDefuzzifierSpec{"LargestOfMaximum", largest_of_maximum},
    IntegralDefuzzifierSpec{"MeanOfMaximum", mean_of_maximum},
    IntegralDefuzzifierSpec{"SmallestOfMaximum", smallest_of_maximum},
};

/// MATLAB's grid: `points` samples from low to high, both included.
template <class Visit>
void for_each_point(const SetSamples& set, double low, double high, int points, Visit visit) {
  for (int i = 0; i < points; ++i) visit(i, matlab_sample(low, high, points, i), set.at(i));
}

double fis_centroid(const SetSamples& set, double low, double high, int points) {
  double area = 0, moment = 0;
  for_each_point(set, low, high, points, [&](int, double x, double y) {
    area += y;
    moment += y * x;
  });
  return area == 0 ? (low + high) / 2 : moment / area;
}

/// The first sample at which the running sum reaches half the total.
double fis_bisector(const SetSamples& set, double low, double high, int points) {
  double area = 0;
  for_each_point(set, low, high, points, [&](int, double, double mu) { area += mu; });
  if (area == 0) return (low + high) / 2;
  double running = 0;
  int i = 0;
  for (; i < points; ++i) {
    running += set.at(i);
    if (running >= area / 2) break;
  }
  return matlab_sample(low, high, points, i);
}

double largest_sample(const SetSamples& set, double low, double high, int points) {
  double y_max = -inf;
  for_each_point(set, low, high, points, [&](int, double, double y) { y_max = std::max(y_max, y); });
  return y_max;
}

/// The mean index of every sample at the maximum, wherever they are.
double fis_mean_of_maximum(const SetSamples& set, double low, double high, int points) {
  const double y_max = largest_sample(set, low, high, points);
  double sum = 0;
  int count = 0;
  for_each_point(set, low, high, points, [&](int i, double, double y) {
    if (y == y_max) ++count, sum += i;
  });
  return low + (high - low) / (points - 1) * sum / count;
}

/// smallest and largest "in magnitude": MATLAB picks among the maxima by |x|,
/// the first in order on a tie, starting from ±(2^31 - 1) as its code does.
template <bool Smallest>
double fis_extreme_of_maximum(const SetSamples& set, double low, double high, int points) {
  const double y_max = largest_sample(set, low, high, points);
  double best = Smallest ? 2147483647.0 : -2147483647.0;
  int index = 0;
  for_each_point(set, low, high, points, [&](int i, double x, double y) {
    if (y != y_max) return;
    if (Smallest ? best > std::abs(x) : best < std::abs(x)) best = std::abs(x), index = i;
  });
  return low + (high - low) / (points - 1) * index;
}

constexpr std::array fis_defuzzifiers{
    FisDefuzzifierSpec{"centroid", fis_centroid, false},
    FisDefuzzifierSpec{"bisector", fis_bisector, false},
    FisDefuzzifierSpec{"mom", fis_mean_of_maximum, false},
    FisDefuzzifierSpec{"som", fis_extreme_of_maximum<true>, false},
    FisDefuzzifierSpec{"lom", fis_extreme_of_maximum<false>, false},
    FisDefuzzifierSpec{"wtaver", nullptr, true},
    FisDefuzzifierSpec{"wtsum", nullptr, false},
};

constexpr std::array weighted_defuzzifiers{
    WeightedDefuzzifierSpec{"WeightedAverage", true},
    WeightedDefuzzifierSpec{"WeightedSum", false},
};

}  // namespace

std::span<const TermSpec> term_specs() noexcept { return terms; }
std::span<const HedgeSpec> hedge_specs() noexcept { return hedges; }
std::span<const NormSpec> tnorm_specs() noexcept { return tnorms; }
std::span<const NormSpec> snorm_specs() noexcept { return snorms; }
std::span<const ActivationSpec> activation_specs() noexcept { return activations; }
std::span<const ThresholdComparison> threshold_comparisons() noexcept { return comparisons; }
std::span<const IntegralDefuzzifierSpec> integral_defuzzifier_specs() noexcept { return integral_defuzzifiers; }
std::span<const WeightedDefuzzifierSpec> weighted_defuzzifier_specs() noexcept { return weighted_defuzzifiers; }
std::span<const FisDefuzzifierSpec> fis_defuzzifier_specs() noexcept { return fis_defuzzifiers; }

std::vector<std::size_t> ranked_rules(std::span<const double> degrees, bool greatest_first, const Tolerance& tolerance) {
  const auto below = [&](std::size_t a, std::size_t b) { return greatest_first ? degrees[a] < degrees[b] : degrees[a] > degrees[b]; };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(below)> queue(below);
  for (std::size_t r = 0; r < degrees.size(); ++r)
    if (tolerance.gt(degrees[r], 0.0)) queue.push(r);
  std::vector<std::size_t> order;
  for (; !queue.empty(); queue.pop()) order.push_back(queue.top());
  return order;
}

std::optional<std::size_t> System::input_index(std::string_view wanted) const noexcept { return index_by_name(inputs, wanted); }
std::optional<std::size_t> System::output_index(std::string_view wanted) const noexcept { return index_by_name(outputs, wanted); }

namespace {
/// `[hedges] term`, a power hedge (always the last, applied first) as `term^p`.
std::string hedged(const std::vector<Hedge>& hedges_written, const std::string& term) {
  std::string out;
  const bool power = !hedges_written.empty() && hedges[hedges_written.back().spec].takes_exponent;
  for (std::size_t h = 0; h + (power ? 1 : 0) < hedges_written.size(); ++h) out.append(" ").append(hedges[hedges_written[h].spec].keyword);
  if (!term.empty()) out.append(" ").append(term);
  if (power) out.append("^").append(number_text(hedges_written.back().exponent));
  return out;
}
}  // namespace

std::string proposition_text(const System& system, const Proposition& p) {
  const auto& name = p.on_output ? system.outputs[p.variable].name : system.inputs[p.variable].name;
  const auto& its_terms = p.on_output ? system.outputs[p.variable].terms : system.inputs[p.variable].terms;
  return fmt::format("{} is{}", name, hedged(p.hedges, p.term == no_term ? std::string() : its_terms[p.term].name));
}

std::string conclusion_text(const System& system, const Conclusion& c) {
  const SystemOutput& out = system.outputs[c.output];
  return fmt::format("{} is{}", out.name, hedged(c.hedges, out.terms[c.term].name));
}

namespace {
std::string condition_text(const System& system, const SystemRule& rule, std::size_t node, Grouping grouping) {
  const Condition& c = rule.nodes[node];
  if (c.kind == Condition::Kind::proposition) return proposition_text(system, c.proposition);
  const bool is_and = c.kind == Condition::Kind::conjunction;
  const auto kind_of = [&](std::size_t n) { return rule.nodes[n].kind; };
  const auto grouped = [&](std::size_t n, bool needed, bool chained) {
    const std::string text = condition_text(system, rule, n, grouping);
    const bool group = kind_of(n) != Condition::Kind::proposition && ((grouping == Grouping::every && !chained) || needed);
    return group ? fmt::format("({})", text) : text;
  };
  // A left operand of the operation's own kind is never grouped: every reader groups `a and b and c` to the left,
  // and a long chain stays one level deep (the readers refuse more than 100 levels).
  return grouped(c.left, is_and && kind_of(c.left) == Condition::Kind::disjunction, kind_of(c.left) == c.kind) + (is_and ? " and " : " or ") +
         grouped(c.right, kind_of(c.right) == Condition::Kind::disjunction || (is_and && kind_of(c.right) == Condition::Kind::conjunction), false);
}
}  // namespace

std::string rule_text(const System& system, const SystemRule& rule, Grouping grouping) {
  std::string text = "if " + condition_text(system, rule, rule.nodes.size() - 1, grouping) + " then ";
  for (std::size_t k = 0; k < rule.conclusions.size(); ++k) text += (k == 0 ? "" : " and ") + conclusion_text(system, rule.conclusions[k]);
  if (rule.weight != 1.0) text += fmt::format(" with {}", number_text(rule.weight));
  return text;
}

std::optional<std::vector<std::size_t>> plain_conjunction(const System& system, const SystemRule& rule) {
  std::vector<std::size_t> tested(system.inputs.size(), no_term);
  for (const Condition& c : rule.nodes) {
    if (c.kind == Condition::Kind::conjunction) continue;
    const Proposition& p = c.proposition;
    if (c.kind != Condition::Kind::proposition || p.on_output || !p.hedges.empty()) return std::nullopt;
    if (p.term == no_term) continue;
    if (tested[p.variable] != no_term) return std::nullopt;
    tested[p.variable] = p.term;
  }
  return tested;
}

bool same_meaning(const System& a, const System& b) {
  // Defaults are compared apart, NaN equal to NaN (== would say no); the rest with ==.
  if (a.outputs.size() != b.outputs.size()) return false;
  for (std::size_t o = 0; o < a.outputs.size(); ++o) {
    const double x = a.outputs[o].default_value, y = b.outputs[o].default_value;
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
  }
  const auto plain = [](System s) {
    s.name.clear();
    s.source.clear();
    s.description.clear();
    const auto forget = [](std::vector<Term>& list) {
      for (auto& t : list) t.formula.source.clear(), t.origin.clear();
    };
    for (auto& in : s.inputs) in.origin.clear(), in.unit.clear(), in.description.clear(), forget(in.terms);
    for (auto& out : s.outputs) out.origin.clear(), out.unit.clear(), out.description.clear(), out.default_value = 0, forget(out.terms);
    for (auto& block : s.blocks) {
      block.name.clear();
      block.origin.clear();
      block.description.clear();
      for (auto& rule : block.rules) rule.origin.clear(), rule.text.clear();
    }
    return s;
  };
  return plain(a) == plain(b);
}

double fuzzylite_sample(double low, double high, int resolution, int i) noexcept {
  const double dx = (high - low) / resolution;
  return low + (i + 0.5) * dx;
}
double fuzzylite_sample_from_high(double low, double high, int resolution, int j) noexcept {
  const double dx = (high - low) / resolution;
  return high - (j + 0.5) * dx;
}
double matlab_sample(double low, double high, int points, int i) noexcept {
  const double step = (high - low) / (points - 1);
  return low + step * i;
}

double AggregatedSamples::at(int i) const {
  return set_.membership(matlab_ ? matlab_sample(low_, high_, resolution_, i) : fuzzylite_sample(low_, high_, resolution_, i));
}
double AggregatedSamples::from_high(int j) const { return set_.membership(fuzzylite_sample_from_high(low_, high_, resolution_, j)); }

double AggregatedSet::membership(double x) const {
  if (std::isnan(x)) return nan;
  // The reader refuses an output that integrates without aggregation or implication.
  double mu = 0.0;
  for (const Activated& a : terms) {
    const double implied = tnorms[a.implication].apply(a.term->membership(x, *context), a.degree, context->tolerance);
    mu = snorms[aggregation].apply(mu, implied, context->tolerance);
  }
  return mu;
}

}  // namespace fuzzy
