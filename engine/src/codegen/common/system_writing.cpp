// What the writers of a System header share: how its code is spelled in the header's
// scalar, and what its comments say of an output.

#include "common/system_writing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <regex>
#include <set>
#include <type_traits>
#include <utility>

#include "common/codegen_common.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "common/system_code.hpp"
#include "cpp/system_support.hpp"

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

std::string identifier(const std::string& name) {
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), 'v');
  try {
    codegen_detail::check_variable_name(out, "name");
  } catch (const CodegenError&) {
    out += '_';
  }
  codegen_detail::check_variable_name(out, "name");  // still reserved (a __ inside): say so
  return out;
}

std::vector<std::string> name_variables(SystemProgram& program, std::string_view language) {
  std::vector<std::string> renamed;
  const auto rename = [&](auto& variables, std::string_view what) {
    std::set<std::string> taken;
    for (auto& v : variables) {
      const std::string name = identifier(v.name);
      if (!taken.insert(name).second)
        throw CodegenError(fmt::format("{} '{}' would be '{}' in {}, which another {} already is", what, v.name, name, language, what));
      if (name != v.name) renamed.push_back(fmt::format("{} '{}' is {}", what, v.name, name));
      v.name = name;
    }
  };
  rename(program.inputs, "input");
  rename(program.outputs, "output");
  return renamed;
}

std::vector<bool> mask_slots(const SystemProgram& p) {
  using Op = SystemProgram::Op;
  std::vector<bool> masks(p.code.size(), false);
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const auto& k = p.code[s];
    masks[s] = k.op == Op::fires || k.op == Op::compare || k.op == Op::both || k.op == Op::either || (k.op == Op::pick && masks[k.b]);
  }
  return masks;
}

std::string lower(std::string_view keyword) {
  std::string out(keyword);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<SystemProgram::Slot> input_slots(const SystemProgram& p) {
  std::vector<SystemProgram::Slot> slots(p.inputs.size(), 0);
  for (std::size_t s = 0; s < p.code.size(); ++s)
    if (p.code[s].op == SystemProgram::Op::input) slots[p.code[s].index] = static_cast<SystemProgram::Slot>(s);
  return slots;
}

std::vector<std::size_t> inputs_read(const SystemProgram& p, const Term& t) {
  std::vector<std::size_t> inputs;
  switch (term_specs()[t.spec].arity) {
    case TermArity::coefficients:
      for (std::size_t i = 0; i < p.inputs.size() && i < t.parameters.size(); ++i) inputs.push_back(i);
      break;
    case TermArity::formula:
      for (const FormulaStep& step : t.formula.steps)
        if (step.kind == FormulaStep::Kind::input) inputs.push_back(step.index);
      break;
    case TermArity::fixed:
    case TermArity::pairs: break;
  }
  return inputs;
}

Liveness liveness(const SystemProgram& p, const std::vector<SystemProgram::Slot>& input_slots) {
  using Op = SystemProgram::Op;
  Liveness live{std::vector<bool>(p.code.size(), false), std::vector<std::size_t>(p.code.size(), 0)};
  const auto read = [&](SystemProgram::Slot s) { live.used[s] = true, ++live.readers[s]; };
  for (const auto& out : p.outputs) read(out.value);
  if (p.semantics == Semantics::matlab) read(p.any_rule_fired);
  for (std::size_t s = p.code.size(); s-- > 0;) {
    const auto& k = p.code[s];
    if (k.op == Op::finish || k.op == Op::defuzzify) live.used[s] = true;
    if (!live.used[s]) continue;
    for_each_operand(k, read);
    if (k.op == Op::membership || k.op == Op::inverse)
      for (const std::size_t i : inputs_read(p, p.terms[k.index])) read(input_slots[i]);
    if (k.op == Op::finish && p.semantics != Semantics::matlab) read(p.outputs[k.index].any_fired);  // MATLAB's: any_rule_fired
    if (k.op == Op::defuzzify)
      for (const auto& a : p.outputs[k.index].activations) read(a.degree), read(a.fired);
    if (k.op == Op::rank)
      for (const SystemProgram::Slot d : p.rankings[k.index].degrees) read(d);
  }
  return live;
}

std::string linear_code(const SystemProgram& p, const Term& t, const Spelling& spelling, const std::vector<SystemProgram::Slot>& input_slots) {
  // 0.0 + p is p but for p = -0.0, and then a constant c other than -0.0 makes both sums c:
  // with such a constant the first + is left out, exactly.
  const bool constant = t.parameters.size() > p.inputs.size();
  const bool from_zero = !constant || (std::signbit(t.parameters.back()) && t.parameters.back() == 0.0) || p.inputs.empty();
  std::string sum = from_zero ? "O::splat(0.0)" : "";
  for (std::size_t i = 0; i < p.inputs.size() && i < t.parameters.size(); ++i)
    sum += fmt::format("{}{} * {}", sum.empty() ? "" : " + ", spelling.lit(t.parameters[i]), slot_name(input_slots[i]));
  if (constant) sum += fmt::format(" + {}", spelling.lit(t.parameters.back()));
  return sum;
}

std::string formula_code(const Formula& f, const std::string& x, const std::vector<SystemProgram::Slot>& input_slots, const Spelling& spelling,
                         const std::function<std::string(std::size_t)>& output, std::set<std::string>& calls) {
  std::vector<std::string> stack;
  const auto functions = formula_function_specs();
  for (const FormulaStep& step : f.steps) {
    switch (step.kind) {
      case FormulaStep::Kind::number: stack.push_back(fmt::format("O::splat({})", spelling.lit(step.number))); break;
      case FormulaStep::Kind::argument: stack.push_back(x); break;
      case FormulaStep::Kind::input: stack.push_back(slot_name(input_slots[step.index])); break;
      case FormulaStep::Kind::output: stack.push_back(output(step.index)); break;
      case FormulaStep::Kind::function: {
        const auto& spec = functions[step.index];
        const auto code = formula_code(spec.keyword);
        if (!code) throw CodegenError(fmt::format("formula function {} has no code", spec.keyword));
        for (std::size_t at = 0; at < code->calls.size();) {
          const std::size_t end = std::min(code->calls.find(' ', at), code->calls.size());
          calls.insert(std::string(code->calls.substr(at, end - at)));
          at = end + 1;
        }
        if (spec.arity == 1) {
          stack.back() = expand(code->expression, stack.back(), "");
        } else {
          const std::string right = stack.back();
          stack.pop_back();
          stack.back() = expand(code->expression, stack.back(), right);
        }
        break;
      }
    }
  }
  return stack.size() == 1 ? stack[0] : "O::splat(nan)";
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

namespace {
/// The set an unscanned output's defuzzifier reads: 0 at every sample.
class EmptySet final : public SetSamples {
 public:
  double at(int) const override { return 0.0; }
  double from_high(int) const override { return 0.0; }
};
}  // namespace

double unscanned_value(const SystemProgram::Output& out, const Tolerance& tolerance) {
  const Defuzzifier& d = out.defuzzifier;
  const EmptySet empty;
  if (d.family == Defuzzifier::Family::fis) return fis_defuzzifier_specs()[d.spec].defuzzify(empty, out.low, out.high, d.resolution);
  if (!std::isfinite(out.low + out.high)) return std::nan("");
  return integral_defuzzifier_specs()[d.spec].defuzzify(empty, out.low, out.high, d.resolution, tolerance);
}

std::vector<double> sample_points(const SystemProgram::Output& out) {
  const Defuzzifier& d = out.defuzzifier;
  const bool fis = d.family == Defuzzifier::Family::fis;
  const bool bisector = !fis && integral_defuzzifier_specs()[d.spec].keyword == "Bisector";
  std::vector<double> xs;
  for (int i = 0; i < d.resolution; ++i) xs.push_back(fis ? matlab_sample(out.low, out.high, d.resolution, i) : fuzzylite_sample(out.low, out.high, d.resolution, i));
  for (int j = 0; bisector && j < d.resolution; ++j) xs.push_back(fuzzylite_sample_from_high(out.low, out.high, d.resolution, j));
  return xs;
}

}  // namespace fuzzy::system_code
