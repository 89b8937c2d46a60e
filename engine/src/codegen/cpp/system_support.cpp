// The support code a System header's evaluation runs on, in its detail::
// namespace: vector_ops (one lane or a vector of states: splats, masks, selects,
// the C library per lane, fuzzylite's comparisons through the tolerance) and the
// helpers of the terms, inverses and rankings the body calls. Written for
// double; the header writer rewrites it for float. What to write comes from
// the body, which the writer produces first.

#include "cpp/system_support.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/shortest.hpp"
#include "common/system_code.hpp"

namespace fuzzy::system_code {
namespace {

struct Text {
  std::string text;
  template <class... Args>
  void line(fmt::format_string<Args...> f, Args&&... args) {
    text += fmt::format(f, std::forward<Args>(args)...);
    text += '\n';
  }
};

/// fuzzylite's comparisons through the tolerance, each in the fewest operations that give
/// the same answer as fuzzy::Tolerance for every pair of doubles. With a tolerance e > 0:
/// gt(a, b) = !eq(a, b) && a > b holds exactly when fl(a - b) >= e (a > b makes fl(a - b)
/// positive, and then eq is fl(a - b) < e; equal infinities give NaN, which is not >= e);
/// le is !gt where a and b are both numbers or both NaN.
void comparisons(Text& out, const SupportNeeds& needs) {
  if (needs.tolerance > 0) {
    out.line("  static FUZZC_INLINE mask eq(V a, V b) noexcept {{");
    out.line("    return either(either(a == b, fabs(a - b) < splat(tolerance)), both(a != a, b != b));");
    out.line("  }}");
    out.line("  static FUZZC_INLINE mask gt(V a, V b) noexcept {{ return (a - b) >= splat(tolerance); }}");
    out.line("  static FUZZC_INLINE mask lt(V a, V b) noexcept {{ return (b - a) >= splat(tolerance); }}");
    out.line("  static FUZZC_INLINE mask le(V a, V b) noexcept {{ return both(negate(gt(a, b)), negate(differ(a != a, b != b))); }}");
    out.line("  static FUZZC_INLINE mask ge(V a, V b) noexcept {{ return both(negate(lt(a, b)), negate(differ(a != a, b != b))); }}");
    if (needs.thresholds) {
      out.line("  /// The least x that gt(x, y) holds for, each y a number >= -0.0: fl(x - y) >= tolerance holds");
      out.line("  /// from some x on, and that x is s = y + tolerance or a neighbour of s (each of the sum's and");
      out.line("  /// the difference's roundings is within half a step), the first of the three it holds for:");
      out.line("  /// s's bits + 1, less one for each of s and the number below it that gt holds for (a true");
      out.line("  /// mask lane is -1; s >= tolerance > 0, so its neighbours are its bits -1 and +1).");
      out.line("  static FUZZC_INLINE V gt_from(V y) noexcept {{");
      out.line("    const V s = y + splat(tolerance), down = (V)((mask)s - 1);");
      out.line("    return (V)((mask)s + 1 + gt(s, y) + gt(down, y));");
      out.line("  }}");
    }
  } else {  // MATLAB's: exact, NaN equal to NaN only
    out.line("  static FUZZC_INLINE mask eq(V a, V b) noexcept {{ return either(a == b, both(a != a, b != b)); }}");
    out.line("  static FUZZC_INLINE mask gt(V a, V b) noexcept {{ return a > b; }}");
    out.line("  static FUZZC_INLINE mask lt(V a, V b) noexcept {{ return a < b; }}");
    out.line("  static FUZZC_INLINE mask le(V a, V b) noexcept {{ return either(a <= b, both(a != a, b != b)); }}");
    out.line("  static FUZZC_INLINE mask ge(V a, V b) noexcept {{ return either(a >= b, both(a != a, b != b)); }}");
  }
}

}  // namespace

std::string literal(double v, bool single) {
  if (single) v = static_cast<float>(v);  // beyond float's range: an infinity
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string text = single ? fmt::format("{}", static_cast<float>(v)) : shortest(v);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return single ? text + "f" : text;
}

std::string support_code(const SupportNeeds& needs) {
  Text out;
  out.line("#define FUZZC_INLINE __attribute__((always_inline)) inline");
  out.line("#ifndef FUZZC_BATCH_BYTES  // the widest vectors the target has");
  out.line("#if defined(__AVX512F__)");
  out.line("#define FUZZC_BATCH_BYTES 64");
  out.line("#elif defined(__AVX__)");
  out.line("#define FUZZC_BATCH_BYTES 32");
  out.line("#else");
  out.line("#define FUZZC_BATCH_BYTES 16");
  out.line("#endif");
  out.line("#endif");
  out.line("// One evaluation runs in a vector of two lanes (compilers scalarise one-lane vectors and may");
  out.line("// then turn their selects into jumps, never those of two); the first holds the result, the");
  out.line("// second a second term's membership or output's scan where two go side by side. The C");
  out.line("// library is called for the first lane only.");
  if (needs.single) out.line("// In float the vector has four lanes (16 bytes, an SSE register); the last two are idle.");
  out.line("typedef scalar lane __attribute__((vector_size({} * sizeof(scalar))));", needs.single ? 4 : 2);
  out.line("typedef scalar wide __attribute__((vector_size(FUZZC_BATCH_BYTES)));");
  out.line("");
  out.line("// fuzzylite's comparisons on the terms' numbers, folded at compile time.");
  out.line("constexpr bool c_eq(scalar a, scalar b) noexcept {{ return a == b || (a < b ? b - a : a - b) < tolerance || (a != a && b != b); }}");
  out.line("constexpr bool c_lt(scalar a, scalar b) noexcept {{ return !c_eq(a, b) && a < b; }}");
  out.line("constexpr bool c_le(scalar a, scalar b) noexcept {{ return c_eq(a, b) || a < b; }}");
  out.line("constexpr bool c_ge(scalar a, scalar b) noexcept {{ return c_eq(a, b) || a > b; }}");
  out.line("constexpr scalar pi = {};  // 4 atan(1), as fuzzylite computes it", literal(4.0 * std::atan(1.0), needs.single));
  out.line("");
  out.line("/// The arithmetic on V, one lane or a vector of them: a mask per lane, and selects");
  out.line("/// (pick) that the compilers turn into blends, never into jumps.");
  out.line("template <class V, std::size_t Live = sizeof(V) / sizeof(scalar)>");
  out.line("struct vector_ops {{");
  out.line("  using value = V;");
  out.line("  using mask = decltype(V{{}} < V{{}});");
  out.line("  static constexpr std::size_t width = Live;  // the lanes that hold states");
  out.line("  static FUZZC_INLINE V splat(scalar x) noexcept {{  // x in every lane (-0.0 stays -0.0: not V{{}} + x)");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_set1_pd(x);");
  out.line("#endif");
  out.line("#if defined(__AVX__)");
  out.line("    if constexpr (sizeof(V) == 32) return (V)_mm256_set1_pd(x);");
  out.line("#endif");
  out.line("#if defined(__AVX512F__)  // (GCC writes the loop below as a masked broadcast per lane)");
  out.line("    if constexpr (sizeof(V) == 64) return (V)_mm512_set1_pd(x);");
  out.line("#endif");
  out.line("    V r{{}};");
  out.line("    for (std::size_t k = 0; k < sizeof(V) / sizeof(scalar); ++k) r[k] = x;");
  out.line("    return r;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE V splat(V x) noexcept {{ return x; }}  // a term's numbers that are already a vector");
  if (needs.paired_terms) {
    out.line("  /// The second lane in both: the second of two terms computed side by side.");
    out.line("  static FUZZC_INLINE V second(V v) noexcept {{");
    out.line("#if defined(__SSE2__)");
    if (needs.single)
      out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_shuffle_ps((__m128)v, (__m128)v, 0x55);");
    else
      out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_unpackhi_pd((__m128d)v, (__m128d)v);");
    out.line("#endif");
    out.line("    return splat(v[1]);");
    out.line("  }}");
  }
  if (needs.paired) {
    out.line("  /// *a in the first lane, *b in the second: two outputs scanned side by side.");
    out.line("  static FUZZC_INLINE V pair(const scalar* a, const scalar* b) noexcept {{");
    out.line("#if defined(__SSE2__)");
    if (needs.single)
      out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_unpacklo_ps(_mm_load_ss(a), _mm_load_ss(b));");
    else
      out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_loadh_pd(_mm_load_sd(a), b);");
    out.line("#endif");
    out.line("    V r{{}};");
    out.line("    r[0] = *a;");
    out.line("    r[1] = *b;");
    out.line("    return r;");
    out.line("  }}");
  }
  out.line("  /// *p in the lanes that hold states: for one evaluation a load into the first lane alone.");
  out.line("  static FUZZC_INLINE V broadcast(const scalar* p) noexcept {{");
  out.line("    if constexpr (Live > 1) return splat(*p);");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_load_sd(p);");
  out.line("#endif");
  out.line("    V r{{}};");
  out.line("    r[0] = *p;");
  out.line("    return r;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE mask never() noexcept {{ return V{{}} != V{{}}; }}");
  out.line("  /// m hidden from the optimiser by an empty asm, for the selects over it to stay selects (GCC may");
  out.line("  /// lower a ?: over a computed mask lane by lane, with jumps; clang turns a select it recognises");
  out.line("  /// into a jump where an operand is a load).");
  out.line("  static FUZZC_INLINE mask hidden(mask m) noexcept {{");
  out.line("    __asm__(\"\" : \"+x\"(m));");
  out.line("    return m;");
  out.line("  }}");
  out.line("  /// a where m holds, +0.0 elsewhere: an and.");
  out.line("  static FUZZC_INLINE V keep(mask m, V a) noexcept {{");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_and_pd((__m128d)hidden(m), (__m128d)a);");
  out.line("#endif");
  out.line("#if defined(__AVX__)");
  out.line("    if constexpr (sizeof(V) == 32) return (V)_mm256_and_pd((__m256d)hidden(m), (__m256d)a);");
  out.line("#endif");
  out.line("    return (V)(m & (mask)a);");
  out.line("  }}");
  out.line("  static FUZZC_INLINE V pick(mask m, V a, V b) noexcept {{  // as and/andnot/or, or a blend");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) {{");
  out.line("      const __m128d bits = (__m128d)hidden(m);");
  out.line("      return (V)_mm_or_pd(_mm_and_pd(bits, (__m128d)a), _mm_andnot_pd(bits, (__m128d)b));");
  out.line("    }}");
  out.line("#endif");
  out.line("#if defined(__AVX__)");
  out.line("    if constexpr (sizeof(V) == 32) return (V)_mm256_blendv_pd((__m256d)b, (__m256d)a, (__m256d)hidden(m));");
  out.line("#endif");
  out.line("    return m ? a : b;");
  out.line("  }}");
  out.line("  // Plain min and max (a NaN in either gives b, as minpd and maxpd do).");
  out.line("  static FUZZC_INLINE V min(V a, V b) noexcept {{");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_min_pd((__m128d)a, (__m128d)b);");
  out.line("#endif");
  out.line("#if defined(__AVX__)");
  out.line("    if constexpr (sizeof(V) == 32) return (V)_mm256_min_pd((__m256d)a, (__m256d)b);");
  out.line("#endif");
  out.line("    return a < b ? a : b;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE V max(V a, V b) noexcept {{");
  out.line("#if defined(__SSE2__)");
  out.line("    if constexpr (sizeof(V) == 16) return (V)_mm_max_pd((__m128d)a, (__m128d)b);");
  out.line("#endif");
  out.line("#if defined(__AVX__)");
  out.line("    if constexpr (sizeof(V) == 32) return (V)_mm256_max_pd((__m256d)a, (__m256d)b);");
  out.line("#endif");
  out.line("    return a > b ? a : b;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE V load(const scalar* p) noexcept {{");
  out.line("    V r;");
  out.line("    __builtin_memcpy(&r, p, sizeof r);");
  out.line("    return r;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE void store(scalar* p, V v) noexcept {{ __builtin_memcpy(p, &v, sizeof v); }}");
  out.line("  // Masks combine through the intrinsics: GCC lowers | and & of two comparisons by moving");
  out.line("  // each lane through a general register and back. With AVX-512 it does so for | alone,");
  out.line("  // a bit at a time out of a k register; its & and ^ stay on k registers.");
  struct MaskOp {
    const char *name, *intrinsic, *op;
    bool avx512;
  };
  for (const MaskOp& m : {MaskOp{"both", "and", "&", false}, MaskOp{"either", "or", "|", true}, MaskOp{"differ", "xor", "^", false}}) {
    out.line("  static FUZZC_INLINE mask {}(mask a, mask b) noexcept {{", m.name);
    out.line("#if defined(__SSE2__)");
    out.line("    if constexpr (sizeof(V) == 16) return (mask)_mm_{}_pd((__m128d)a, (__m128d)b);", m.intrinsic);
    out.line("#endif");
    out.line("#if defined(__AVX__)");
    out.line("    if constexpr (sizeof(V) == 32) return (mask)_mm256_{}_pd((__m256d)a, (__m256d)b);", m.intrinsic);
    out.line("#endif");
    if (m.avx512) {
      out.line("#if defined(__AVX512F__)");
      out.line("    if constexpr (sizeof(V) == 64) return (mask)_mm512_{}_si512((__m512i)a, (__m512i)b);", m.intrinsic);
      out.line("#endif");
    }
    out.line("    return a {} b;", m.op);
    out.line("  }}");
  }
  out.line("  static FUZZC_INLINE mask negate(mask a) noexcept {{ return differ(a, mask{{}} - 1); }}");
  out.line("  static FUZZC_INLINE mask pick(mask m, mask a, mask b) noexcept {{ return either(both(m, a), both(negate(m), b)); }}");
  out.line("  static FUZZC_INLINE mask isnan(V a) noexcept {{ return a != a; }}");
  out.line("  static FUZZC_INLINE mask isfinite(V a) noexcept {{ return (a - a) == splat(0.0); }}");
  out.line("  /// The C library per lane, on arguments hidden from the optimiser by an empty asm: fuzzylite calls");
  out.line("  /// it at run time, and GCC and clang would fold a call whose arguments they know, pow(x, 2.0) into");
  out.line("  /// x * x and pow(x, -1.0) into 1 / x (the C library's pow differs from both in about 1 in 1,200");
  out.line("  /// random x), a call on constants into its correctly rounded value.");
  out.line("  template <class F>");
  out.line("  static FUZZC_INLINE V map(V a, F f) noexcept {{");
  out.line("    __asm__(\"\" : \"+x\"(a));");
  out.line("    V r{{}};");
  out.line("    for (std::size_t k = 0; k < width; ++k) r[k] = f(a[k]);");
  out.line("    return r;");
  out.line("  }}");
  out.line("  template <class F>");
  out.line("  static FUZZC_INLINE V map(V a, V b, F f) noexcept {{");
  out.line("    __asm__(\"\" : \"+x\"(a), \"+x\"(b));");
  out.line("    V r{{}};");
  out.line("    for (std::size_t k = 0; k < width; ++k) r[k] = f(a[k], b[k]);");
  out.line("    return r;");
  out.line("  }}");
  out.line("  static FUZZC_INLINE V fabs(V a) noexcept {{ return (V)((mask)a & (mask{{}} + {})); }}  // the sign bit cleared",
       needs.single ? "0x7fffffff" : "0x7fffffffffffffff");
  for (const std::string& f : needs.libm) {
    if (f == "fabs") continue;
    const auto code = system_code::libm_code(f);
    if (!code) throw CodegenError(fmt::format("no C library call for {}", f));
    if (code->arity == 1)
      out.line("  static FUZZC_INLINE V {}(V a) noexcept {{ return map(a, [](scalar v) {{ return {}; }}); }}", f, code->call);
    else
      out.line("  static FUZZC_INLINE V {}(V a, V b) noexcept {{ return map(a, b, [](scalar v, scalar w) {{ return {}; }}); }}", f, code->call);
  }
  comparisons(out, needs);
  out.line("  // fuzzylite's Op::min and Op::max: a NaN argument is skipped (both NaN: NaN)");
  out.line("  static FUZZC_INLINE V min_skip_nan(V a, V b) noexcept {{ return pick(b != b, a, pick(a < b, a, b)); }}");
  out.line("  static FUZZC_INLINE V max_skip_nan(V a, V b) noexcept {{ return pick(b != b, a, pick(a > b, a, b)); }}");
  out.line("  static FUZZC_INLINE V lock(V v, scalar low, scalar high) noexcept {{");
  out.line("    return pick(v > splat(high), splat(high), pick(v < splat(low), splat(low), v));");
  out.line("  }}");
  out.line("  /// table[index] in each lane (an integer index counted from masks, always within the table).");
  out.line("  static FUZZC_INLINE V gather(const scalar* table, mask index) noexcept {{");
  out.line("    V r{{}};");
  out.line("    for (std::size_t k = 0; k < width; ++k) r[k] = table[index[k]];");
  out.line("    return r;");
  out.line("  }}");
  out.line("}};");
  out.line("");
  if (needs.helpers.count("SShape") || needs.helpers.count("ZShape") || needs.helpers.count("PiShape")) {
    out.line("// fuzzylite's SShape and ZShape halves; pow(q, 2) is q·q, as the compiler computes it. The");
    out.line("// half x is in picks the numerator before the one division: (x - start) or (x - end) / (end - start).");
    out.line("template <class O, class T>");
    out.line("FUZZC_INLINE T s_curve(T x, scalar start, scalar end) noexcept {{");
    out.line("  const auto first_half = O::le(x, O::splat(0.5 * (start + end)));");
    out.line("  const T q = O::pick(first_half, x - start, x - end) / (end - start);");
    out.line("  T r = O::pick(O::lt(x, O::splat(end)), 1.0 - 2.0 * (q * q), O::splat(1.0));");
    out.line("  r = O::pick(first_half, 2.0 * (q * q), r);");
    out.line("  return O::pick(O::le(x, O::splat(start)), O::splat(0.0), r);");
    out.line("}}");
    out.line("template <class O, class T>");
    out.line("FUZZC_INLINE T z_curve(T x, scalar start, scalar end) noexcept {{");
    out.line("  const auto first_half = O::le(x, O::splat(0.5 * (start + end)));");
    out.line("  const T q = O::pick(first_half, x - start, x - end) / (end - start);");
    out.line("  T r = O::pick(O::lt(x, O::splat(end)), 2.0 * (q * q), O::splat(0.0));");
    out.line("  r = O::pick(first_half, 1.0 - 2.0 * (q * q), r);");
    out.line("  return O::pick(O::le(x, O::splat(start)), O::splat(1.0), r);");
    out.line("}}");
    out.line("");
  }
  if (std::any_of(needs.helpers.begin(), needs.helpers.end(), [](const std::string& k) { return system_code::term_code(k)->near_parameters; })) {
    out.line("/// For a term's number b, the x that fuzzylite's comparisons through the tolerance call");
    out.line("/// lt(x, b) (x <= below), eq(x, b) (low <= x <= high) and gt(x, b) (x >= above), NaN where no");
    out.line("/// x is: fuzzc computes them, so each test is one comparison rather than a subtraction and one.");
    out.line("template <class P>");
    out.line("struct near {{");
    out.line("  P below, low, high, above;");
    out.line("}};");
    out.line("");
  }
  if (std::any_of(needs.helpers.begin(), needs.helpers.end(), [](const std::string& k) { return !system_code::term_code(k)->widths.empty(); })) {
    out.line("/// How a term divides by its widths (a triangle's b - a and c - b, ...), as fuzzc found them:");
    out.line("/// where each is a power of two, x / w is x * (1 / w), the same rounding of the same quotient.");
    out.line("enum class divisor {{ any, power_of_two, one }};");
    out.line("/// numerator / (rising ? rise : fall): the rise's and fall's widths picked, or their reciprocals.");
    out.line("template <class O, divisor D, class T>");
    out.line("FUZZC_INLINE T over_width(T numerator, typename O::mask rising, T rise, T fall) noexcept {{");
    out.line("  if constexpr (D == divisor::one) return numerator;");
    out.line("  else if constexpr (D == divisor::power_of_two) return numerator * O::pick(rising, scalar(1) / rise, scalar(1) / fall);");
    out.line("  else return numerator / O::pick(rising, rise, fall);");
    out.line("}}");
    out.line("");
  }
  for (const auto& keyword : needs.helpers) {
    const auto code = system_code::term_code(keyword);
    out.line("{}", code->definition);
    out.line("");
  }
  for (const auto& keyword : needs.inverses) {
    out.line("{}", system_code::tsukamoto_code(keyword)->definition);
    out.line("");
  }
  if (needs.ranked) out.line("{}", system_code::ranking_code);
  if (needs.rule_lanes) out.line("{}", system_code::rule_lanes_code);
  return std::move(out.text);
}

}  // namespace fuzzy::system_code
