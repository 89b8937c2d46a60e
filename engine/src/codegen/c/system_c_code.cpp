#include "c/system_c_code.hpp"

#include "common/system_code.hpp"

#include <fmt/format.h>

#include <array>
#include <regex>

namespace fuzzy::system_code {
namespace {

// Each term as system_specs.cpp computes it, its tests from last to first as selects: the
// value of the last case, then each earlier case's over it. Branches on the term's numbers
// (a, c == +-INFINITY) are on constants, folded once the function is inlined.
constexpr std::array terms{
    CFunction{"Bell", R"(P_INLINE_ P_scalar P_bell_(P_scalar x, P_scalar center, P_scalar width, P_scalar slope, P_scalar h) {
  const P_scalar r = h * (1.0 / (1.0 + pow(fabs((x - center) / width), 2.0 * slope)));
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"Binary", R"(P_INLINE_ P_scalar P_binary_(P_scalar x, P_scalar start, P_scalar direction, P_scalar h) {
  const int one = ((direction > start) & P_ge_(x, start)) | ((direction < start) & P_le_(x, start));
  return P_pick_(x != x, NAN, P_pick_(one, h * 1.0, h * 0.0));
})"},
    CFunction{"Concave", R"(P_INLINE_ P_scalar P_concave_(P_scalar x, P_scalar i, P_scalar e, P_scalar h) {
  P_scalar r = h * 1.0;
  if (P_le_(i, e)) r = P_pick_(P_lt_(x, e), h * (e - i) / (2.0 * e - i - x), r);
  else r = P_pick_(P_gt_(x, e), h * (i - e) / (i - 2.0 * e + x), r);
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"Cosine", R"(P_INLINE_ P_scalar P_cosine_(P_scalar x, P_scalar center, P_scalar width, P_scalar h) {
  const P_scalar r = h * (0.5 * (1.0 + cos(2.0 / width * P_PI_ * (x - center))));
  const int outside = P_lt_(x, center - 0.5 * width) | P_gt_(x, center + 0.5 * width);
  return P_pick_(x != x, NAN, P_pick_(outside, h * 0.0, r));
})"},
    // lower and upper count the xs below x and those not above it: std::lower_bound and
    // upper_bound on the ascending xs (the writer checks their order), as fuzzylite searches.
    CFunction{"Discrete", R"(P_INLINE_ P_scalar P_discrete_(P_scalar x, const P_scalar* xs, const P_scalar* ys, int n, P_scalar h) {
  int lower = 0, upper = 0, i;
  for (i = 0; i < n; ++i) {
    lower += xs[i] < x;
    upper += !(x < xs[i]);
  }
  {
    const int at = P_choose_(lower < n, lower, n - 1), below = P_choose_(lower > 0, lower - 1, 0), above = P_choose_(upper < n, upper, n - 1);
    P_scalar r = h * ((ys[above] - ys[below]) / (xs[above] - xs[below]) * (x - xs[below]) + ys[below]);
    r = P_pick_(P_eq_(x, xs[at]), h * ys[at], r);
    r = P_pick_(P_ge_(x, xs[n - 1]), h * ys[n - 1], r);
    r = P_pick_(P_le_(x, xs[0]), h * ys[0], r);
    return P_pick_(x != x, NAN, r);
  }
})"},
    CFunction{"Gaussian", R"(P_INLINE_ P_scalar P_gaussian_(P_scalar x, P_scalar mean, P_scalar sd, P_scalar h) {
  const P_scalar r = h * exp((-(x - mean) * (x - mean)) / (2.0 * sd * sd));
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"GaussianProduct", R"(P_INLINE_ P_scalar P_gaussianproduct_(P_scalar x, P_scalar mean_a, P_scalar sd_a, P_scalar mean_b, P_scalar sd_b, P_scalar h) {
  const P_scalar a = P_pick_(P_lt_(x, mean_a), exp((-(x - mean_a) * (x - mean_a)) / (2.0 * sd_a * sd_a)), 1.0);
  const P_scalar b = P_pick_(P_gt_(x, mean_b), exp((-(x - mean_b) * (x - mean_b)) / (2.0 * sd_b * sd_b)), 1.0);
  return P_pick_(x != x, NAN, h * a * b);
})"},
    CFunction{"PiShape", R"(P_INLINE_ P_scalar P_pishape_(P_scalar x, P_scalar bottom_left, P_scalar top_left, P_scalar top_right, P_scalar bottom_right, P_scalar h) {
  const P_scalar r = h * P_s_curve_(x, bottom_left, top_left) * P_z_curve_(x, top_right, bottom_right);
  return P_pick_(x != x, NAN, r);
})", "curves"},
    CFunction{"Ramp", R"(P_INLINE_ P_scalar P_ramp_(P_scalar x, P_scalar start, P_scalar end, P_scalar h) {
  P_scalar r = h * 0.0;
  if (P_lt_(start, end))
    r = P_pick_(P_le_(x, start), h * 0.0, P_pick_(P_ge_(x, end), h * 1.0, h * (x - start) / (end - start)));
  else if (!P_eq_(start, end))
    r = P_pick_(P_ge_(x, start), h * 0.0, P_pick_(P_le_(x, end), h * 1.0, h * (start - x) / (start - end)));
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"Rectangle", R"(P_INLINE_ P_scalar P_rectangle_(P_scalar x, P_scalar start, P_scalar end, P_scalar h) {
  return P_pick_(x != x, NAN, P_pick_(P_ge_(x, start) & P_le_(x, end), h * 1.0, h * 0.0));
})"},
    CFunction{"SShape", R"(P_INLINE_ P_scalar P_sshape_(P_scalar x, P_scalar start, P_scalar end, P_scalar h) {
  return P_pick_(x != x, NAN, h * P_s_curve_(x, start, end));
})", "curves"},
    CFunction{"Sigmoid", R"(P_INLINE_ P_scalar P_sigmoid_(P_scalar x, P_scalar inflection, P_scalar slope, P_scalar h) {
  const P_scalar r = h * 1.0 / (1.0 + exp(-slope * (x - inflection)));
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"SigmoidDifference", R"(P_INLINE_ P_scalar P_sigmoiddifference_(P_scalar x, P_scalar left, P_scalar rising, P_scalar falling, P_scalar right, P_scalar h) {
  const P_scalar a = 1.0 / (1.0 + exp(-rising * (x - left)));
  const P_scalar b = 1.0 / (1.0 + exp(-falling * (x - right)));
  return P_pick_(x != x, NAN, h * fabs(a - b));
})"},
    CFunction{"SigmoidProduct", R"(P_INLINE_ P_scalar P_sigmoidproduct_(P_scalar x, P_scalar left, P_scalar rising, P_scalar falling, P_scalar right, P_scalar h) {
  const P_scalar a = 1.0 + exp(-rising * (x - left));
  const P_scalar b = 1.0 + exp(-falling * (x - right));
  return P_pick_(x != x, NAN, h * 1.0 / (a * b));
})"},
    CFunction{"Spike", R"(P_INLINE_ P_scalar P_spike_(P_scalar x, P_scalar center, P_scalar width, P_scalar h) {
  return P_pick_(x != x, NAN, h * exp(-fabs(10.0 / width * (x - center))));
})"},
    CFunction{"Trapezoid", R"(P_INLINE_ P_scalar P_trapezoid_(P_scalar x, P_scalar a, P_scalar b, P_scalar c, P_scalar d, P_scalar h) {
  const P_scalar rise = a == -INFINITY ? h * 1.0 : h * P_min_skip_nan_(1.0, (x - a) / (b - a));
  P_scalar r = d == INFINITY ? h * 1.0 : h * 0.0;
  r = P_pick_(P_lt_(x, d), d == INFINITY ? h * 1.0 : h * (d - x) / (d - c), r);
  r = P_pick_(P_le_(x, c), h * 1.0, r);
  r = P_pick_(P_lt_(x, b), rise, r);
  r = P_pick_(P_lt_(x, a) | P_gt_(x, d), h * 0.0, r);
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"Triangle", R"(P_INLINE_ P_scalar P_triangle_(P_scalar x, P_scalar a, P_scalar b, P_scalar c, P_scalar h) {
  const P_scalar rise = a == -INFINITY ? h * 1.0 : h * (x - a) / (b - a);
  P_scalar r = P_pick_(P_lt_(x, b), rise, c == INFINITY ? h * 1.0 : h * (c - x) / (c - b));
  r = P_pick_(P_eq_(x, b), h * 1.0, r);
  r = P_pick_(P_lt_(x, a) | P_gt_(x, c), h * 0.0, r);
  return P_pick_(x != x, NAN, r);
})"},
    CFunction{"ZShape", R"(P_INLINE_ P_scalar P_zshape_(P_scalar x, P_scalar start, P_scalar end, P_scalar h) {
  return P_pick_(x != x, NAN, h * P_z_curve_(x, start, end));
})", "curves"},
};

/// The SShape's and ZShape's halves; fuzzylite's pow(q, 2) is q * q, as its compiler makes it.
constexpr std::string_view curves = R"(P_INLINE_ P_scalar P_s_curve_(P_scalar x, P_scalar start, P_scalar end) {
  const P_scalar p = (x - start) / (end - start), q = (x - end) / (end - start);
  P_scalar r = P_pick_(P_lt_(x, end), 1.0 - 2.0 * (q * q), 1.0);
  r = P_pick_(P_le_(x, 0.5 * (start + end)), 2.0 * (p * p), r);
  return P_pick_(P_le_(x, start), 0.0, r);
}
P_INLINE_ P_scalar P_z_curve_(P_scalar x, P_scalar start, P_scalar end) {
  const P_scalar p = (x - start) / (end - start), q = (x - end) / (end - start);
  P_scalar r = P_pick_(P_lt_(x, end), 2.0 * (q * q), 0.0);
  r = P_pick_(P_le_(x, 0.5 * (start + end)), 1.0 - 2.0 * (p * p), r);
  return P_pick_(P_le_(x, start), 1.0, r);
})";

constexpr std::array inverses{
    CFunction{"Concave", R"(P_INLINE_ P_scalar P_concave_inverse_(P_scalar w, P_scalar i, P_scalar e, P_scalar h, P_scalar low, P_scalar high) {
  (void)low, (void)high;
  return (i - e) / P_concave_(w, i, e, h) + 2 * e - i;
})", "Concave"},
    CFunction{"Ramp", R"(P_INLINE_ P_scalar P_ramp_inverse_(P_scalar w, P_scalar start, P_scalar end, P_scalar h, P_scalar low, P_scalar high) {
  (void)h, (void)low, (void)high;
  return (end - start) / (1.0 - 0.0) * (w - 0.0) + start;
})"},
    CFunction{"SShape", R"(P_INLINE_ P_scalar P_sshape_inverse_(P_scalar w, P_scalar start, P_scalar end, P_scalar h, P_scalar low, P_scalar high) {
  const P_scalar difference = end - start;
  const P_scalar a = start + sqrt(0.5 * w * difference * difference);
  const P_scalar b = end + sqrt(-0.5 * (w - 1.0) * difference * difference);
  (void)low, (void)high;
  return P_pick_(fabs(w - P_sshape_(a, start, end, h)) < fabs(w - P_sshape_(b, start, end, h)), a, b);
})", "SShape"},
    CFunction{"Sigmoid", R"(P_INLINE_ P_scalar P_sigmoid_inverse_(P_scalar w, P_scalar inflection, P_scalar slope, P_scalar h, P_scalar low, P_scalar high) {
  const int rising = P_ge_(slope, 0.0);
  (void)h;
  return P_pick_(P_eq_(w, 1.0), P_pick_(rising, high, low), P_pick_(P_eq_(w, 0.0), P_pick_(rising, low, high), inflection + (log(1.0 / w - 1.0) / -slope)));
})"},
    CFunction{"ZShape", R"(P_INLINE_ P_scalar P_zshape_inverse_(P_scalar w, P_scalar start, P_scalar end, P_scalar h, P_scalar low, P_scalar high) {
  const P_scalar difference = end - start;
  const P_scalar a = start + sqrt(-0.5 * (w - 1.0) * difference * difference);
  const P_scalar b = end + sqrt(0.5 * w * difference * difference);
  (void)low, (void)high;
  return P_pick_(fabs(w - P_zshape_(a, start, end, h)) < fabs(w - P_zshape_(b, start, end, h)), a, b);
})", "ZShape"},
};

// fuzzylite's integral defuzzifiers over its samples x[i] (its low + (i + 0.5) dx), in
// system_specs.cpp's order of operations; a data-dependent test is a select, so every one
// loops over all its samples.
constexpr std::array integral_defuzzifiers{
    CFunction{"Bisector", R"(/* From both ends towards the middle, one sample at a time on the side with less area. */
P_INLINE_ P_scalar P_bisector_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  int left = 0, right = 0, k;
  P_scalar left_area = 0.0, right_area = 0.0, x_left = low, x_right = high;
  for (k = 0; k < n; ++k) {
    const int on_left = P_le_(left_area, right_area);
    x_left = P_pick_(on_left, x[left], x_left);
    left_area = P_pick_(on_left, left_area + mu[left], left_area);
    x_right = P_pick_(on_left, x_right, x[n + right]);
    right_area = P_pick_(on_left, right_area, right_area + mu[n + right]);
    left += on_left;
    right += !on_left;
  }
  return (left_area * x_right + right_area * x_left) / (left_area + right_area);
})"},
    CFunction{"Centroid", R"(P_INLINE_ P_scalar P_centroid_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar area = 0.0, moment = 0.0;
  int i;
  (void)low, (void)high;
  for (i = 0; i < n; ++i) {
    moment += mu[i] * x[i];
    area += mu[i];
  }
  return moment / area;
})"},
    CFunction{"LargestOfMaximum", R"(P_INLINE_ P_scalar P_largestofmaximum_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -1.0, x_largest = high;
  int i;
  (void)low;
  for (i = 0; i < n; ++i) {
    const int higher = P_ge_(mu[i], y_max);
    y_max = P_pick_(higher, mu[i], y_max);
    x_largest = P_pick_(higher, x[i], x_largest);
  }
  return x_largest;
})"},
    CFunction{"MeanOfMaximum", R"(/* The middle of the first plateau at the maximum. */
P_INLINE_ P_scalar P_meanofmaximum_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -1.0, x_smallest = low, x_largest = high;
  int same_plateau = 0, i;
  for (i = 0; i < n; ++i) {
    const int higher = P_gt_(mu[i], y_max), level = (!higher) & same_plateau & P_eq_(mu[i], y_max);
    const int lower = (!higher) & (!level) & P_lt_(mu[i], y_max);
    y_max = P_pick_(higher, mu[i], y_max);
    x_smallest = P_pick_(higher, x[i], x_smallest);
    x_largest = P_pick_(higher | level, x[i], x_largest);
    same_plateau = higher | ((!lower) & same_plateau);
  }
  return 0.5 * (x_largest + x_smallest);
})"},
    CFunction{"SmallestOfMaximum", R"(P_INLINE_ P_scalar P_smallestofmaximum_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -1.0, x_smallest = low;
  int i;
  (void)high;
  for (i = 0; i < n; ++i) {
    const int higher = P_gt_(mu[i], y_max);
    x_smallest = P_pick_(higher, x[i], x_smallest);
    y_max = P_pick_(higher, mu[i], y_max);
  }
  return x_smallest;
})"},
};

// MATLAB's over its points x[i] (low + (high - low) / (n - 1) i, both ends included).
constexpr std::array fis_defuzzifiers{
    CFunction{"centroid", R"(P_INLINE_ P_scalar P_fis_centroid_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar area = 0.0, moment = 0.0;
  int i;
  for (i = 0; i < n; ++i) {
    area += mu[i];
    moment += mu[i] * x[i];
  }
  return P_pick_(area == 0.0, (low + high) / 2, moment / area);
})"},
    CFunction{"bisector", R"(/* The first point at which the running sum reaches half the total. */
P_INLINE_ P_scalar P_fis_bisector_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar area = 0.0, running = 0.0;
  int i, found = n;
  (void)x;
  for (i = 0; i < n; ++i) area += mu[i];
  for (i = 0; i < n; ++i) {
    running += mu[i];
    found = P_choose_((found == n) & (running >= area / 2), i, found);
  }
  return P_pick_(area == 0.0, (low + high) / 2, low + (high - low) / (n - 1) * found);
})"},
    CFunction{"mom", R"(/* The mean index of every point at the maximum, wherever they are. */
P_INLINE_ P_scalar P_fis_mom_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -INFINITY, sum = 0.0;
  int i, count = 0;
  (void)x;
  for (i = 0; i < n; ++i) y_max = P_pick_(y_max < mu[i], mu[i], y_max);
  for (i = 0; i < n; ++i) {
    sum = P_pick_(mu[i] == y_max, sum + (P_scalar)i, sum);
    count += mu[i] == y_max;
  }
  return low + (high - low) / (n - 1) * sum / count;
})"},
    CFunction{"som", R"(/* The maximum smallest in magnitude, the first on a tie, from 2^31 - 1 as MATLAB's code. */
P_INLINE_ P_scalar P_fis_som_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -INFINITY, best = 2147483647.0;
  int i, index = 0;
  for (i = 0; i < n; ++i) y_max = P_pick_(y_max < mu[i], mu[i], y_max);
  for (i = 0; i < n; ++i) {
    const int better = (mu[i] == y_max) & (best > fabs(x[i]));
    best = P_pick_(better, fabs(x[i]), best);
    index = P_choose_(better, i, index);
  }
  return low + (high - low) / (n - 1) * index;
})"},
    CFunction{"lom", R"(/* The maximum largest in magnitude, the first on a tie, from -(2^31 - 1) as MATLAB's code. */
P_INLINE_ P_scalar P_fis_lom_(const P_scalar* mu, const P_scalar* x, int n, P_scalar low, P_scalar high) {
  P_scalar y_max = -INFINITY, best = -2147483647.0;
  int i, index = 0;
  for (i = 0; i < n; ++i) y_max = P_pick_(y_max < mu[i], mu[i], y_max);
  for (i = 0; i < n; ++i) {
    const int better = (mu[i] == y_max) & (best < fabs(x[i]));
    best = P_pick_(better, fabs(x[i]), best);
    index = P_choose_(better, i, index);
  }
  return low + (high - low) / (n - 1) * index;
})"},
};

/// fuzzylite's Highest (greatest first) and Lowest: the rules that fire (degree > 0 by the
/// tolerance) pushed in rule order onto libstdc++'s std::priority_queue and popped, its
/// push_heap and pop_heap written out, so that equal degrees come out in the order that heap
/// gives them. place[r]: the pop (0 first) at which rule r triggers, n where it does not.
constexpr std::string_view ranking = R"(P_INLINE_ int P_below_(const P_scalar* degree, int greatest, int a, int b) {
  return greatest ? degree[a] < degree[b] : degree[a] > degree[b];
}
P_INLINE_ int P_sift_up_(const P_scalar* degree, int greatest, int* heap, int hole, int value) {
  int parent = (hole - 1) / 2;
  while (hole > 0 && P_below_(degree, greatest, heap[parent], value)) {
    heap[hole] = heap[parent];
    hole = parent;
    parent = (hole - 1) / 2;
  }
  return hole;
}
P_INLINE_ void P_rank_(const P_scalar* degree, int n, int greatest, int* heap, P_scalar* place) {
  int size = 0, r, k;
  for (r = 0; r < n; ++r) {
    place[r] = (P_scalar)n;
    if (P_gt_(degree[r], 0.0)) {
      heap[P_sift_up_(degree, greatest, heap, size, r)] = r;
      ++size;
    }
  }
  for (k = 0; size > 0; ++k, --size) {
    const int len = size - 1, value = heap[len];
    int hole = 0, second = 0;
    place[heap[0]] = (P_scalar)k;
    if (len == 0) continue;
    while (second < (len - 1) / 2) {
      second = 2 * (second + 1);
      if (P_below_(degree, greatest, heap[second], heap[second - 1])) --second;
      heap[hole] = heap[second];
      hole = second;
    }
    if ((len & 1) == 0 && second == (len - 2) / 2) {
      second = 2 * (second + 1);
      heap[hole] = heap[second - 1];
      hole = second - 1;
    }
    heap[P_sift_up_(degree, greatest, heap, hole, value)] = value;
  }
})";

template <class List>
std::optional<CFunction> find(const List& list, std::string_view keyword) {
  for (const auto& entry : list)
    if (entry.keyword == keyword) return entry;
  return std::nullopt;
}

/// The C library's functions the header calls directly: exact, so that a compiler folding a
/// call it knows the arguments of gives the C library's bits.
constexpr std::string_view exact_libm = "ceil|fabs|floor|fmod|sqrt";
/// Those it calls through P_NAME_, whose arguments pass a volatile: fuzzylite calls them at run
/// time, and a compiler would fold a call whose arguments it knows, pow(x, 2.0) into x * x
/// (the C library's pow differs from that in about 1 in 1,200 random x).
constexpr std::string_view hidden_libm = "acos|acosh|asin|asinh|atan|atan2|atanh|cos|cosh|exp|log|log10|log1p|pow|sin|sinh|tan|tanh";

}  // namespace

std::optional<CFunction> c_term_code(std::string_view keyword) {
  if (keyword == "curves") return CFunction{"curves", curves};
  if (keyword == "ranking") return CFunction{"ranking", ranking};
  return find(terms, keyword);
}
std::optional<CFunction> c_inverse_code(std::string_view keyword) { return find(inverses, keyword); }
std::optional<CFunction> c_defuzzifier_code(Defuzzifier::Family family, std::string_view keyword) {
  return family == Defuzzifier::Family::fis ? find(fis_defuzzifiers, keyword) : find(integral_defuzzifiers, keyword);
}

std::string c_support(double tolerance, bool single) {
  const std::string near = tolerance > 0 ? " | (fabs(a - b) < P_TOLERANCE_)" : "";
  // Masks are ints (0 or 1) combined with & and |, never && and ||: no test jumps over another.
  return fmt::format(R"(/* fuzzylite's comparisons through its tolerance (MATLAB's: exact), NaN equal to NaN only. */
P_INLINE_ int P_eq_(P_scalar a, P_scalar b) {{ return (a == b){} | ((a != a) & (b != b)); }}
P_INLINE_ int P_lt_(P_scalar a, P_scalar b) {{ return (!P_eq_(a, b)) & (a < b); }}
P_INLINE_ int P_le_(P_scalar a, P_scalar b) {{ return P_eq_(a, b) | (a < b); }}
P_INLINE_ int P_gt_(P_scalar a, P_scalar b) {{ return (!P_eq_(a, b)) & (a > b); }}
P_INLINE_ int P_ge_(P_scalar a, P_scalar b) {{ return P_eq_(a, b) | (a > b); }}
P_INLINE_ int P_isnan_(P_scalar a) {{ return a != a; }}
P_INLINE_ int P_isfinite_(P_scalar a) {{ return a - a == 0.0; }}
P_INLINE_ int P_both_(int a, int b) {{ return a & b; }}
P_INLINE_ int P_either_(int a, int b) {{ return a | b; }}
P_INLINE_ int P_negate_(int a) {{ return !a; }}
/* a where the mask m holds, else b, both computed: under GCC and clang a blend of vectors
 * (their extension; the value in the first lane), which they do not turn into jumps. Of 16
 * bytes where the target has such registers (a vector of one lane they make a scalar on x86,
 * and then may jump), of one lane elsewhere (on Cortex-M a 16-byte vector is emulated, in
 * half again as much code); ?: without GCC's extensions. */
#if defined(__GNUC__)
#if defined(__SSE2__) || defined(__ARM_NEON)
#define P_LANE_BYTES_ 16
#else
#define P_LANE_BYTES_ sizeof(P_scalar)
#endif
typedef P_scalar P_lane_ __attribute__((vector_size(P_LANE_BYTES_)));
typedef {} P_bits_ __attribute__((vector_size(P_LANE_BYTES_)));
P_INLINE_ P_scalar P_pick_(int m, P_scalar a, P_scalar b) {{
  const P_bits_ k = {{-({})(m != 0)}};
  const P_lane_ va = {{a}}, vb = {{b}};
  return ((P_lane_)(((P_bits_)va & k) | ((P_bits_)vb & ~k)))[0];
}}
#else
P_INLINE_ P_scalar P_pick_(int m, P_scalar a, P_scalar b) {{ return m ? a : b; }}
#endif
/* The same on ints (m 0 or 1). */
P_INLINE_ int P_choose_(int m, int a, int b) {{ return (a & -m) | (b & (m - 1)); }}
/* min and max that skip a NaN argument (fuzzylite's Op::min, Op::max). */
P_INLINE_ P_scalar P_min_skip_nan_(P_scalar a, P_scalar b) {{ return P_pick_(a != a, b, P_pick_(b != b, a, P_pick_(a < b, a, b))); }}
P_INLINE_ P_scalar P_max_skip_nan_(P_scalar a, P_scalar b) {{ return P_pick_(a != a, b, P_pick_(b != b, a, P_pick_(a > b, a, b))); }}
/* lock-range: the value within [low, high]. */
P_INLINE_ P_scalar P_lock_(P_scalar v, P_scalar low, P_scalar high) {{ return P_pick_(v > high, high, P_pick_(v < low, low, v)); }}
)",
                     near, single ? "int" : "long long", single ? "int" : "long long");
}

std::string c_spelling(std::string_view code, const std::string& prefix, bool single) {
  static const std::regex splat(R"(O::splat\()");
  static const std::regex exact_call(fmt::format(R"(O::({})\()", exact_libm));
  static const std::regex hidden_vocabulary(fmt::format(R"(O::({})\()", hidden_libm));
  static const std::regex hidden_call(fmt::format(R"((^|[^\w:])({})\()", hidden_libm));
  static const std::regex vocabulary(R"(O::(\w+)\()");
  static const std::regex prefixed(R"(\bP_)");
  static const std::regex float_libm(fmt::format(R"(\b({})\()", exact_libm));
  std::string text = std::regex_replace(std::string(code), splat, "(");
  text = std::regex_replace(text, exact_call, "$1(");
  text = std::regex_replace(text, hidden_vocabulary, "P_$1_(");
  text = std::regex_replace(text, hidden_call, "$1P_$2_(");
  text = std::regex_replace(text, vocabulary, "P_$1_(");
  text = std::regex_replace(text, prefixed, prefix + "_");
  if (single) text = std::regex_replace(text, float_libm, "$1f(");
  return text;
}

std::string c_libm_wrappers(const std::string& code, const std::string& prefix, bool single) {
  std::string out;
  for (std::size_t at = 0; at < hidden_libm.size();) {
    const std::size_t end = std::min(hidden_libm.find('|', at), hidden_libm.size());
    const std::string name(hidden_libm.substr(at, end - at));
    at = end + 1;
    if (code.find(fmt::format("{}_{}_(", prefix, name)) == std::string::npos) continue;
    const std::string s = prefix + "_scalar", f = single ? name + "f" : name;
    if (libm_code(name)->arity == 2)
      out += fmt::format("{0}_INLINE_ {1} {0}_{2}_({1} a, {1} b) {{\n  volatile {1} v = a, w = b;\n  return {3}(v, w);\n}}\n", prefix, s, name, f);
    else
      out += fmt::format("{0}_INLINE_ {1} {0}_{2}_({1} a) {{\n  volatile {1} v = a;\n  return {3}(v);\n}}\n", prefix, s, name, f);
  }
  return out;
}

}  // namespace fuzzy::system_code
