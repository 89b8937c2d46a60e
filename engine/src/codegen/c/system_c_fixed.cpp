// Fixed point for the C99 writer of a System header: the scales of the IR's
// values and each instruction on integers (system_c_fixed.hpp says how).

#include "c/system_c_fixed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "common/system_writing.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy::system_code {
namespace {

using Op = SystemProgram::Op;
using Slot = SystemProgram::Slot;
using Kind = FixedPoint::Kind;

/// A hedge, norm or comparison on integers: {a} and {b} degrees in [0, ONE] (a comparison's
/// {b} in its {a}'s scale), in fuzzylite's meaning of the entry.
struct FixedCode {
  std::string_view keyword;
  std::string_view expression;
};

constexpr std::array fixed_hedges{
    FixedCode{"any", "P_ONE_"},
    FixedCode{"extremely", "P_pick_(P_lt_(P_ONE_, 2 * {a}) ^ 1, 2 * P_mul_({a}, {a}), P_ONE_ - 2 * P_mul_(P_ONE_ - {a}, P_ONE_ - {a}))"},
    FixedCode{"not", "P_ONE_ - {a}"},
    FixedCode{"very", "P_mul_({a}, {a})"},
};
constexpr std::array fixed_tnorms{
    FixedCode{"AlgebraicProduct", "P_mul_({a}, {b})"},
    FixedCode{"BoundedDifference", "P_hi_(0, {a} + {b} - P_ONE_)"},
    FixedCode{"DrasticProduct", "P_pick_(P_eq_(P_hi_({a}, {b}), P_ONE_), P_lo_({a}, {b}), 0)"},
    FixedCode{"EinsteinProduct", "P_quotient_(P_mul_({a}, {b}), 2 * P_ONE_ - ({a} + {b} - P_mul_({a}, {b})))"},
    FixedCode{"HamacherProduct", "P_quotient_(P_mul_({a}, {b}), {a} + {b} - P_mul_({a}, {b}))"},
    FixedCode{"Minimum", "P_lo_({a}, {b})"},
    FixedCode{"NilpotentMinimum", "P_pick_(P_lt_(P_ONE_, {a} + {b}), P_lo_({a}, {b}), 0)"},
};
constexpr std::array fixed_snorms{
    FixedCode{"AlgebraicSum", "{a} + {b} - P_mul_({a}, {b})"},
    FixedCode{"BoundedSum", "P_lo_(P_ONE_, {a} + {b})"},
    FixedCode{"DrasticSum", "P_pick_(P_eq_(P_lo_({a}, {b}), 0), P_hi_({a}, {b}), P_ONE_)"},
    FixedCode{"EinsteinSum", "P_quotient_({a} + {b}, P_ONE_ + P_mul_({a}, {b}))"},
    FixedCode{"HamacherSum",
              "P_pick_(P_eq_(P_mul_({a}, {b}), P_ONE_), P_ONE_, P_quotient_({a} + {b} - 2 * P_mul_({a}, {b}), P_ONE_ - P_mul_({a}, {b})))"},
    FixedCode{"Maximum", "P_hi_({a}, {b})"},
    FixedCode{"NilpotentMaximum", "P_pick_(P_lt_({a} + {b}, P_ONE_), P_hi_({a}, {b}), P_ONE_)"},
    FixedCode{"NormalizedSum", "P_lo_({a} + {b}, P_ONE_)"},
    FixedCode{"UnboundedSum", "{a} + {b}"},
};
constexpr std::array fixed_comparisons{
    FixedCode{"<", "P_lt_({a}, {b})"}, FixedCode{"<=", "P_lt_({b}, {a}) ^ 1"}, FixedCode{"==", "P_eq_({a}, {b})"},
    FixedCode{"!=", "P_eq_({a}, {b}) ^ 1"}, FixedCode{">=", "P_lt_({a}, {b}) ^ 1"}, FixedCode{">", "P_lt_({b}, {a})"},
};

template <std::size_t N>
std::optional<std::string_view> find(const std::array<FixedCode, N>& list, std::string_view keyword) {
  for (const auto& c : list)
    if (c.keyword == keyword) return c.expression;
  return std::nullopt;
}

// The integral defuzzifiers on integers, over the aggregated set mu at the n samples x, each
// in the Q of its output; the choices are selects and the loops run n times.
constexpr std::array<std::pair<std::string_view, std::string_view>, 10> fixed_defuzzifiers{{
    {"integral:Bisector", R"(/* From both ends towards the middle, one sample at a time on the side with less area; areas
 * within P_TIE_ and a step a sample summed (their rounding) are equal, as fuzzylite's within
 * its tolerance: a tie there is common, and going the other way moves the result a sample. */
P_INLINE_ P_acc_ P_bisector_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  int left = 0, right = 0, k;
  P_wide_ left_area = 0, right_area = 0;
  P_acc_ x_left = low, x_right = high;
  for (k = 0; k < n; ++k) {
    const int on_left = P_wide_lt_(right_area + P_TIE_ + k, left_area) ^ 1;
    x_left = P_pick_(on_left, x[left], x_left);
    left_area += mu[left] & -(P_acc_)on_left;
    x_right = P_pick_(on_left, x_right, x[n + right]);
    right_area += mu[n + right] & -(P_acc_)(on_left ^ 1);
    left += on_left;
    right += on_left ^ 1;
  }
  return x_left + P_mul_(x_right - x_left, P_quotient_(left_area, left_area + right_area));
})"},
    {"integral:Centroid", R"(P_INLINE_ P_acc_ P_centroid_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_wide_ area = 0, moment = 0;
  int i;
  (void)low, (void)high;
  for (i = 0; i < n; ++i) {
    moment += P_mul_(mu[i], x[i]);
    area += mu[i];
  }
  return P_quotient_(moment, area);
})"},
    {"integral:LargestOfMaximum", R"(P_INLINE_ P_acc_ P_largestofmaximum_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1, x_largest = high;
  int i;
  (void)low;
  for (i = 0; i < n; ++i) {
    const int higher = P_lt_(mu[i] + P_TIE_, y_max) ^ 1;
    y_max = P_pick_(higher, mu[i], y_max);
    x_largest = P_pick_(higher, x[i], x_largest);
  }
  return x_largest;
})"},
    {"integral:MeanOfMaximum", R"(/* The middle of the first plateau at the maximum (values within P_TIE_ equal). */
P_INLINE_ P_acc_ P_meanofmaximum_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1, x_smallest = low, x_largest = high;
  int same_plateau = 0, i;
  for (i = 0; i < n; ++i) {
    const int higher = P_lt_(y_max + P_TIE_, mu[i]), level = (higher ^ 1) & same_plateau & (P_lt_(mu[i] + P_TIE_, y_max) ^ 1);
    const int lower = (higher ^ 1) & (level ^ 1) & P_lt_(mu[i] + P_TIE_, y_max);
    y_max = P_pick_(higher, mu[i], y_max);
    x_smallest = P_pick_(higher, x[i], x_smallest);
    x_largest = P_pick_(higher | level, x[i], x_largest);
    same_plateau = higher | ((lower ^ 1) & same_plateau);
  }
  return (x_largest + x_smallest) / 2;
})"},
    {"integral:SmallestOfMaximum", R"(P_INLINE_ P_acc_ P_smallestofmaximum_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1, x_smallest = low;
  int i;
  (void)high;
  for (i = 0; i < n; ++i) {
    const int higher = P_lt_(y_max + P_TIE_, mu[i]);
    x_smallest = P_pick_(higher, x[i], x_smallest);
    y_max = P_pick_(higher, mu[i], y_max);
  }
  return x_smallest;
})"},
    {"fis:centroid", R"(P_INLINE_ P_acc_ P_fis_centroid_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_wide_ area = 0, moment = 0;
  int i;
  for (i = 0; i < n; ++i) {
    area += mu[i];
    moment += P_mul_(mu[i], x[i]);
  }
  return P_pick_(P_wide_lt_(0, area) ^ 1, (low + high) / 2, P_quotient_(moment, area));
})"},
    {"fis:bisector", R"(/* The first point at which the running sum reaches half the total. */
P_INLINE_ P_acc_ P_fis_bisector_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_wide_ area = 0, running = 0;
  int i, found = n;
  for (i = 0; i < n; ++i) area += mu[i];
  for (i = 0; i < n; ++i) {
    running += mu[i];
    found = P_choose_(P_eq_(found, n) & (P_wide_lt_(2 * running, area) ^ 1), i, found);
  }
  return P_pick_(P_wide_lt_(0, area) ^ 1, (low + high) / 2, x[P_choose_(P_eq_(found, n), 0, found)]);
})"},
    {"fis:mom", R"(/* The mean of every point at the maximum, wherever they are. */
P_INLINE_ P_acc_ P_fis_mom_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1;
  P_wide_ sum = 0, count = 0;
  int i;
  (void)low, (void)high;
  for (i = 0; i < n; ++i) y_max = P_pick_(P_lt_(y_max, mu[i]), mu[i], y_max);
  for (i = 0; i < n; ++i) {
    sum += x[i] & -(P_acc_)P_eq_(mu[i], y_max);
    count += P_eq_(mu[i], y_max);
  }
  return P_quotient_(sum, count * P_ONE_);
})"},
    {"fis:som", R"(/* The maximum smallest in magnitude, the first on a tie: x[n + i] ranks |x[i]|. */
P_INLINE_ P_acc_ P_fis_som_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1, best = n;
  int i, index = 0;
  (void)low, (void)high;
  for (i = 0; i < n; ++i) y_max = P_pick_(P_lt_(y_max, mu[i]), mu[i], y_max);
  for (i = 0; i < n; ++i) {
    const int better = P_eq_(mu[i], y_max) & P_lt_(x[n + i], best);
    best = P_pick_(better, x[n + i], best);
    index = P_choose_(better, i, index);
  }
  return x[index];
})"},
    {"fis:lom", R"(/* The maximum largest in magnitude, the first on a tie: x[n + i] ranks |x[i]|. */
P_INLINE_ P_acc_ P_fis_lom_(const P_acc_* mu, const P_acc_* x, int n, P_acc_ low, P_acc_ high) {
  P_acc_ y_max = -1, best = -1;
  int i, index = 0;
  (void)low, (void)high;
  for (i = 0; i < n; ++i) y_max = P_pick_(P_lt_(y_max, mu[i]), mu[i], y_max);
  for (i = 0; i < n; ++i) {
    const int better = P_eq_(mu[i], y_max) & P_lt_(best, x[n + i]);
    best = P_pick_(better, x[n + i], best);
    index = P_choose_(better, i, index);
  }
  return x[index];
})"},
}};

/// `origin` "file:line[:col]", or empty where the reason is in no one place (the file is named then).
[[noreturn]] void refuse(const std::string& origin, const std::string& what) {
  throw CodegenError(fmt::format("fixed point: {}; write this system in double or float (--scalar double|float)", what), origin);
}

bool averages(const SystemProgram::Output& out) {
  const Defuzzifier& d = out.defuzzifier;
  if (d.family == Defuzzifier::Family::weighted) return weighted_defuzzifier_specs()[d.spec].averages;
  if (d.family == Defuzzifier::Family::fis) return fis_defuzzifier_specs()[d.spec].averages;
  return false;
}

bool integral(const SystemProgram::Output& out) {
  const Defuzzifier& d = out.defuzzifier;
  return d.family == Defuzzifier::Family::integral || (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify);
}

/// y(x) of a polyline, a step's x taking the larger y.
double polyline_at(const Polyline& p, double x) {
  if (x < p.front().first) return p.front().second;
  if (x > p.back().first) return p.back().second;
  double y = -INFINITY;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p[k].first == x) y = std::max(y, p[k].second);
    if (k + 1 < p.size() && p[k].first < x && x < p[k + 1].first)
      y = std::max(y, p[k].second + (p[k + 1].second - p[k].second) * (x - p[k].first) / (p[k + 1].first - p[k].first));
  }
  return y;
}

/// The polyline on [low, high] alone: its points inside, and at each end the points there
/// (a step) or the value there.
Polyline clip(const Polyline& p, double low, double high) {
  Polyline out;
  const auto at = [&](double x) {
    Polyline ends;
    for (const auto& point : p)
      if (point.first == x) ends.push_back(point);
    return ends.empty() ? Polyline{{x, polyline_at(p, x)}} : ends;
  };
  out = at(low);
  for (const auto& point : p)
    if (low < point.first && point.first < high) out.push_back(point);
  for (const auto& point : at(high)) out.push_back(point);
  return out;
}

}  // namespace

FixedPoint::FixedPoint(const SystemProgram& program, int bits) : p_(program), bits_(bits) {
  for (const auto& in : p_.inputs) {
    if (!std::isfinite(in.low) || !std::isfinite(in.high) || !(in.low < in.high))
      refuse(in.origin, fmt::format("input '{}' has no finite range to scale to integers", in.name));
    inputs_.push_back({(in.low + in.high) / 2, (in.high - in.low) / 2});
  }
  infer();  // first: a term that is the reason is named at its line
  scale_outputs();
  if (p_.stateful)
    refuse(p_.source, "this system carries state from one evaluation to the next (lock-previous, a disabled output, or a "
                      "Function reading an output), which the fixed-point header does not keep");
}

void FixedPoint::scale_outputs() {
  for (std::size_t o = 0; o < p_.outputs.size(); ++o) {
    const auto& out = p_.outputs[o];
    double low = INFINITY, high = -INFINITY;
    const auto include = [&](double lo, double hi) { low = std::min(low, lo), high = std::max(high, hi); };
    if (integral(out)) {
      if (!std::isfinite(out.low) || !std::isfinite(out.high))
        refuse(out.origin, fmt::format("output '{}' has no finite range to scale to integers", out.name));
      include(out.low, out.high);
    }
    double positive = 0, negative = 0;
    for (const auto& a : out.activations) {
      if (integral(out)) break;
      const Term& t = p_.terms[a.term];
      const std::string_view keyword = term_specs()[t.spec].keyword;
      double lo = 0, hi = 0;
      if (keyword == "Constant") {
        lo = hi = t.parameters[0];
      } else if (keyword == "Linear") {
        double mid = 0, reach = 0;
        for (std::size_t i = 0; i < p_.inputs.size() && i < t.parameters.size(); ++i)
          mid += t.parameters[i] * inputs_[i].centre, reach += std::abs(t.parameters[i]) * inputs_[i].half;
        if (t.parameters.size() > p_.inputs.size()) mid += t.parameters.back();
        lo = mid - reach, hi = mid + reach;
      } else {
        refuse(t.origin, fmt::format("output '{}' concludes term '{}', a {}: the fixed-point header computes a weighted "
                                     "output's Constant and Linear terms only",
                                     out.name, t.name, keyword));
      }
      if (!std::isfinite(lo) || !std::isfinite(hi)) refuse(t.origin, fmt::format("term '{}' has a number that is not finite", t.name));
      include(lo, hi);
      positive += std::max(hi, 0.0), negative += std::max(-lo, 0.0);
    }
    if (std::isfinite(out.default_value)) include(out.default_value, out.default_value);
    Scale s;
    if (!integral(out) && !averages(out)) {
      s = {0.0, std::max({positive, negative, std::isfinite(out.default_value) ? std::abs(out.default_value) : 0.0})};
    } else if (low <= high) {
      s = {(low + high) / 2, (high - low) / 2};
    }
    if (!(s.half > 0)) s.half = std::max(1.0, std::abs(s.centre));
    outputs_.push_back(s);
  }
}

void FixedPoint::infer() {
  values_.resize(p_.code.size());
  const auto kind_of = [&](Slot a, Slot b) {
    for (const Kind k : {Kind::weighted, Kind::output})
      for (const Slot s : {a, b})
        if (values_[s].kind == k) return values_[s];
    return Value{Kind::degree, 0};
  };
  for (std::size_t s = 0; s < p_.code.size(); ++s) {
    const auto& k = p_.code[s];
    Value& v = values_[s];
    switch (k.op) {
      case Op::number: v = {Kind::number, 0}; break;
      case Op::input: v = {Kind::input, k.index}; break;
      case Op::output: v = {Kind::output, k.index}; break;  // the state's: refused after the terms
      case Op::membership: {
        const Term& t = p_.terms[k.index];
        const TermSpec& spec = term_specs()[t.spec];
        if (values_[k.a].kind == Kind::input) {
          if (!spec.polyline)
            refuse(t.origin, fmt::format("term '{}' of input '{}' is a {}, not piecewise linear: the fixed-point header computes "
                                         "straight segments only (Triangle, Trapezoid, Rectangle, Ramp, Binary, Discrete, Constant)",
                                         t.name, p_.inputs[values_[k.a].index].name, spec.keyword));
          const Polyline line = spec.polyline(t);
          if (line.empty()) refuse(t.origin, fmt::format("term '{}' has NaN among its numbers, or its x values out of order", t.name));
          for (const auto& point : line)
            if (point.second < 0) refuse(t.origin, fmt::format("term '{}' takes negative memberships", t.name));
          v = {Kind::degree, 0};
        } else {
          v = {Kind::output, k.b};  // a weighted output's consequent, in that output's scale (scale_outputs checked it)
        }
        break;
      }
      case Op::inverse:
        refuse(p_.terms[k.index].origin, fmt::format("term '{}' is a Tsukamoto consequent, inverted for each degree: the fixed-point "
                                                     "header computes Constant and Linear consequents only",
                                                     p_.terms[k.index].name));
      case Op::hedge: {
        const std::string_view name = hedge_specs()[k.index].keyword;
        // Octave's rule code 1.3 (μ cubed) carries its exponent as 0.3 · 10, a hair off 3: as
        // close as that, a whole exponent (products differ from pow() by their rounding only).
        const bool whole_power = name == "power" && k.value >= 1 && k.value <= 16 && std::abs(k.value - std::round(k.value)) < 1e-9;
        if (!find(fixed_hedges, name) && !whole_power)
          refuse(p_.origins[s], name == "power" ? fmt::format("a rule raises a degree to the power {}, which fixed point does not compute", shortest(k.value))
                                            : fmt::format("the hedge '{}' takes a square root, which fixed point does not compute", name));
        v = {Kind::degree, 0};
        break;
      }
      case Op::tnorm:
        if (!find(fixed_tnorms, tnorm_specs()[k.index].keyword))
          refuse(p_.origins[s], fmt::format("the t-norm {} has no fixed-point form", tnorm_specs()[k.index].keyword));
        v = {Kind::degree, 0};
        break;
      case Op::snorm:
        if (!find(fixed_snorms, snorm_specs()[k.index].keyword))
          refuse(p_.origins[s], fmt::format("the s-norm {} has no fixed-point form", snorm_specs()[k.index].keyword));
        v = {Kind::degree, 0};
        break;
      case Op::multiply: {
        const Value other = kind_of(k.a, k.b);
        v = other.kind == Kind::output ? Value{Kind::weighted, other.index} : other;
        break;
      }
      case Op::add: v = kind_of(k.a, k.b); break;
      case Op::divide: v = values_[k.a].kind == Kind::weighted ? Value{Kind::output, values_[k.a].index} : Value{Kind::degree, 0}; break;
      case Op::fires:
      case Op::compare:
      case Op::both:
      case Op::either: v = {Kind::mask, 0}; break;
      case Op::pick: v = values_[k.b].kind != Kind::number ? values_[k.b] : values_[k.c].kind != Kind::number ? values_[k.c] : Value{Kind::degree, 0}; break;
      case Op::rank: refuse(p_.source, "Highest and Lowest rank the rules' degrees, which the fixed-point header does not");
      case Op::defuzzify:
      case Op::finish: v = {Kind::output, k.index}; break;
    }
  }
  // The integral outputs' implication and aggregation.
  for (const auto& out : p_.outputs) {
    if (!integral(out)) continue;
    if (out.aggregation != no_operator && !find(fixed_snorms, snorm_specs()[out.aggregation].keyword))
      refuse(p_.source, fmt::format("the aggregation {} has no fixed-point form", snorm_specs()[out.aggregation].keyword));
    for (const auto& a : out.activations)
      if (a.implication == no_operator || !find(fixed_tnorms, tnorm_specs()[a.implication].keyword))
        refuse(p_.source, fmt::format("output '{}' implies its terms with an operator that has no fixed-point form", out.name));
  }
}

std::string FixedPoint::integer(std::int64_t v) const {
  if (bits_ == 31 && (v > 2147483647 || v < -2147483647)) return fmt::format("((P_acc_){}LL)", v);
  return fmt::format("{}", v);
}

std::int64_t FixedPoint::quantise(double v, const Scale& s) const {
  // Far beyond the scale (a lock-range bound, say), the integer the arithmetic's width allows.
  const double limit = std::ldexp(1.0, acc_bits() - 2);
  return std::llround(std::clamp((v - s.centre) / s.half * static_cast<double>(one()), -limit, limit));
}

FixedPoint::Scale FixedPoint::scale_of(const Value& v) const {
  switch (v.kind) {
    case Kind::input: return inputs_[v.index];
    case Kind::output: return outputs_[v.index];
    default: return {0.0, 1.0};
  }
}

bool FixedPoint::inlined(Slot s) const { return values_[s].kind == Kind::number; }

std::string FixedPoint::operand(Slot s, const Value& as) const {
  if (values_[s].kind != Kind::number) return slot_name(s);
  const double v = p_.code[s].value;
  if (as.kind == Kind::mask) return v != 0 ? "1" : "0";
  if (as.kind == Kind::weighted) {
    if (v != 0) throw CodegenError(fmt::format("fixed point: a weighted sum starts from {}, not 0", shortest(v)));
    return "0";
  }
  return integer(quantise(v, scale_of(as)));
}

std::string FixedPoint::polyline(const Term& t, std::size_t input, const std::string& x) const {
  const Scale& s = inputs_[input];
  const Polyline line = clip(term_specs()[t.spec].polyline(t), p_.inputs[input].low, p_.inputs[input].high);
  std::vector<std::int64_t> xs, ys;
  for (const auto& [px, py] : line) {
    xs.push_back(std::clamp<std::int64_t>(quantise(px, s), -one(), one()));
    ys.push_back(std::llround(py * static_cast<double>(one())));
  }
  std::vector<std::string> parts;
  const int sign = acc_bits() - 1;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    if (xs[k] == xs[k + 1]) {  // a step: at its x, the larger y
      if (std::max(ys[k], ys[k + 1]) != 0)
        parts.push_back(fmt::format("P_pick_(P_eq_({}, {}), {}, 0)", x, integer(xs[k]), integer(std::max(ys[k], ys[k + 1]))));
      continue;
    }
    // K = rise / width · 2^shift, |rise| · 2^shift below 2^(acc - 3): the product fits.
    const std::int64_t rise = ys[k + 1] - ys[k], width = xs[k + 1] - xs[k];
    int shift = 0;
    while (rise != 0 && shift < 40 && std::ldexp(static_cast<double>(std::abs(rise)), shift + 1) < std::ldexp(1.0, sign - 2)) ++shift;
    const std::int64_t factor = std::llround(std::ldexp(static_cast<double>(rise) / static_cast<double>(width), shift));
    if (rise != 0 || ys[k] != 0)
      parts.push_back(fmt::format("P_segment_({}, {}, {}, {}, {}, {})", x, integer(xs[k]), integer(xs[k + 1]), integer(ys[k]), integer(factor), shift));
  }
  if (ys.back() != 0) parts.push_back(fmt::format("P_pick_(P_lt_({}, {}) ^ 1, {}, 0)", x, integer(xs.back()), integer(ys.back())));
  if (parts.empty()) return "0";
  std::string out = parts[0];
  for (std::size_t k = 1; k < parts.size(); ++k) out = fmt::format("P_hi_({}, {})", out, parts[k]);
  return out;
}

std::string FixedPoint::linear(const Term& t, std::size_t output) const {
  const Scale& z = outputs_[output];
  const auto& c = t.parameters;
  double constant = c.size() > p_.inputs.size() ? c.back() : 0.0;
  for (std::size_t i = 0; i < p_.inputs.size() && i < c.size(); ++i) constant += c[i] * inputs_[i].centre;
  std::string out = integer(quantise(constant, z));
  const int shift = bits_ - 2;
  const auto input_slots = system_code::input_slots(p_);
  for (std::size_t i = 0; i < p_.inputs.size() && i < c.size(); ++i) {
    const std::int64_t factor = std::llround(std::ldexp(c[i] * inputs_[i].half / z.half, shift));
    if (factor != 0)
      out += fmt::format(" + ((({} * {}) + {}) >> {})", slot_name(input_slots[i]), integer(factor), integer(std::int64_t{1} << (shift - 1)), shift);
  }
  return out;
}

std::string FixedPoint::expression(Slot s) const {
  const auto& k = p_.code[s];
  const Value degree{Kind::degree, 0};
  const auto a = [&](const Value& as) { return operand(k.a, as); };
  const auto b = [&](const Value& as) { return operand(k.b, as); };
  switch (k.op) {
    case Op::input: return fmt::format("P_hi_(P_lo_((P_acc_)in->{}, P_ONE_), -P_ONE_)", p_.inputs[k.index].name);
    case Op::membership: {
      const Term& t = p_.terms[k.index];
      if (values_[s].kind == Kind::degree) return polyline(t, values_[k.a].index, slot_name(k.a));
      if (term_specs()[t.spec].keyword == "Linear") return linear(t, values_[s].index);
      return integer(quantise(t.parameters[0], outputs_[values_[s].index]));
    }
    case Op::hedge: {
      const std::string_view name = hedge_specs()[k.index].keyword;
      if (name == "power") {
        std::string out = a(degree);
        for (long e = 1; e < std::lround(k.value); ++e) out = fmt::format("P_mul_({}, {})", out, a(degree));
        return out;
      }
      return expand(*find(fixed_hedges, name), a(degree), "");
    }
    case Op::tnorm: return expand(*find(fixed_tnorms, tnorm_specs()[k.index].keyword), a(degree), b(degree));
    case Op::snorm: return expand(*find(fixed_snorms, snorm_specs()[k.index].keyword), a(degree), b(degree));
    case Op::add: return fmt::format("{} + {}", a(values_[s]), b(values_[s]));
    case Op::multiply: {
      const bool a_scaled = values_[k.a].kind == Kind::output;
      const Value other = values_[s].kind == Kind::weighted ? Value{Kind::output, values_[s].index} : degree;
      return fmt::format("P_mul_({}, {})", a(a_scaled ? other : degree), b(a_scaled ? degree : other));
    }
    case Op::divide: return fmt::format("P_quotient_({}, {})", a(values_[k.a].kind == Kind::weighted ? values_[k.a] : degree), b(degree));
    case Op::fires: return fmt::format("P_lt_(0, {})", a(degree));
    case Op::compare: {
      const Value as = values_[k.a].kind == Kind::number ? degree : values_[k.a];
      return expand(*find(fixed_comparisons, threshold_comparisons()[k.index].keyword), a(as), integer(quantise(k.value, scale_of(as))));
    }
    case Op::both: return fmt::format("{} & {}", a({Kind::mask, 0}), b({Kind::mask, 0}));
    case Op::either: return fmt::format("{} | {}", a({Kind::mask, 0}), b({Kind::mask, 0}));
    case Op::pick:
      return fmt::format("{}({}, {}, {})", values_[s].kind == Kind::mask ? "P_choose_" : "P_pick_", a({Kind::mask, 0}), b(values_[s]),
                         operand(k.c, values_[s]));
    default: break;
  }
  throw CodegenError(fmt::format("fixed point: slot {} has no expression of its own", s));
}

std::string FixedPoint::table(const std::string& name, const std::vector<std::int64_t>& values, const std::string& what) const {
  std::string numbers;
  for (std::size_t i = 0; i < values.size(); ++i) numbers += fmt::format("{}{}", i == 0 ? "" : (i % 10 == 0 ? ",\n    " : ", "), values[i]);
  return fmt::format("static const P_acc_ P_{}[{}] = {{  /* {} */\n    {}}};\n", name, values.size(), what, numbers);
}

void FixedPoint::defuzzify(Slot s, std::string& body, std::string& tables, std::string& helper) const {
  const auto& k = p_.code[s];
  const auto& out = p_.outputs[k.index];
  const Scale& z = outputs_[k.index];
  const Defuzzifier& d = out.defuzzifier;
  const bool fis = d.family == Defuzzifier::Family::fis;
  const std::string keyword(fis ? fis_defuzzifier_specs()[d.spec].keyword : integral_defuzzifier_specs()[d.spec].keyword);
  const std::string r = slot_name(s);
  const auto q = [&](double v) { return std::isnan(v) ? std::int64_t{0} : quantise(v, z); };
  if (!reads_samples(out)) {
    body += fmt::format("  const P_acc_ {} = {};  /* {}: {} of an empty set */\n", r, integer(q(unscanned_value(out, p_.tolerance))), out.name, keyword);
    return;
  }
  const int n = SystemProgram::samples(out);
  const std::vector<double> xs = sample_points(out);
  std::vector<std::int64_t> qx;
  for (const double x : xs) qx.push_back(q(x));
  if (fis && (keyword == "som" || keyword == "lom")) {  // the magnitudes' ranks, for MATLAB's comparisons of |x|
    std::vector<double> magnitudes;
    for (const double x : xs) magnitudes.push_back(std::abs(x));
    std::vector<double> sorted = magnitudes;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (const double m : magnitudes) qx.push_back(std::lower_bound(sorted.begin(), sorted.end(), m) - sorted.begin());
  }
  const std::size_t o = k.index;
  tables += table(fmt::format("x{}", o), qx, fmt::format("{}: where {} samples it, in its Q{}", out.name, keyword,
                                                          fis && (keyword == "som" || keyword == "lom") ? ", then the ranks of their magnitudes" : ""));
  std::vector<std::string> names(out.tables.size());
  for (const auto& a : out.activations) names[a.table] = p_.terms[a.term].name;
  for (std::size_t t = 0; t < out.tables.size(); ++t) {
    std::vector<std::int64_t> mu;
    for (const double m : out.tables[t]) mu.push_back(std::llround(m * static_cast<double>(one())));
    tables += table(fmt::format("table{}_{}", o, t), mu, names[t] + " at each sample, in Q" + std::to_string(bits_));
  }
  body += fmt::format("  /* {}: {} */\n", out.name, describe(out));
  body += fmt::format("  P_acc_ {};\n  {{\n    P_acc_ mu[{}];\n    int i;\n    for (i = 0; i < {}; ++i) {{\n      P_acc_ m = 0;\n", r, xs.size(), xs.size());
  const std::string_view snorm = out.aggregation == no_operator ? "{a} + {b}" : *find(fixed_snorms, snorm_specs()[out.aggregation].keyword);
  for (const auto& a : out.activations) {
    const std::size_t v = static_cast<std::size_t>(&a - out.activations.data());
    const std::string implied =
        expand(*find(fixed_tnorms, tnorm_specs()[a.implication].keyword), fmt::format("P_table{}_{}[i]", o, a.table), slot_name(a.degree));
    body += fmt::format("      const P_acc_ v{} = {};  /* {} */\n", v, implied, p_.terms[a.term].name);
    body += fmt::format("      m = P_pick_({}, {}, m);\n", slot_name(a.fired), expand(snorm, "m", fmt::format("v{}", v)));
  }
  body += "      mu[i] = m;\n    }\n";
  helper = (fis ? "fis:" : "integral:") + keyword;
  body += fmt::format("    {} = P_{}{}_(mu, P_x{}, {}, {}, {});\n  }}\n", r, fis ? "fis_" : "", lower(keyword), o, n, integer(q(out.low)), integer(q(out.high)));
}

std::string FixedPoint::finish(Slot s) const {
  const auto& k = p_.code[s];
  const auto& out = p_.outputs[k.index];
  const Scale& z = outputs_[k.index];
  const std::int64_t fallback = std::isnan(out.default_value) ? 0 : quantise(out.default_value, z);
  const Slot fired = p_.semantics == Semantics::matlab ? p_.any_rule_fired : out.any_fired;
  const std::string value = fmt::format("P_pick_({}, {}, {})", slot_name(fired), operand(k.a, {Kind::output, k.index}), integer(fallback));
  if (!out.lock_range) return value;
  return fmt::format("P_hi_(P_lo_({}, {}), {})", value, integer(quantise(out.high, z)), integer(quantise(out.low, z)));
}

std::string FixedPoint::saturated(const std::string& value) const { return fmt::format("(P_scalar)P_hi_(P_lo_({}, P_ONE_), -P_ONE_)", value); }

std::vector<std::string> FixedPoint::comment() const {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("Fixed point, Q{0}: P_scalar is int{1}_t, the arithmetic int{2}_t, the sums over samples int64_t;", bits_,
                              bits_ + 1, acc_bits()));
  lines.push_back(fmt::format("integers only (<stddef.h> and <stdint.h>): no division instruction, no library call. ONE = {}.", one()));
  lines.push_back("  input X:  real = c + X / ONE * h, X saturated to ±ONE (the input's range)");
  for (std::size_t i = 0; i < p_.inputs.size(); ++i)
    lines.push_back(fmt::format("    {}: c = {}, h = {}", p_.inputs[i].name, shortest(inputs_[i].centre), shortest(inputs_[i].half)));
  lines.push_back(fmt::format("  memberships and rule strengths: Q{} in [0, ONE]", bits_));
  lines.push_back("  output Y: real = c + Y / ONE * h; a NaN default (nothing fired) is c");
  for (std::size_t o = 0; o < p_.outputs.size(); ++o)
    lines.push_back(fmt::format("    {}: c = {}, h = {}", p_.outputs[o].name, shortest(outputs_[o].centre), shortest(outputs_[o].half)));
  lines.push_back(fmt::format("Against double: one step is {} of a scale. On 20,000 points inside the input ranges of each",
                              shortest(1.0 / static_cast<double>(one()))));
  lines.push_back(fmt::format("example fuzzc tests, 99% of the outputs are within {} of the output's range (the figures per", bits_ == 15 ? "5e-3" : "1e-5"));
  lines.push_back("example: docs/codegen.md); a maximum (MeanOfMaximum, ...) may move to another plateau near a tie.");
  lines.push_back("Right shifts of negative values are arithmetic, as on every compiler fuzzc is tested with.");
  lines.push_back("P_inputs_from_real and P_outputs_to_real convert, in double, for host tools and tests.");
  return lines;
}

std::string FixedPoint::support() const {
  const int sign = acc_bits() - 1;
  std::string out;
  out += fmt::format("typedef int{}_t P_scalar;  /* Q{} */\n", bits_ + 1, bits_);
  out += fmt::format("typedef int{}_t P_acc_;  /* the arithmetic */\n", acc_bits());
  out += "typedef int64_t P_wide_;  /* sums over samples and rules */\n";
  out += fmt::format("#define P_ONE_ ((P_acc_){})\n", one());
  out += fmt::format("#define P_TIE_ {}  /* fuzzylite's tolerance in Q{}: degrees closer than this are equal */\n",
                     std::llround(p_.tolerance.epsilon * static_cast<double>(one())), bits_);
  out += fmt::format(R"(/* a where the mask m (0 or 1) holds, else b; lo and hi through the sign of the difference:
 * no comparison, so no branch on any core. Under GCC and clang the mask passes through an
 * empty asm, so that the compiler cannot see a select in it (clang would make one, and then a
 * jump of it in a loop). */
#if defined(__GNUC__)
#define P_OPAQUE_(v) __asm__("" : "+r"(v))
#else
#define P_OPAQUE_(v) (void)0
#endif
P_INLINE_ P_acc_ P_pick_(int m, P_acc_ a, P_acc_ b) {{
  P_acc_ k = -(P_acc_)m;
  P_OPAQUE_(k);
  return (a & k) | (b & ~k);
}}
P_INLINE_ int P_choose_(int m, int a, int b) {{
  int k = -m;
  P_OPAQUE_(k);
  return (a & k) | (b & ~k);
}}
P_INLINE_ P_acc_ P_lo_(P_acc_ a, P_acc_ b) {{
  const P_acc_ d = a - b;
  P_acc_ k = d >> {0};
  P_OPAQUE_(k);
  return b + (d & k);
}}
P_INLINE_ P_acc_ P_hi_(P_acc_ a, P_acc_ b) {{
  const P_acc_ d = a - b;
  P_acc_ k = d >> {0};
  P_OPAQUE_(k);
  return a - (d & k);
}}
/* a < b (and so the others) as 0 or 1 from the sign of the difference: a comparison would be
 * a branch on the Cortex-M0+, which has no conditional select. */
P_INLINE_ int P_lt_(P_acc_ a, P_acc_ b) {{
  P_acc_ d = a - b;
  P_OPAQUE_(d);
  return (int)((d >> {0}) & 1);
}}
P_INLINE_ int P_eq_(P_acc_ a, P_acc_ b) {{ return (P_lt_(a, b) | P_lt_(b, a)) ^ 1; }}
P_INLINE_ int P_wide_lt_(P_wide_ a, P_wide_ b) {{
  P_wide_ d = a - b;
  P_OPAQUE_(d);
  return (int)((d >> 63) & 1);
}}
/* On [x0, x1): y0 + (x - x0) · k / 2^shift, rounded; elsewhere 0 (a piece of a polyline). */
P_INLINE_ P_acc_ P_segment_(P_acc_ x, P_acc_ x0, P_acc_ x1, P_acc_ y0, P_acc_ k, int shift) {{
  const P_acc_ t = P_hi_(P_lo_(x, x1), x0) - x0;
  return P_pick_((P_lt_(x, x0) ^ 1) & P_lt_(x, x1), y0 + ((t * k + (((P_acc_)1 << shift) >> 1)) >> shift), 0);
}}
/* a · b / ONE, rounded */
P_INLINE_ P_acc_ P_mul_(P_acc_ a, P_acc_ b) {{ return (a * b + ((P_acc_)1 << {1})) >> {2}; }}
/* num · ONE / den, truncated toward 0, for |num| <= 2 den, by shift and subtract: the whole
 * part's two bits, then {2} of the fraction, unrolled. 0 where den <= 0. Not forced inline:
 * a system with many quotients (Einstein's norms) keeps one copy. */
P_INLINE_ P_wide_ P_digit_(P_wide_* r, P_wide_ d) {{
  P_wide_ keep = ~((*r - d) >> 63);
  P_OPAQUE_(keep);
  *r -= d & keep;
  return keep & 1;
}}
static inline P_acc_ P_quotient_(P_wide_ num, P_wide_ den) {{
  const P_wide_ sign = num >> 63, d = den - ((den - 1) & ((den - 1) >> 63));
  P_wide_ r = (num ^ sign) - sign, q;
  q = 2 * P_digit_(&r, 2 * d);
  q += P_digit_(&r, d);
@@DIGITS@@  q = (q ^ sign) - sign;
  return (P_acc_)(q & -(P_wide_)P_wide_lt_(0, den));
}}
)",
                     sign, bits_ - 1, bits_);
  std::string digits;
  for (int k = 0; k < bits_; ++k) digits += "  r += r;\n  q += q + P_digit_(&r, d);\n";
  out.replace(out.find("@@DIGITS@@"), 10, digits);
  return out;
}

std::string_view FixedPoint::defuzzifier_helper(const std::string& key) {
  for (const auto& [k, text] : fixed_defuzzifiers)
    if (k == key) return text;
  throw CodegenError(fmt::format("fixed point: the defuzzifier {} has no helper", key));
}

std::string FixedPoint::conversions() const {
  std::string out = "/* Real values and the Q formats, in double: for host tools and tests. */\n";
  out += "typedef struct P_real_inputs {\n";
  for (const auto& v : p_.inputs) out += fmt::format("  double {};\n", v.name);
  out += "} P_real_inputs;\ntypedef struct P_real_outputs {\n";
  for (const auto& v : p_.outputs) out += fmt::format("  double {};\n", v.name);
  out += "} P_real_outputs;\n";
  out += fmt::format(R"(static inline P_scalar P_from_real_(double v, double centre, double half) {{
  double q = (v - centre) / half * (double){0};
  if (!(q == q)) q = 0; /* NaN: the centre */
  q = q > (double){0} ? (double){0} : q < -(double){0} ? -(double){0} : q;
  return (P_scalar)(q < 0 ? q - 0.5 : q + 0.5);
}}
static inline P_inputs P_inputs_from_real(const P_real_inputs* real) {{
  P_inputs q;
)",
                     one());
  for (std::size_t i = 0; i < p_.inputs.size(); ++i)
    out += fmt::format("  q.{0} = P_from_real_(real->{0}, {1}, {2});\n", p_.inputs[i].name, shortest(inputs_[i].centre), shortest(inputs_[i].half));
  out += "  return q;\n}\nstatic inline P_real_outputs P_outputs_to_real(const P_outputs* q) {\n  P_real_outputs real;\n";
  for (std::size_t o = 0; o < p_.outputs.size(); ++o)
    out += fmt::format("  real.{0} = {1} + (double)q->{0} / (double){2} * {3};\n", p_.outputs[o].name, shortest(outputs_[o].centre), one(),
                       shortest(outputs_[o].half));
  out += "  return real;\n}\n";
  return out;
}

}  // namespace fuzzy::system_code
