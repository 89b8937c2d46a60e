// What the writers of a System header share: how its code is spelled in the header's
// scalar, and what its comments say of an output.

#include "system_writing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <regex>
#include <type_traits>
#include <utility>

#include "system_support.hpp"

namespace fuzzy::system_code {
namespace {

/// For a term's number b, the numbers a `near<P>` holds: the x that the header's comparisons
/// with b (in its scalar F, through tolerance e: fuzzylite's fl(b - x) >= e for lt, or exact
/// where e is 0) call lt, eq and gt, as bounds. Each comparison's x form a run of the ordered
/// numbers (lt those up to `below`, gt those from `above`, eq those from `low` to `high`; NaN
/// where there are none), found by bisection over the numbers' order-preserving integer keys.
template <class F>
std::array<double, 4> near_numbers(F b, F e) {
  using Bits = std::conditional_t<sizeof(F) == 8, std::int64_t, std::int32_t>;
  constexpr Bits magnitude = std::numeric_limits<Bits>::max();
  const auto key = [](F v) { const Bits bits = std::bit_cast<Bits>(v); return bits ^ ((bits >> (8 * sizeof(F) - 1)) & magnitude); };
  const auto number = [&](Bits k) { return std::bit_cast<F>(static_cast<Bits>(k ^ ((k >> (8 * sizeof(F) - 1)) & magnitude))); };
  const F inf = std::numeric_limits<F>::infinity(), nan = std::numeric_limits<F>::quiet_NaN();
  const auto lt = [&](F x) { return e > 0 ? F(b - x) >= e : x < b; };
  const auto gt = [&](F x) { return e > 0 ? F(x - b) >= e : x > b; };
  const auto eq = [&](F x) { return x == b || (e > 0 && std::fabs(F(x - b)) < e); };
  using Unsigned = std::make_unsigned_t<Bits>;
  // Over the keys from `low` to `high`: the last where `holds`, it holding from `low` on up to
  // some key (a prefix), and the first, it holding from some key to `high` (a suffix).
  const auto last = [&](Bits low, Bits high, auto holds) {
    while (low < high) {
      const Bits middle = static_cast<Bits>(static_cast<Unsigned>(low) + (static_cast<Unsigned>(high) - static_cast<Unsigned>(low) + 1) / 2);
      if (holds(number(middle))) low = middle;
      else high = middle - 1;
    }
    return number(low);
  };
  const auto first = [&](Bits low, Bits high, auto holds) {
    while (low < high) {
      const Bits middle = static_cast<Bits>(static_cast<Unsigned>(low) + (static_cast<Unsigned>(high) - static_cast<Unsigned>(low)) / 2);
      if (holds(number(middle))) high = middle;
      else low = middle + 1;
    }
    return number(high);
  };
  if (std::isnan(b)) return {nan, nan, nan, nan};
  const Bits lowest = key(-inf), highest = key(inf);
  const F below = lt(-inf) ? last(lowest, highest, lt) : nan;
  const F above = gt(inf) ? first(lowest, highest, gt) : nan;
  const F low = first(lowest, key(b), eq), high = last(key(b), highest, eq);
  return {below, low, high, above};
}

/// Code written for double with its constants in float: each decimal constant (2.0, 0.5,
/// 1e-9) gets the suffix f, so that float operands stay float. Comments are left as they are.
std::string in_float(std::string_view code) {
  static const std::regex constant(R"((^|[^\w.])(\d+\.\d*(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)(?![\w.]))");
  std::string out;
  for (std::size_t at = 0; at < code.size();) {
    const std::size_t end = std::min(code.find('\n', at), code.size());
    const std::string_view line = code.substr(at, end - at);
    const std::size_t comment = std::min(line.find("//"), line.size());
    out += std::regex_replace(std::string(line.substr(0, comment)), constant, "$1$2f");
    out += line.substr(comment);
    if (end < code.size()) out += '\n';
    at = end + 1;
  }
  return out;
}

}  // namespace

std::string Spelling::code(std::string text) const {
  if (!single) return text;
  for (const auto& [from, to] : {std::pair{"_pd(", "_ps("}, std::pair{"__m128d", "__m128"}, std::pair{"__m256d", "__m256"},
                                 std::pair{"_mm_load_sd(", "_mm_load_ss("}})
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + std::strlen(to)))
      text.replace(at, std::strlen(from), to);
  return in_float(text);
}

std::string Spelling::lit(double v) const { return literal(v, single); }

std::array<double, 4> Spelling::near(double v) const {
  if (single) return near_numbers<float>(static_cast<float>(v), static_cast<float>(tolerance));
  return near_numbers<double>(v, tolerance);
}

std::string expand(std::string_view code, const std::string& a, const std::string& b, const std::string& e) {
  return fmt::format(fmt::runtime(code), fmt::arg("a", a), fmt::arg("b", b), fmt::arg("e", e));
}

std::string counted(std::size_t n, std::string_view noun) { return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s"); }

std::string describe(const SystemProgram::Output& out) {
  const Defuzzifier& d = out.defuzzifier;
  const std::string activations = counted(out.activations.size(), "activation");
  const std::string conclusions = counted(out.activations.size(), "conclusion");
  std::string what;
  if (d.family == Defuzzifier::Family::integral)
    what = fmt::format("{} over {} samples, {}, aggregation {}", integral_defuzzifier_specs()[d.spec].keyword, d.resolution, activations,
                       snorm_specs()[out.aggregation].keyword);
  else if (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify)
    what = fmt::format("{} over {} points, {}, aggregation {}", fis_defuzzifier_specs()[d.spec].keyword, d.resolution, activations,
                       snorm_specs()[out.aggregation].keyword);
  else if (d.family == Defuzzifier::Family::fis)
    what = fmt::format("{} of {}", fis_defuzzifier_specs()[d.spec].keyword, conclusions);
  else
    what = fmt::format("{} {} of {}", weighted_defuzzifier_specs()[d.spec].keyword, weighted_type_names[static_cast<int>(d.type)], conclusions);
  if (!out.enabled) what = "disabled: keeps its value";
  if (out.lock_previous) what += "; lock-previous";
  if (out.lock_range) what += "; lock-range";
  return what;
}

bool reads_samples(const SystemProgram::Output& out) {
  const Defuzzifier& d = out.defuzzifier;
  if (d.family == Defuzzifier::Family::fis) return fis_defuzzifier_specs()[d.spec].defuzzify;
  return d.family == Defuzzifier::Family::integral && !out.activations.empty();
}

}  // namespace fuzzy::system_code
