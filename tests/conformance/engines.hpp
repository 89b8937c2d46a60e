#pragma once
// Inputs and engines for checking an evaluation of FLL systems against
// another: points at and around every term's numbers, and made-up engines
// with every feature an FLL file can have.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace conformance {

/// Inside, beyond, exactly at, within and at the edge of the tolerance of every input term's
/// numbers, NaN, ±inf, and at random inside the range; the inputs drawn independently.
inline std::vector<std::vector<double>> probe_points(const fuzzy::System& system, std::size_t count, std::mt19937& rng) {
  std::vector<std::vector<double>> candidates(system.inputs.size());
  for (std::size_t i = 0; i < system.inputs.size(); ++i) {
    const auto& in = system.inputs[i];
    auto& c = candidates[i];
    for (const auto& t : in.terms)
      for (const double p : t.parameters)
        if (std::isfinite(p)) {
          c.insert(c.end(), {p, p - 5e-7, p + 5e-7, p - 1e-3, p + 1e-3});
          // Where fuzzylite's tolerance (1e-6) stops calling x equal to p, and the numbers either side.
          for (const double edge : {p - 1e-6, p + 1e-6})
            c.insert(c.end(), {edge, std::nextafter(edge, -INFINITY), std::nextafter(edge, INFINITY),
                               std::nextafter(std::nextafter(edge, -INFINITY), -INFINITY), std::nextafter(std::nextafter(edge, INFINITY), INFINITY)});
        }
    const double low = std::isfinite(in.low) ? in.low : -10, high = std::isfinite(in.high) ? in.high : 10;
    c.insert(c.end(), {low, high, low - (high - low), high + (high - low), std::nan(""), -INFINITY, INFINITY});
    // And many numbers at random inside: a difference in the last bit of a C library call (such
    // as pow(x, 2) against x * x, 1 in 1,200 x) shows only over many distinct x.
    std::uniform_real_distribution<double> inside(low, high);
    for (int k = 0; k < 400; ++k) c.push_back(inside(rng));
  }
  std::vector<std::vector<double>> points(count, std::vector<double>(system.inputs.size()));
  for (auto& x : points)
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = candidates[i][std::uniform_int_distribution<std::size_t>(0, candidates[i].size() - 1)(rng)];
  return points;
}

/// Made-up FLL engines: every term class, hedge, norm, activation method and
/// defuzzifier, chained rules, weights, disabled parts, lock-range and
/// lock-previous. Names are fuzzc's only: none collides with a keyword.
///
/// With `Draws::rare` (the sweep's), two layouts the build's engines never have,
/// drawn from a stream of their own so that the other engines stay as they are:
/// one engine in four declares its outputs before its inputs, an input's term
/// then a Function of an output (fuzzylite reads a formula only after the
/// variables it names); one in ten names an output as an input is named, which
/// fuzzc must refuse at the second declaration (the file's first line says so).
class EngineMaker {
 public:
  enum class Draws { usual, rare };
  explicit EngineMaker(unsigned seed, Draws draws = Draws::usual) : rng_(seed), rare_rng_(seed ^ 0x9e3779b9u), rare_(draws == Draws::rare) {}

  /// The first line of an engine that fuzzc must refuse for a name given twice.
  static constexpr std::string_view shared_name_mark = "# in0 names an input and an output: fuzzc refuses the second";

  std::string make() {
    outputs_first_ = rare_ && std::bernoulli_distribution(0.25)(rare_rng_);
    const bool shared_name = rare_ && std::bernoulli_distribution(0.1)(rare_rng_);
    const int inputs = between(1, 3), outputs = between(1, 3);
    const std::string engine = fmt::format("Engine: made{}\n", between(0, 9999));
    out_.clear();
    ranges_.clear();
    for (int i = 0; i < inputs; ++i) input(i, outputs);
    // One engine in two has one more input, whose terms of one class no three are above 0 at
    // one point, and one more output, Takagi–Sugeno, concluded from it rule by rule: one
    // evaluation runs those rules side by side. The other blocks name neither.
    const bool partition = chance(0.5);
    const int terms = partition ? partition_input(inputs) : 0;
    const std::string inputs_text = std::exchange(out_, "");
    families_.clear();
    for (int o = 0; o < outputs; ++o) output(o, inputs);
    if (partition) partition_output(outputs, inputs + 1);
    std::string outputs_text = std::exchange(out_, "");
    const int blocks = between(1, 2);
    for (int b = 0; b < blocks; ++b) block(b, inputs, outputs);
    if (partition) partition_block(inputs, terms, outputs);
    if (shared_name) outputs_text.replace(0, outputs_text.find('\n'), "OutputVariable: in0");
    return (shared_name ? std::string(shared_name_mark) + "\n" : "") + engine +
           (outputs_first_ ? outputs_text + inputs_text : inputs_text + outputs_text) + out_;
  }

 private:
  enum class Family { mamdani, takagi_sugeno, tsukamoto };

  int between(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double real(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  template <class T>
  const T& one_of(const std::vector<T>& items) { return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(rng_)]; }
  static std::string num(double x) { return fmt::format("{:.4f}", x); }

  std::vector<double> sorted(int n, double low, double high) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(std::round(real(low, high) * 1e4) / 1e4);
    std::sort(v.begin(), v.end());
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v[i] <= v[i - 1]) v[i] = v[i - 1] + 0.01;
    return v;
  }

  /// A fuzzy set over [low, high] of a random class (not Constant, Linear, Function).
  std::string shape(double low, double high) {
    const double w = high - low, a = low - 0.1 * w, b = high + 0.1 * w;
    const std::string height = chance(0.2) ? " " + num(real(0.3, 1.0)) : "";
    const auto join = [&](const std::vector<double>& v) {
      std::string s;
      for (const double x : v) s += fmt::format(" {:.4f}", x);
      return s;
    };
    switch (between(0, 17)) {
      case 0: {
        auto v = join(sorted(3, a, b));
        if (chance(0.1)) v = " -inf" + join(sorted(2, a, b));
        if (chance(0.1)) v = join(sorted(2, a, b)) + " inf";
        return "Triangle" + v + height;
      }
      case 1: {
        auto v = join(sorted(4, a, b));
        if (chance(0.1)) v = " -inf" + join(sorted(3, a, b));
        if (chance(0.1)) v = join(sorted(3, a, b)) + " inf";
        return "Trapezoid" + v + height;
      }
      case 2: return "Rectangle" + join(sorted(2, a, b)) + height;
      case 3: {
        auto v = sorted(2, a, b);
        if (chance(0.5)) std::swap(v[0], v[1]);
        return "Ramp" + join(v) + height;
      }
      case 4: {
        const auto x = sorted(between(2, 5), a, b);
        std::string s = "Discrete";
        for (const double xi : x) s += " " + num(xi) + " " + num(real(0, 1));
        return s + height;
      }
      case 5: return fmt::format("Bell {} {} {}{}", num(real(low, high)), num(real(0.05, 0.5) * w), num(real(0.5, 4)), height);
      case 6: return fmt::format("Binary {} {}{}", num(real(low, high)), chance(0.5) ? "inf" : "-inf", height);
      case 7: {
        auto v = sorted(2, a, b);
        if (chance(0.5)) std::swap(v[0], v[1]);
        return "Concave" + join(v) + height;
      }
      case 8: return fmt::format("Cosine {} {}{}", num(real(low, high)), num(real(0.1, 0.8) * w), height);
      case 9: return fmt::format("Gaussian {} {}{}", num(real(low, high)), num(real(0.05, 0.4) * w), height);
      case 10: {
        const auto m = sorted(2, low, high);
        return fmt::format("GaussianProduct {} {} {} {}{}", num(m[0]), num(real(0.05, 0.3) * w), num(m[1]), num(real(0.05, 0.3) * w), height);
      }
      case 11: return "PiShape" + join(sorted(4, a, b)) + height;
      case 12: return "SShape" + join(sorted(2, a, b)) + height;
      case 13: return "ZShape" + join(sorted(2, a, b)) + height;
      case 14: return fmt::format("Sigmoid {} {}{}", num(real(low, high)), num((chance(0.5) ? 1 : -1) * real(2, 30) / w), height);
      case 15: {
        const auto m = sorted(2, low, high);
        return fmt::format("SigmoidDifference {} {} {} {}{}", num(m[0]), num(real(2, 30) / w), num(real(2, 30) / w), num(m[1]), height);
      }
      case 16: {
        const auto m = sorted(2, low, high);
        return fmt::format("SigmoidProduct {} {} {} {}{}", num(m[0]), num(real(2, 30) / w), num(-real(2, 30) / w), num(m[1]), height);
      }
      default: return fmt::format("Spike {} {}{}", num(real(low, high)), num(real(0.1, 1) * w), height);
    }
  }

  /// An output's default: NaN, a number in its range, or (as fuzzylite allows) infinite.
  std::string default_value(double low, double high) {
    if (chance(0.5)) return "nan";
    if (chance(0.1)) return chance(0.5) ? "inf" : "-inf";
    return num(real(low, high));
  }

  /// A monotonic set, for Tsukamoto.
  std::string monotonic(double low, double high) {
    const double w = high - low;
    auto v = sorted(2, low, high);
    switch (between(0, 4)) {
      case 0:
        if (chance(0.5)) std::swap(v[0], v[1]);
        return fmt::format("Ramp {} {}", num(v[0]), num(v[1]));
      case 1: return fmt::format("Sigmoid {} {}", num(real(low, high)), num((chance(0.5) ? 1 : -1) * real(5, 30) / w));
      case 2: return fmt::format("SShape {} {}", num(v[0]), num(v[1]));
      case 3: return fmt::format("ZShape {} {}", num(v[0]), num(v[1]));
      default:
        if (chance(0.5)) std::swap(v[0], v[1]);
        return fmt::format("Concave {} {}", num(v[0]), num(v[1]));
    }
  }

  /// Input i; when the outputs come first, its t1 may be a Function of one of them.
  void input(int i, int outputs) {
    const double low = std::round(real(-5, 0) * 100) / 100, high = low + std::round(real(1, 10) * 100) / 100;
    ranges_.push_back({low, high});
    out_ += fmt::format("InputVariable: in{}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n", i, chance(0.9) ? "true" : "false",
                        num(low), num(high), chance(0.3) ? "true" : "false");
    const int terms = between(2, 5);
    const bool reads_output = outputs_first_ && std::bernoulli_distribution(0.5)(rare_rng_);
    for (int t = 0; t < terms; ++t)
      out_ += fmt::format("  term: t{} {}\n", t,
                          t == 1 && reads_output ? fmt::format("Function min(1, fabs(out{} * 0.25 - x))", between(0, outputs - 1)) : shape(low, high));
  }

  /// Input i: triangles or trapezoids each overlapping only the next (the first may open to
  /// -inf, the last to inf). Returns how many.
  int partition_input(int i) {
    const double low = std::round(real(-5, 0) * 100) / 100, high = low + std::round(real(1, 10) * 100) / 100, w = high - low;
    out_ += fmt::format("InputVariable: in{}\n  enabled: true\n  range: {} {}\n  lock-range: {}\n", i, num(low), num(high), chance(0.3) ? "true" : "false");
    const int terms = between(2, 6);
    const bool triangles = chance(0.5);
    const std::vector<double> p = sorted(triangles ? terms + 2 : 2 * terms + 2, low - 0.1 * w, high + 0.1 * w);
    const bool open_left = chance(0.3), open_right = chance(0.3);
    for (int t = 0; t < terms; ++t) {
      std::vector<std::string> v;
      for (int k = 0; k < (triangles ? 3 : 4); ++k) v.push_back(num(p[static_cast<std::size_t>(triangles ? t + k : 2 * t + k)]));
      if (t == 0 && open_left) v[0] = "-inf", v[1] = triangles ? v[1] : "-inf";
      if (t == terms - 1 && open_right) v.back() = "inf", v[v.size() - 2] = triangles ? v[v.size() - 2] : "inf";
      out_ += fmt::format("  term: t{} {} {}{}\n", t, triangles ? "Triangle" : "Trapezoid", fmt::join(v, " "), chance(0.2) ? " " + num(real(0.3, 1.0)) : "");
    }
    return terms;
  }

  /// Output o, a weighted average of Constant terms or of Linear ones over the inputs.
  void partition_output(int o, int inputs) {
    families_.push_back(Family::takagi_sugeno);
    const double low = std::round(real(-3, 2) * 100) / 100, high = low + std::round(real(1, 6) * 100) / 100;
    out_ += fmt::format("OutputVariable: out{}\n  enabled: true\n  range: {} {}\n  lock-range: {}\n  aggregation: none\n"
                        "  defuzzifier: WeightedAverage {}\n  default: {}\n  lock-previous: {}\n",
                        o, num(low), num(high), chance(0.3) ? "true" : "false", chance(0.5) ? "TakagiSugeno" : "Automatic",
                        default_value(low, high), chance(0.3) ? "true" : "false");
    const bool linear = chance(0.5);
    const int coefficients = inputs + between(0, 1);
    for (int t = 0, terms = between(2, 4); t < terms; ++t) {
      std::string term = linear ? "Linear" : "Constant " + num(real(low, high));
      for (int k = 0; linear && k < coefficients; ++k) term += fmt::format(" {:.4f}", real(-2, 2));
      out_ += fmt::format("  term: t{} {}\n", t, term);
    }
  }

  /// A rule for each term of input i, in an order of its own, concluding output o.
  void partition_block(int i, int terms, int o) {
    out_ += "RuleBlock: partition\n  enabled: true\n  conjunction: none\n  disjunction: none\n  implication: none\n  activation: General\n";
    std::vector<int> order(static_cast<std::size_t>(terms));
    for (int t = 0; t < terms; ++t) order[static_cast<std::size_t>(t)] = t;
    std::shuffle(order.begin(), order.end(), rng_);
    for (const int t : order) out_ += fmt::format("  rule: if in{} is t{} then out{} is t{}\n", i, t, o, between(0, 1));
  }

  /// A formula of x and the variables read before output `output`'s terms: the inputs
  /// (constants in their place when the outputs come first) and the outputs before it.
  std::string formula(int inputs, int output) {
    std::string a = fmt::format("in{}", between(0, inputs - 1)), b = fmt::format("in{}", between(0, inputs - 1));
    if (outputs_first_) a = "0.75", b = "1.5";
    std::vector<std::string> forms{
        fmt::format("x * 0.5 + {}", a),
        fmt::format("sin({}) + cos(x)", a),
        fmt::format("max({}, {}) - 0.25 * x", a, b),
        fmt::format("{} ^ 2 / (1 + fabs({}))", a, b),
        fmt::format("~{} + 3 * x", a),
        fmt::format("sqrt(fabs({})) * x - {} % 2", a, b),
        fmt::format("gt({}, 0.5) + le(x, 0.2) * exp({} / 10)", a, b),
        fmt::format("2 ^ 3 ^ 0.5 - {} - {} - x", a, b),
    };
    if (output > 0) forms.push_back(fmt::format("out{} * 0.5 + x", between(0, output - 1)));
    return one_of(forms);
  }

  void output(int o, int inputs) {
    const Family family = one_of(std::vector{Family::mamdani, Family::takagi_sugeno, Family::tsukamoto});
    families_.push_back(family);
    const double low = std::round(real(-3, 2) * 100) / 100, high = low + std::round(real(1, 6) * 100) / 100;
    std::string aggregation = "none", defuzzifier;
    if (family == Family::mamdani) {
      aggregation = one_of(std::vector<std::string>{"Maximum", "AlgebraicSum", "BoundedSum", "DrasticSum", "EinsteinSum", "HamacherSum",
                                                    "NilpotentMaximum", "NormalizedSum", "UnboundedSum"});
      defuzzifier = fmt::format("{} {}", one_of(std::vector<std::string>{"Centroid", "Bisector", "SmallestOfMaximum", "LargestOfMaximum", "MeanOfMaximum"}),
                                between(20, 300));
    } else {
      if (chance(0.3)) aggregation = one_of(std::vector<std::string>{"Maximum", "AlgebraicSum", "UnboundedSum"});
      const std::string type = family == Family::tsukamoto ? one_of(std::vector<std::string>{"Tsukamoto", "Automatic"})
                                                           : one_of(std::vector<std::string>{"TakagiSugeno", "Automatic"});
      defuzzifier = fmt::format("{} {}", chance(0.7) ? "WeightedAverage" : "WeightedSum", type);
    }
    out_ += fmt::format("OutputVariable: out{}\n  enabled: {}\n  range: {} {}\n  lock-range: {}\n  aggregation: {}\n  defuzzifier: {}\n"
                        "  default: {}\n  lock-previous: {}\n",
                        o, chance(0.9) ? "true" : "false", num(low), num(high), chance(0.3) ? "true" : "false", aggregation, defuzzifier,
                        default_value(low, high), chance(0.3) ? "true" : "false");
    const int terms = between(2, 4);
    for (int t = 0; t < terms; ++t) {
      std::string term;
      if (family == Family::mamdani) term = shape(low, high);
      else if (family == Family::tsukamoto) term = chance(0.15) ? shape(low, high) : monotonic(low, high);  // fuzzylite reads the rest at the degree
      else {
        switch (between(0, 2)) {
          case 0: term = "Constant " + num(real(low, high)); break;
          case 1: {
            term = "Linear";
            const int n = inputs + between(-1, 1);
            for (int k = 0; k < std::max(n, 0); ++k) term += fmt::format(" {:.4f}", real(-2, 2));
            break;
          }
          default: term = "Function " + formula(inputs, o);
        }
      }
      out_ += fmt::format("  term: t{} {}\n", t, term);
    }
  }

  std::string proposition(int inputs, int outputs, bool chained) {
    std::string p;
    if (chained && chance(0.2)) p = fmt::format("out{} is ", between(0, outputs - 1));
    else p = fmt::format("in{} is ", between(0, inputs - 1));
    const int hedges = chance(0.4) ? between(1, 2) : 0;
    for (int h = 0; h < hedges; ++h) p += one_of(std::vector<std::string>{"not", "very", "somewhat", "extremely", "seldom"}) + " ";
    // every variable here has t0 and t1
    return p + (chance(0.05) ? "any" : fmt::format("t{}", between(0, 1)));
  }

  std::string condition(int inputs, int outputs, bool chained, int depth) {
    if (depth == 0 || chance(0.3)) return proposition(inputs, outputs, chained);
    if (chance(0.4)) {  // a flat run: and binds tighter than or, both group to the left
      std::string s = proposition(inputs, outputs, chained);
      for (int k = between(1, 3); k > 0; --k) s += (chance(0.5) ? " and " : " or ") + proposition(inputs, outputs, chained);
      return s;
    }
    return fmt::format("({}) {} ({})", condition(inputs, outputs, chained, depth - 1), chance(0.5) ? "and" : "or",
                       condition(inputs, outputs, chained, depth - 1));
  }

  void block(int b, int inputs, int outputs) {
    const std::vector<std::string> tnorms{"Minimum", "AlgebraicProduct", "BoundedDifference", "DrasticProduct", "EinsteinProduct",
                                          "HamacherProduct", "NilpotentMinimum"};
    const std::vector<std::string> snorms{"Maximum", "AlgebraicSum", "BoundedSum", "DrasticSum", "EinsteinSum", "HamacherSum",
                                          "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};
    const std::vector<std::string> activations{"General", fmt::format("First {} {}", between(1, 3), num(real(0, 0.5))),
                                               fmt::format("Last {} {}", between(1, 3), num(real(0, 0.5))),
                                               fmt::format("Highest {}", between(1, 3)), fmt::format("Lowest {}", between(1, 3)),
                                               "Proportional",
                                               fmt::format("Threshold {} {}", one_of(std::vector<std::string>{"<", "<=", "==", "!=", ">=", ">"}),
                                                           num(real(0, 0.6)))};
    out_ += fmt::format("RuleBlock: block{}\n  enabled: {}\n  conjunction: {}\n  disjunction: {}\n  implication: {}\n  activation: {}\n", b,
                        b == 0 || chance(0.9) ? "true" : "false", one_of(tnorms), one_of(snorms), one_of(tnorms), one_of(activations));
    const int rules = between(2, 8);
    for (int r = 0; r < rules; ++r) {
      std::string rule = "if " + condition(inputs, outputs, true, 2) + " then ";
      const int first = between(0, outputs - 1);
      rule += fmt::format("out{} is {}t{}", first, chance(0.2) ? one_of(std::vector<std::string>{"very ", "somewhat ", "not "}) : "", between(0, 1));
      if (outputs > 1 && chance(0.4)) rule += fmt::format(" and out{} is t{}", (first + 1) % outputs, between(0, 1));
      if (chance(0.3)) rule += " with " + num(real(0.1, 1.0));
      out_ += "  rule: " + rule + "\n";
    }
  }

  std::mt19937 rng_;
  std::mt19937 rare_rng_;
  bool rare_ = false;
  bool outputs_first_ = false;
  std::string out_;
  std::vector<std::pair<double, double>> ranges_;
  std::vector<Family> families_;
};

}  // namespace conformance
