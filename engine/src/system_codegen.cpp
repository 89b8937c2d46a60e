// Writes a SystemProgram as a standalone C++17 header: one `const` per slot,
// in the IR's order, every select a vector select (GCC and clang never turn
// those into jumps), the integral defuzzifiers as loops of a fixed trip count
// over constant tables. Reads the IR only. The vector arithmetic and helpers the
// body runs on are system_support.cpp's.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <regex>
#include <set>
#include <utility>

#include "codegen_common.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "system_code.hpp"
#include "system_support.hpp"

namespace fuzzy {
namespace {

using Op = SystemProgram::Op;
using Slot = SystemProgram::Slot;
using system_code::literal;
using system_code::support_code;
using system_code::SupportNeeds;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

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

std::string list(const std::vector<double>& values, bool single) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) out += fmt::format("{}{}", i == 0 ? "" : (i % 8 == 0 ? ",\n    " : ", "), literal(values[i], single));
  return out;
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

/// `name` as a C++ identifier: what is neither a letter, a digit nor _ becomes _ (a FIS's
/// 'Food-Quality' is Food_Quality), a leading digit gets a v before it, a keyword a _ after it.
std::string identifier(const std::string& name) {
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), 'v');
  try {
    codegen_detail::check_name(out, "name", "C++");
  } catch (const CodegenError&) {
    out += '_';
  }
  codegen_detail::check_name(out, "name", "C++");  // still reserved (a __ inside): say so
  return out;
}

class SystemWriter {
 public:
  SystemWriter(const SystemProgram& p, const CodegenOptions& o) : p_(p), o_(o) {
    rename(p_.inputs, "input");
    rename(p_.outputs, "output");
    if (o.scalar != "double" && o.scalar != "float")
      throw CodegenError(fmt::format("a {} system is compiled in double or float only (its terms and comparisons are fuzzylite's, in "
                                     "floating point); --scalar {} is for fuzzc's own rule maps",
                                     p.semantics == Semantics::matlab ? "MATLAB" : "fuzzylite", o.scalar));
    single_ = o.scalar == "float";
    ns_ = o.name_space.empty() ? identifier(p.system) : o.name_space;
    codegen_detail::check_name(ns_, "namespace", "C++");
    masks_.assign(p.code.size(), false);
    for (std::size_t s = 0; s < p.code.size(); ++s) {
      const auto& k = p.code[s];
      masks_[s] = k.op == Op::fires || k.op == Op::compare || k.op == Op::both || k.op == Op::either || (k.op == Op::pick && masks_[k.b]);
      if (k.op == Op::input) input_slots_.resize(std::max<std::size_t>(input_slots_.size(), k.index + 1)), input_slots_[k.index] = static_cast<Slot>(s);
    }
  }

  std::string header() {
    const std::string body = evaluate_body();  // first: it gathers what the helpers must define
    const std::string file = std::filesystem::path(p_.source).filename().string();
    std::size_t rules = p_.rule_count;
    line("// Generated by fuzzc {} from {}. Do not edit: change {} and run", o_.version, file, file);
    line("//   fuzzc compile {}{}{} -o <this file>", file, o_.name_space.empty() ? "" : fmt::format(" --namespace {}", o_.name_space),
         single_ ? " --scalar float" : "");
    line("//");
    line("// System '{}' ({} semantics): {} inputs, {} outputs, {} rules, {} values in one evaluation.", p_.system,
         p_.semantics == Semantics::matlab ? "MATLAB's evalfis" : "fuzzylite 6's", p_.inputs.size(), p_.outputs.size(), rules,
         p_.code.size());
    for (const auto& out : p_.outputs) line("//   {}: {}", out.name, describe(out));
    if (!renamed_.empty()) line("// Named for C++: {}.", fmt::join(renamed_, ", "));
    line("// Standalone C++17 for GCC and clang (their vector extensions): standard headers only, no heap,");
    line("// no exceptions, no static state. evaluate() has no data-dependent branch in fuzzc's code: every");
    line("// choice is a select, and the loops over an output's samples run a fixed number of times.");
    if (!libm_.empty()) {
      std::vector<std::string> names(libm_.begin(), libm_.end());  // in float, the C library's float functions
      if (single_)
        for (std::string& n : names) n += 'f';
      line("// It calls the C library for {} (what its terms, hedges and formulas compute with).", fmt::join(names, ", "));
    }
    if (single_) {
      line("// In float: fuzzylite's (or MATLAB's) arithmetic in single precision, within the bounds the");
      line("// README states of fuzzc's interpreter in double (fuzzc compile --scalar float).");
    } else {
      line("// Its outputs are fuzzc's interpreter's bit for bit (unless the compiler contracts a * b + c into");
      line("// a fused multiply-add, as GCC does by default where FMA is enabled: -ffp-contract=off keeps it exact).");
    }
    line("");
    const std::string guard = fmt::format("FUZZC_GENERATED_{}_HPP", upper(ns_));
    line("#ifndef {}", guard);
    line("#define {}", guard);
    line("");
    line("#include <cmath>");
    line("#include <cstddef>");
    line("#include <limits>");
    if (!ranked_.empty()) line("#include <utility>");
    line("#if defined(__SSE2__)");
    line("#include <immintrin.h>");
    line("#endif");
    line("");
    line("#if !defined(__GNUC__)");
    line("#error \"this header needs GCC or clang: their vector selects keep evaluate() free of branches\"");
    line("#endif");
    line("");
    line("namespace {} {{", ns_);
    line("");
    line("using scalar = {};", single_ ? "float" : "double");
    line("");
    prelude();
    structs();
    line("namespace detail {{");
    line("");
    helpers();
    tables();
    line("template <class T>");
    line("struct In {{");
    for (const auto& v : p_.inputs) line("  T {};", v.name);
    line("}};");
    line("template <class T>");
    line("struct Out {{");
    for (const auto& v : p_.outputs) line("  T {};", v.name);
    line("}};");
    if (p_.stateful) {
      line("template <class T>");
      line("struct Memory {{");
      line("  Out<T> value;");
      line("  Out<T> last_finite;");
      line("}};");
    }
    line("");
    line("/// One evaluation in the arithmetic O: one lane (a single state) or a vector of states.");
    line("template <class O, class T = typename O::value>");
    line("FUZZC_INLINE Out<T> evaluate(const In<T>& in{}) noexcept {{", p_.stateful ? ", Memory<T>& memory" : "");
    out_ += body;
    line("}}");
    line("");
    line("}}  // namespace detail");
    line("");
    entry_points();
    line("}}  // namespace {}", ns_);
    line("");
    line("#endif  // {}", guard);
    return std::move(out_);
  }

 private:
  template <class... Args>
  void line(fmt::format_string<Args...> f, Args&&... args) {
    out_ += code(fmt::format(f, std::forward<Args>(args)...));
    out_ += '\n';
  }
  template <class... Args>
  void body_line(std::string& body, fmt::format_string<Args...> f, Args&&... args) {
    body += code(fmt::format(f, std::forward<Args>(args)...));
    body += '\n';
  }
  /// A line of code in the header's scalar: the helpers' and the generator's own constants
  /// and intrinsics are written for double (the tables' numbers are already in the scalar).
  std::string code(std::string text) const {
    if (!single_ || tables_) return text;
    for (const auto& [from, to] : {std::pair{"_pd(", "_ps("}, std::pair{"__m128d", "__m128"}, std::pair{"__m256d", "__m256"},
                                   std::pair{"_mm_load_sd(", "_mm_load_ss("}})
      for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + std::strlen(to)))
        text.replace(at, std::strlen(from), to);
    return in_float(text);
  }
  std::string lit(double v) const { return literal(v, single_); }
  std::string lst(const std::vector<double>& values) const { return list(values, single_); }
  static std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
  }

  /// C++ names for the variables; each one changed is noted in the header's first comment.
  template <class Variables>
  void rename(Variables& variables, std::string_view what) {
    std::set<std::string> taken;
    for (auto& v : variables) {
      const std::string name = identifier(v.name);
      if (!taken.insert(name).second)
        throw CodegenError(fmt::format("{} '{}' would be '{}' in C++, which another {} already is", what, v.name, name, what));
      if (name != v.name) renamed_.push_back(fmt::format("{} '{}' is {}", what, v.name, name));
      v.name = name;
    }
  }

  std::string describe(const SystemProgram::Output& out) const {
    const Defuzzifier& d = out.defuzzifier;
    std::string what;
    if (d.family == Defuzzifier::Family::integral)
      what = fmt::format("{} over {} samples, {} activations, aggregation {}", integral_defuzzifier_specs()[d.spec].keyword, d.resolution,
                         out.activations.size(), snorm_specs()[out.aggregation].keyword);
    else if (d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify)
      what = fmt::format("{} over {} points, {} activations, aggregation {}", fis_defuzzifier_specs()[d.spec].keyword, d.resolution,
                         out.activations.size(), snorm_specs()[out.aggregation].keyword);
    else if (d.family == Defuzzifier::Family::fis)
      what = fmt::format("{} of {} conclusions", fis_defuzzifier_specs()[d.spec].keyword, out.activations.size());
    else
      what = fmt::format("{} {} of {} conclusions", weighted_defuzzifier_specs()[d.spec].keyword, weighted_type_names[static_cast<int>(d.type)],
                         out.activations.size());
    if (!out.enabled) what = "disabled: keeps its value";
    if (out.lock_previous) what += "; lock-previous";
    if (out.lock_range) what += "; lock-range";
    return what;
  }

  void calls(std::string_view names) {
    while (!names.empty()) {
      const auto space = names.find(' ');
      libm_.insert(std::string(names.substr(0, space)));
      names = space == std::string_view::npos ? std::string_view() : names.substr(space + 1);
    }
  }

  std::string name(Slot s) const { return fmt::format("s{}", s); }

  static std::string expand(std::string_view code, const std::string& a, const std::string& b, const std::string& e = "") {
    return fmt::format(fmt::runtime(code), fmt::arg("a", a), fmt::arg("b", b), fmt::arg("e", e));
  }

  // ---- the body: one line per slot

  std::string evaluate_body() {
    std::string body;
    body_line(body, "  using M = typename O::mask;");
    // Slots nothing reads (the never-firing mask, MATLAB's any-rule mask under fuzzylite) are left
    // out: marked from the outputs back through each slot's operands.
    std::vector<bool> used(p_.code.size(), false);
    std::vector<std::size_t> readers(p_.code.size(), 0);  // how many used slots (and outputs) read each
    const auto read = [&](Slot s) { used[s] = true, ++readers[s]; };
    for (const auto& out : p_.outputs) read(out.value);
    if (p_.semantics == Semantics::matlab) read(p_.any_rule_fired);
    for (std::size_t s = p_.code.size(); s-- > 0;) {
      const auto& k = p_.code[s];
      if (k.op == Op::finish || k.op == Op::defuzzify) used[s] = true;
      if (!used[s]) continue;
      const bool reads_b = k.op == Op::tnorm || k.op == Op::snorm || k.op == Op::add || k.op == Op::multiply || k.op == Op::divide ||
                           k.op == Op::both || k.op == Op::either || k.op == Op::pick;
      if (k.op != Op::number && k.op != Op::input && k.op != Op::output && k.op != Op::defuzzify) read(k.a);
      if (reads_b) read(k.b);
      if (k.op == Op::pick) read(k.c);
      if ((k.op == Op::membership || k.op == Op::inverse) && term_specs()[p_.terms[k.index].spec].arity != TermArity::fixed &&
          term_specs()[p_.terms[k.index].spec].arity != TermArity::pairs)
        for (const Slot in : input_slots_) read(in);
      if (k.op == Op::finish) read(p_.outputs[k.index].any_fired);
      if (k.op == Op::defuzzify)
        for (const auto& a : p_.outputs[k.index].activations) read(a.degree), read(a.fired);
      if (k.op == Op::rank)
        for (const Slot d : p_.rankings[k.index].degrees) read(d);
    }
    const std::vector<Slot> kept = kept_terms(used, readers);
    // Two terms of one input whose code takes vectors share one evaluation's lanes. Only of an
    // input, whose value fills both lanes: a degree's second lane may hold another term's.
    std::vector<Slot> term_partner(p_.code.size(), no_partner), term_first(p_.code.size(), no_partner);
    const auto lanes = [&](std::size_t s) {
      if (p_.code[s].op != Op::membership || !used[s] || p_.code[p_.code[s].a].op != Op::input) return false;
      const auto code = system_code::term_code(term_specs()[p_.terms[p_.code[s].index].spec].keyword);
      return code && code->lane_parameters;
    };
    for (std::size_t s = 0; s < p_.code.size(); ++s) {
      if (!lanes(s) || term_first[s] != no_partner) continue;
      for (std::size_t t = s + 1; t < p_.code.size(); ++t)
        if (lanes(t) && term_first[t] == no_partner && term_partner[t] == no_partner && p_.code[t].a == p_.code[s].a &&
            p_.terms[p_.code[t].index].spec == p_.terms[p_.code[s].index].spec) {
          term_partner[s] = static_cast<Slot>(t);
          term_first[t] = static_cast<Slot>(s);
          break;
        }
    }
    const std::vector<Slot> partner = partners();
    std::vector<bool> paired_later(p_.code.size(), false);
    for (std::size_t s = 0; s < p_.code.size(); ++s)
      if (partner[s] != no_partner) paired_later[partner[s]] = true;
    for (std::size_t s = 0; s < p_.code.size(); ++s) {
      const auto& k = p_.code[s];
      const Slot slot = static_cast<Slot>(s);
      if (!used[s] && k.op != Op::defuzzify && k.op != Op::finish) continue;
      if (kept[s] == absorbed) continue;
      if (k.op == Op::defuzzify) {
        if (partner[s] != no_partner)
          paired_integral(body, slot, partner[s]);
        else if (!paired_later[s])
          integral(body, slot, k.index);
        continue;
      }
      if (k.op == Op::finish) {
        finish(body, slot, k);
        continue;
      }
      const std::string& note = p_.notes[s];
      const std::string comment = note.empty() ? "" : "  // " + note;
      if (k.op == Op::rank && ranked_.insert(k.index).second) rank(body, k.index);
      if (term_partner[s] != no_partner) {  // this term and a later one of the same input, side by side
        paired_terms_ = true;
        const Term& second = p_.terms[p_.code[term_partner[s]].index];
        body_line(body, "  const T {0}_{1} = O::width == 1 ? {2} : T{{}};  // {3} and {4}", name(slot), name(term_partner[s]),
                  membership(p_.terms[k.index], second, name(k.a)), p_.terms[k.index].name, second.name);
        body_line(body, "  const T {} = O::width == 1 ? {}_{} : {};{}", name(slot), name(slot), name(term_partner[s]), expression(k), comment);
      } else if (term_first[s] != no_partner) {
        body_line(body, "  const T {} = O::width == 1 ? O::second({}_{}) : {};{}", name(slot), name(term_first[s]), name(slot), expression(k), comment);
      } else if (kept[s] != no_partner) {
        body_line(body, "  const T {} = {} + O::keep({}, {});{}", name(slot), name(k.c), name(k.a), name(kept[s]), comment);
      } else {
        body_line(body, "  const {} {} = {};{}", masks_[s] ? "M" : "T", name(slot), expression(k), comment);
      }
    }
    std::string values;
    for (const auto& out : p_.outputs) values += fmt::format("{}{}", values.empty() ? "" : ", ", name(out.value));
    body_line(body, "  return Out<T>{{{}}};", values);
    return body;
  }

  /// The sums a rule adds to only where it fires, `pick(fired, y + z, y)` (the weighted
  /// averages' and sums' running totals), are written `y + keep(fired, z)`: keep() is an and
  /// with the mask, z or +0.0, and y + +0.0 is y for every y but -0.0 (NaN and the infinities
  /// included). So where y is never -0.0 the two are equal bit for bit, with the select off
  /// the running total's chain. For each slot: the z it keeps, `absorbed` for the y + z this
  /// replaces (read by that pick alone), no_partner otherwise.
  std::vector<Slot> kept_terms(const std::vector<bool>& used, const std::vector<std::size_t>& readers) const {
    // -0.0 only as a number, or as the sum of two -0.0 (round to nearest), or picked.
    std::vector<bool> never_negative_zero(p_.code.size(), false);
    std::vector<Slot> kept(p_.code.size(), no_partner);
    for (std::size_t s = 0; s < p_.code.size(); ++s) {
      const auto& k = p_.code[s];
      if (k.op == Op::number) never_negative_zero[s] = !(k.value == 0.0 && std::signbit(k.value));
      if (k.op == Op::add) never_negative_zero[s] = never_negative_zero[k.a] || never_negative_zero[k.b];
      if (k.op != Op::pick || masks_[s]) continue;
      never_negative_zero[s] = never_negative_zero[k.b] && never_negative_zero[k.c];
      const auto& sum = p_.code[k.b];
      if (!used[s] || sum.op != Op::add || readers[k.b] != 1 || !never_negative_zero[k.c] || (sum.a != k.c && sum.b != k.c)) continue;
      kept[s] = sum.a == k.c ? sum.b : sum.a;  // y + z = z + y, exactly
      kept[k.b] = absorbed;
    }
    return kept;
  }

  std::string expression(const SystemProgram::Instruction& k) {
    const std::string a = name(k.a), b = name(k.b);
    switch (k.op) {
      case Op::number: return fmt::format("O::splat({})", lit(k.value));
      case Op::input: {
        const auto& in = p_.inputs[k.index];
        return in.lock_range ? fmt::format("O::lock(in.{}, {}, {})", in.name, lit(in.low), lit(in.high)) : fmt::format("in.{}", in.name);
      }
      case Op::output: return fmt::format("memory.value.{}", p_.outputs[k.index].name);
      case Op::membership: return membership(p_.terms[k.index], a);
      case Op::inverse: {
        const Term& t = p_.terms[k.index];
        const auto code = system_code::tsukamoto_code(term_specs()[t.spec].keyword);
        if (!code) throw CodegenError(fmt::format("term class {} has no Tsukamoto code", term_specs()[t.spec].keyword));
        helpers_.insert(std::string(term_specs()[t.spec].keyword));
        inverses_.insert(std::string(term_specs()[t.spec].keyword));
        calls(code->calls);
        calls(system_code::term_code(term_specs()[t.spec].keyword)->calls);
        const auto& out = p_.outputs[k.b];
        return fmt::format("{}_tsukamoto<O>({}, {}, {}, {}, {})", lower(term_specs()[t.spec].keyword), a, parameters(t), lit(t.height),
                           lit(out.low), lit(out.high));
      }
      case Op::hedge: {
        const auto code = system_code::hedge_code(hedge_specs()[k.index].keyword);
        if (!code) throw CodegenError(fmt::format("hedge {} has no code", hedge_specs()[k.index].keyword));
        calls(code->calls);
        return expand(code->expression, a, b, lit(k.value));
      }
      case Op::tnorm: {
        const auto code = system_code::tnorm_code(tnorm_specs()[k.index].keyword);
        if (!code) throw CodegenError(fmt::format("t-norm {} has no code", tnorm_specs()[k.index].keyword));
        return expand(code->expression, a, b);
      }
      case Op::snorm: {
        const auto code = system_code::snorm_code(snorm_specs()[k.index].keyword);
        if (!code) throw CodegenError(fmt::format("s-norm {} has no code", snorm_specs()[k.index].keyword));
        return expand(code->expression, a, b);
      }
      case Op::add: return fmt::format("{} + {}", a, b);
      case Op::multiply: return fmt::format("{} * {}", a, b);
      case Op::divide: return fmt::format("{} / {}", a, b);
      case Op::fires: return fmt::format("O::gt({}, O::splat(0.0))", a);
      case Op::compare: {
        const auto code = system_code::comparison_code(threshold_comparisons()[k.index].keyword);
        return expand(code->expression, a, fmt::format("O::splat({})", lit(k.value)));
      }
      case Op::both: return fmt::format("O::both({}, {})", a, b);
      case Op::either: return fmt::format("O::either({}, {})", a, b);
      case Op::pick: return fmt::format("O::pick({}, {}, {})", a, b, name(k.c));
      case Op::rank: return fmt::format("place{}[{}]", k.index, k.b);
      case Op::defuzzify:
      case Op::finish: break;
    }
    return {};
  }

  /// A Highest or Lowest block's places, all its rules' at once (ranking() in the helpers).
  void rank(std::string& body, std::uint32_t id) {
    const SystemProgram::Ranking& ranking = p_.rankings[id];
    std::string degrees;
    for (const Slot d : ranking.degrees) degrees += fmt::format("{}{}", degrees.empty() ? "" : ", ", name(d));
    body_line(body, "  T place{}[{}]{{}};  // {}: the place at which each rule triggers, {} where it does not", id, ranking.degrees.size(),
              ranking.greatest_first ? "Highest" : "Lowest", ranking.degrees.size());
    body_line(body, "  rank<O, {}, {}>({{{}}}, place{});", ranking.greatest_first ? "true" : "false", ranking.places, degrees, id);
  }

  std::string parameters(const Term& t) const {
    std::string out;
    for (const double v : t.parameters) out += fmt::format("{}{}", out.empty() ? "" : ", ", lit(v));
    return out;
  }

  std::string membership(const Term& t, const std::string& x) {
    const TermSpec& spec = term_specs()[t.spec];
    const auto code = system_code::term_code(spec.keyword);
    if (!code) throw CodegenError(fmt::format("term class {} has no code", spec.keyword));
    calls(code->calls);
    switch (spec.arity) {
      case TermArity::coefficients: {  // Σ c_i · input_i (+ constant), from 0 in order, as the interpreter adds
        // 0.0 + p is p but for p = -0.0, and then a constant c other than -0.0 makes both sums c:
        // with such a constant the first + is left out, exactly.
        const bool constant = t.parameters.size() > p_.inputs.size();
        const bool from_zero = !constant || (std::signbit(t.parameters.back()) && t.parameters.back() == 0.0) || p_.inputs.empty();
        std::string sum = from_zero ? "O::splat(0.0)" : "";
        for (std::size_t i = 0; i < p_.inputs.size() && i < t.parameters.size(); ++i)
          sum += fmt::format("{}{} * {}", sum.empty() ? "" : " + ", lit(t.parameters[i]), name(input_slots_[i]));
        if (constant) sum += fmt::format(" + {}", lit(t.parameters.back()));
        return sum;
      }
      case TermArity::formula: return formula(t.formula, x);
      case TermArity::pairs: {
        std::vector<double> xs, ys;
        for (std::size_t i = 0; i + 1 < t.parameters.size(); i += 2) xs.push_back(t.parameters[i]), ys.push_back(t.parameters[i + 1]);
        if (!std::is_sorted(xs.begin(), xs.end()))
          throw CodegenError(fmt::format("Discrete term '{}' has its x values out of ascending order: fuzzylite searches them as if sorted, "
                                         "which the compiled search does not reproduce; sort its pairs",
                                         t.name));
        const std::size_t id = discretes_.size();
        discretes_.push_back({xs, ys});
        helpers_.insert(std::string(spec.keyword));
        return fmt::format("discrete<O, {}>({}, discrete{}_x, discrete{}_y, {})", xs.size(), x, id, id, lit(t.height));
      }
      case TermArity::fixed: break;
    }
    if (spec.keyword == "Constant") return fmt::format("O::splat({})", lit(t.parameters[0]));
    helpers_.insert(std::string(spec.keyword));
    std::string nears;
    if (code->near_parameters)
      for (const double v : t.parameters) nears += fmt::format(", near<scalar>{{{}}}", near_list(v));
    return fmt::format("{}<O{}>({}, {}, {}{})", lower(spec.keyword), divisor({&t}), x, parameters(t), lit(t.height), nears);
  }

  /// How the terms of one call divide by their widths, as the helper's `divisor` argument
  /// (empty for a helper that takes none): by nothing where every width is 1, by multiplying
  /// with the reciprocal where every width is a power of two whose reciprocal is a number of the
  /// header's scalar (x / w and x * (1 / w) are then one rounding of one quotient), else dividing.
  std::string divisor(std::initializer_list<const Term*> terms) const {
    const auto widths = system_code::term_code(term_specs()[(*terms.begin())->spec].keyword)->widths;
    if (widths.empty()) return "";
    bool ones = true, powers = true;
    for (const Term* t : terms)
      for (const system_code::Width& w : widths) {
        const auto [one, power] = single_ ? width_kind<float>(*t, w) : width_kind<double>(*t, w);
        ones = ones && one;
        powers = powers && power;
      }
    return ones ? ", divisor::one" : powers ? ", divisor::power_of_two" : ", divisor::any";
  }
  /// Whether a term's width, in F as the header computes it, is 1, and whether it is a power of two with an exact reciprocal.
  template <class F>
  static std::pair<bool, bool> width_kind(const Term& t, const system_code::Width& w) {
    const F low = static_cast<F>(t.parameters[w.low]), high = static_cast<F>(t.parameters[w.high]);
    const F inf = std::numeric_limits<F>::infinity();
    const F width = (w.rise ? low == -inf : high == inf) ? F(1) : F(high - low);
    int exponent = 0;
    const bool power = std::isfinite(width) && std::fabs(std::frexp(width, &exponent)) == F(0.5) && F(F(1) / width) * width == F(1);
    return {width == F(1), power};
  }

  /// A number's near<P> numbers (see near_numbers), in the header's scalar.
  std::array<double, 4> near_of(double v) const {
    if (single_) return near_numbers<float>(static_cast<float>(v), static_cast<float>(p_.tolerance.epsilon));
    return near_numbers<double>(v, p_.tolerance.epsilon);
  }
  std::string near_list(double v) const {
    const std::array<double, 4> n = near_of(v);
    return fmt::format("{}, {}, {}, {}", lit(n[0]), lit(n[1]), lit(n[2]), lit(n[3]));
  }

  /// Two terms of one class in one call, their numbers as vectors: the first's in lane 0.
  std::string membership(const Term& first, const Term& second, const std::string& x) {
    std::string numbers;
    for (std::size_t i = 0; i <= first.parameters.size(); ++i) {
      const double a = i < first.parameters.size() ? first.parameters[i] : first.height;
      const double b = i < second.parameters.size() ? second.parameters[i] : second.height;
      numbers += fmt::format(", T{{{}, {}}}", lit(a), lit(b));
    }
    if (system_code::term_code(term_specs()[first.spec].keyword)->near_parameters)
      for (std::size_t i = 0; i < first.parameters.size(); ++i) {
        const std::array<double, 4> a = near_of(first.parameters[i]), b = near_of(second.parameters[i]);
        numbers += fmt::format(", near<T>{{T{{{}, {}}}, T{{{}, {}}}, T{{{}, {}}}, T{{{}, {}}}}}", lit(a[0]), lit(b[0]), lit(a[1]), lit(b[1]), lit(a[2]),
                               lit(b[2]), lit(a[3]), lit(b[3]));
      }
    return fmt::format("{}<O{}>({}{})", lower(term_specs()[first.spec].keyword), divisor({&first, &second}), x, numbers);
  }

  /// The postfix formula as one expression; an output reads its value as it stands at this point.
  std::string formula(const Formula& f, const std::string& x) {
    std::vector<std::string> stack;
    const auto functions = formula_function_specs();
    for (const FormulaStep& step : f.steps) {
      switch (step.kind) {
        case FormulaStep::Kind::number: stack.push_back(fmt::format("O::splat({})", lit(step.number))); break;
        case FormulaStep::Kind::argument: stack.push_back(x); break;
        case FormulaStep::Kind::input: stack.push_back(name(input_slots_[step.index])); break;
        case FormulaStep::Kind::output:
          stack.push_back(step.index < finished_.size() && finished_[step.index] ? name(p_.outputs[step.index].value)
                                                                                   : fmt::format("memory.value.{}", p_.outputs[step.index].name));
          break;
        case FormulaStep::Kind::function: {
          const auto& spec = functions[step.index];
          const auto code = system_code::formula_code(spec.keyword);
          if (!code) throw CodegenError(fmt::format("formula function {} has no code", spec.keyword));
          calls(code->calls);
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

  /// How an output's set is folded at a sample. fuzzylite folds the activated terms only:
  /// y = S(y, T(table, degree)) for each that fired. Where the tables are finite and
  /// not below +0, T is Minimum or AlgebraicProduct and S Maximum or AlgebraicSum, an
  /// activation that did not fire may enter with degree +0 instead, which leaves y as
  /// it is (T(t, +0) = +0 and S(y, +0) = y for every y the fold reaches), so no select
  /// is needed; with Minimum and Maximum on numbers, fuzzylite's NaN-skipping min and max
  /// are the plain instructions.
  struct FoldPlan {
    bool zero_degree = false;  ///< non-fired activations enter with degree +0
    /// S is Maximum and each implied value a number >= +0 that is never -0, or NaN (an
    /// AlgebraicProduct by an infinite degree): fuzzylite's max skips the NaN, and
    /// O::max(implied, y), implied > y ? implied : y, returns y for it; y stays a number >= +0.
    bool max_fold = false;
    std::vector<bool> plain_min;  ///< per activation: T is Minimum of two numbers
  };

  FoldPlan plan(const SystemProgram::Output& out) const {
    FoldPlan plan;
    bool tables_clean = true;
    for (const auto& table : out.tables)
      for (const double t : table) tables_clean = tables_clean && std::isfinite(t) && t >= 0 && !std::signbit(t);
    const std::string_view s = snorm_specs()[out.aggregation].keyword;
    plan.zero_degree = tables_clean && (s == "Maximum" || s == "AlgebraicSum");
    for (const auto& a : out.activations) {
      const std::string_view t = tnorm_specs()[a.implication].keyword;
      plan.zero_degree = plan.zero_degree && (t == "Minimum" || t == "AlgebraicProduct");
      plan.plain_min.push_back(tables_clean && t == "Minimum");
    }
    plan.max_fold = plan.zero_degree && s == "Maximum";
    return plan;
  }

  /// The degree an activation enters the fold with (see FoldPlan), named once per output.
  std::string degree_of(std::size_t o, std::size_t k) const { return fmt::format("degree{}_{}", o, k); }

  /// Lines folding the set into `y` (already splat(0)) in arithmetic `ops` ("O" or "W"),
  /// `sample(table)` the table's value at this sample, `degree(k)` and `fired(k)` the
  /// activation's in that arithmetic; `indent` before each line.
  template <class Sample, class Degree, class Fired>
  void fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, std::string_view ops,
            std::string_view value, std::string_view indent, Sample sample, Degree degree, Fired fired, const std::vector<bool>& active = {}) {
    const FoldPlan fold_plan = plan(out);
    const auto in = [&](const std::string& text) {  // the spec's code spelled for `ops`
      std::string spelled;
      std::size_t from = 0;
      for (std::size_t at; (at = text.find("O::", from)) != std::string::npos; from = at + 1) spelled.append(text, from, at - from).append(ops);
      return spelled.append(text, from);
    };
    const auto aggregate = system_code::snorm_code(snorm_specs()[out.aggregation].keyword);
    const std::vector<bool> read = folded(out);
    bool first = true;
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      if (!read[k] || (!active.empty() && !active[k])) continue;
      const auto& a = out.activations[k];
      const std::string t = sample(fmt::format("table{}_{}", o, a.table));
      const std::string implied = fmt::format("{}_{}", y, k);
      const std::string implication = fold_plan.plain_min[k] ? fmt::format("{}::min({}, {})", ops, t, degree(k))
                                                             : in(expand(system_code::tnorm_code(tnorm_specs()[a.implication].keyword)->expression, t, degree(k)));
      body_line(body, "{}const {} {} = {};  // {}", indent, value, implied, implication, p_.terms[a.term].name);
      const std::string_view aggregation = k == 0 && !aggregate->from_zero.empty() ? aggregate->from_zero : aggregate->expression;
      // A minimum is never NaN: max(+0, the first) is the first.
      const std::string combined = !fold_plan.max_fold             ? in(expand(aggregation, y, implied))
                                   : first && fold_plan.plain_min[k] ? implied
                                                                     : fmt::format("{}::max({}, {})", ops, implied, y);
      first = false;
      if (fold_plan.zero_degree)
        body_line(body, "{}{} = {};", indent, y, combined);
      else
        body_line(body, "{}{} = {}::pick({}, {}, {});", indent, y, ops, fired(k), combined, y);
    }
  }

  /// The first phase for one evaluation: the set at every sample, a vector of samples at a
  /// time (the degrees broadcast), into set[] (and set_high[], the bisector's second grid).
  /// The batch form folds per sample instead, its lanes being states.
  void sample_set(std::string& body, const SystemProgram::Output& out, std::size_t o, bool high_grid) {
    degrees(body, out, o);
    const std::size_t padded = (static_cast<std::size_t>(out.defuzzifier.resolution) + 7) / 8 * 8;
    body_line(body, "    [[maybe_unused]] alignas(64) scalar set{}[{}];", o, padded);
    if (high_grid) body_line(body, "    [[maybe_unused]] alignas(64) scalar set_high{}[{}];", o, padded);
    body_line(body, "    if constexpr (O::width == 1) {{");
    body_line(body, "      using W = vector_ops<wide>;");
    wide_degrees(body, out, o);
    for (const bool high : {false, true}) {
      if (high && !high_grid) continue;
      body_line(body, "      for (std::size_t i = 0; i < {}; i += W::width) {{", padded);
      wide_fold(body, out, o, "y", high ? " + samples" : "");
      body_line(body, "        W::store({}{} + i, y);", high ? "set_high" : "set", o);
      body_line(body, "      }}");
    }
    body_line(body, "    }}");
  }

  /// The degrees the activations enter the fold with, where a non-fired one enters as +0.
  /// Under max_fold, activations of one term fold as one: max(min(t, a), min(t, b)) is
  /// min(t, max(a, b)) and max(t · a, t · b) is t · max(a, b) (t >= +0, and a rounded product
  /// is monotonic; a NaN, 0 · inf, is skipped either way and would have met only +0), so the
  /// term's last activation carries the largest of their degrees and the others are not folded.
  void degrees(std::string& body, const SystemProgram::Output& out, std::size_t o) {
    if (!plan(out).zero_degree) return;
    const bool merged = plan(out).max_fold;
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      const auto& a = out.activations[k];
      const std::string kept = fmt::format("O::keep({}, {})", name(a.fired), name(a.degree));
      std::size_t same = k;  // the term's activation before this one, if any
      for (std::size_t j = 0; j < k; ++j)
        if (merged && out.activations[j].table == a.table) same = j;
      if (same == k)
        body_line(body, "    const T {} = {};", degree_of(o, k), kept);
      else
        body_line(body, "    const T {} = O::max({}, {});  // {} again", degree_of(o, k), degree_of(o, same), kept, p_.terms[a.term].name);
    }
  }

  /// Which activations the fold reads: all, or under max_fold each term's last (see degrees).
  std::vector<bool> folded(const SystemProgram::Output& out) const {
    std::vector<bool> read(out.activations.size(), true);
    if (!plan(out).max_fold) return read;
    for (std::size_t k = 0; k < out.activations.size(); ++k)
      for (std::size_t j = k + 1; j < out.activations.size(); ++j)
        if (out.activations[j].table == out.activations[k].table) read[k] = false;
    return read;
  }

  /// For one evaluation's fold a vector of samples at a time (in W, declared here): each
  /// degree (and mask) in every lane.
  void wide_degrees(std::string& body, const SystemProgram::Output& out, std::size_t o) {
    const FoldPlan fold_plan = plan(out);
    const std::vector<bool> read = folded(out);
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      if (!read[k]) continue;
      const auto& a = out.activations[k];
      body_line(body, "      const typename W::value {} = W::splat({}[0]);", wide_degree(o, k), fold_plan.zero_degree ? degree_of(o, k) : name(a.degree));
      if (!fold_plan.zero_degree) body_line(body, "      const typename W::mask {} = typename W::mask{{}} + {}[0];", wide_fired(o, k), name(a.fired));
    }
  }
  std::string wide_degree(std::size_t o, std::size_t k) const { return fmt::format("w_degree{}_{}", o, k); }
  std::string wide_fired(std::size_t o, std::size_t k) const { return fmt::format("w_fired{}_{}", o, k); }

  /// `y`, the set at the W::width samples from i (of the grid `offset` further on).
  void wide_fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, const std::string& offset) {
    body_line(body, "        typename W::value {} = W::splat(0.0);", y);
    fold(body, out, o, y, "W", "typename W::value", "        ", [&](const std::string& table) { return fmt::format("W::load({}{} + i)", table, offset); },
         [&](std::size_t k) { return wide_degree(o, k); }, [&](std::size_t k) { return wide_fired(o, k); });
  }

  /// `y`, the set at sample `index` (an integer mask-lane count when `gathered`), in O:
  /// from set[] for one evaluation, folded here for the batch.
  void set_at(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, const std::string& index, bool gathered,
              bool high) {
    const std::string array = fmt::format("{}{}", high ? "set_high" : "set", o);
    body_line(body, "      T {};", y);
    body_line(body, "      if constexpr (O::width == 1) {{");
    body_line(body, "        {} = {};", y, gathered ? fmt::format("O::gather({}, {})", array, index) : fmt::format("O::broadcast({} + {})", array, index));
    body_line(body, "      }} else {{");
    body_line(body, "        {} = O::splat(0.0);", y);
    lane_fold(body, out, o, y, "        ", [&](const std::string& table) {
      const std::string at = fmt::format("{}{}", table, high ? " + samples" : "");
      return gathered ? fmt::format("O::gather({}, {})", at, index) : fmt::format("O::broadcast({} + {})", at, index);
    });
    body_line(body, "      }}");
  }

  /// `y` folded in O (its lanes states), `sample(table)` reading each table at the sample.
  template <class Sample>
  void lane_fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, std::string_view indent, Sample sample,
                 const std::vector<bool>& active = {}) {
    const FoldPlan fold_plan = plan(out);
    fold(
        body, out, o, y, "O", "T", indent, sample, [&](std::size_t k) { return fold_plan.zero_degree ? degree_of(o, k) : name(out.activations[k].degree); },
        [&](std::size_t k) { return name(out.activations[k].fired); }, active);
  }

  /// Samples [begin, end) and the activations folded there (`active`, one flag each).
  struct SampleRun {
    std::size_t begin, end;
    std::vector<bool> active;
  };

  /// The runs of samples over which the same activations' tables are not all +0. Under
  /// max_fold an activation adds nothing at a sample where its table is +0 (min(+0, degree)
  /// and +0 · degree are +0, or NaN, and max(+0 or NaN, y) is y for y >= +0), so each run folds
  /// only its own. Otherwise one run of every sample and every activation.
  std::vector<SampleRun> sample_runs(const SystemProgram::Output& out) const {
    const std::size_t samples = static_cast<std::size_t>(out.defuzzifier.resolution), n = out.activations.size();
    if (!plan(out).max_fold) return {SampleRun{0, samples, std::vector<bool>(n, true)}};
    std::vector<std::pair<std::size_t, std::size_t>> support;  // per activation: [first, last] nonzero, or first > last
    std::vector<std::size_t> cuts{0, samples};
    const std::vector<bool> read = folded(out);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& table = out.tables[out.activations[k].table];
      std::size_t first = samples, last = 0;
      for (std::size_t i = 0; i < samples && read[k]; ++i)
        if (table[i] != 0) first = std::min(first, i), last = i;
      support.emplace_back(first, last);
      if (first <= last) cuts.insert(cuts.end(), {first, last + 1});
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<SampleRun> runs;
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      SampleRun run{cuts[c], cuts[c + 1], {}};
      for (const auto& [first, last] : support) run.active.push_back(first <= last && first < run.end && last >= run.begin);
      if (!runs.empty() && runs.back().active == run.active)
        runs.back().end = run.end;
      else
        runs.push_back(std::move(run));
    }
    return runs;
  }

  /// The defuzzifiers that scan the samples once in order, reading each sample's value and x.
  static bool sequential_scan(std::string_view keyword) {
    return keyword == "Centroid" || keyword == "MeanOfMaximum" || keyword == "SmallestOfMaximum" || keyword == "LargestOfMaximum";
  }

  /// A sequential scan in code: its running values' declarations, the step at one sample
  /// (reading `y`, the set there, and `x`, the sample's x) and the result.
  struct ScanCode {
    std::string start, step, result;
  };

  /// The scan `keyword` does, its result into `r`; `low` and `high` are the range's ends in T.
  /// `lanes_free`: one output in one evaluation, whose second lane the centroid may use.
  ScanCode scan(std::string_view keyword, bool finite, const std::string& low, const std::string& high, const std::string& r,
                bool lanes_free = false) {
    ScanCode c;
    if (keyword == "Centroid" && lanes_free) {  // the same two sums, one vector addition a sample (y * 1.0 is y)
      body_line(c.start, "T sums = O::splat(0.0);  // the moment in the first lane, the area in the second");
      body_line(c.step, "sums = sums + y * T{{x[0], 1.0}};");
      body_line(c.result, "{} = T{{sums[0] / sums[1]}};", r);
    } else if (keyword == "Centroid") {
      body_line(c.start, "T area = O::splat(0.0), moment = O::splat(0.0);");
      body_line(c.step, "moment = moment + y * x;");
      body_line(c.step, "area = area + y;");
      body_line(c.result, "{} = moment / area;", r);
    } else if (keyword == "SmallestOfMaximum" || keyword == "LargestOfMaximum") {
      const bool smallest = keyword == "SmallestOfMaximum";
      // gt(y, y_max) and ge(y, y_max); on finite numbers d >= e and d > -e, d = y - y_max
      const std::string higher = !finite ? fmt::format("O::{}(y, y_max)", smallest ? "gt" : "ge")
                                         : (smallest ? "(y - y_max) >= O::splat(tolerance)" : "(y - y_max) > O::splat(-tolerance)");
      body_line(c.start, "T y_max = O::splat(-1.0), x_at = {};", smallest ? low : high);
      body_line(c.step, "const M higher = {};", higher);
      body_line(c.step, "x_at = O::pick(higher, x, x_at);");
      body_line(c.step, "y_max = O::pick(higher, y, y_max);");
      body_line(c.result, "{} = x_at;", r);
    } else {  // MeanOfMaximum
      body_line(c.start, "T y_max = O::splat(-1.0), x_smallest = {}, x_largest = {};", low, high);
      std::string moves, plateau;  // where x_largest moves to x; same_plateau's next value
      if (finite) {
        // The set is a finite number at every sample, so with d = y - y_max computed once
        // fuzzylite's three tests are d >= e (gt), |d| < e (eq) and d <= -e (lt), exclusive
        // (an infinite d is gt or lt). Then the plateau goes on where gt, or where it was on
        // and not lt (d > -e), and ends where lt: it is on exactly where fuzzylite moves x_largest.
        body_line(c.start, "M same_plateau = O::never();  // on the first plateau at the maximum");
        body_line(c.step, "const T d = y - y_max;");
        body_line(c.step, "const M higher = d >= O::splat(tolerance);");
        body_line(c.step, "const M on = O::either(higher, O::both(same_plateau, d > O::splat(-tolerance)));");
        moves = "on";
        plateau = "on";
      } else {
        body_line(c.start, "T same_plateau = O::splat(0.0);  // 1 while on the first plateau at the maximum (a value: GCC splits loop-carried masks)");
        body_line(c.step, "const M higher = O::gt(y, y_max);");
        body_line(c.step, "const M level = O::both(O::negate(higher), O::both(same_plateau > O::splat(0.5), O::eq(y, y_max)));");
        body_line(c.step, "const M lower = O::both(O::negate(O::either(higher, level)), O::lt(y, y_max));");
        moves = "O::either(higher, level)";
        plateau = "O::pick(higher, O::splat(1.0), O::pick(lower, O::splat(0.0), same_plateau))";
      }
      body_line(c.step, "x_smallest = O::pick(higher, x, x_smallest);");
      body_line(c.step, "x_largest = O::pick({}, x, x_largest);", moves);
      body_line(c.step, "y_max = O::pick(higher, y, y_max);");
      body_line(c.step, "same_plateau = {};", plateau);
      body_line(c.result, "{} = 0.5 * (x_largest + x_smallest);", r);
    }
    return c;
  }

  static void indented(std::string& body, const std::string& lines, const std::string& indent) {
    for (std::size_t at = 0; at < lines.size(); at = lines.find('\n', at) + 1) body += indent + lines.substr(at, lines.find('\n', at) + 1 - at);
  }

  /// One evaluation's scan of one output (`outs` = {o}) or of two side by side in its two
  /// lanes: each vector of W::width samples is folded, then stepped through sample by sample
  /// in order, so the folds run beside the scan's chain rather than before it (a whole set
  /// first and then the scan took up to 1.5 times as long).
  void scan_vectors(std::string& body, const std::vector<std::size_t>& outs, const ScanCode& code) {
    body_line(body, "      using W = vector_ops<wide>;");
    for (const std::size_t o : outs) wide_degrees(body, p_.outputs[o], o);
    indented(body, code.start, "      ");
    vectors_then_samples(
        body, [&] { for (const std::size_t o : outs) wide_fold(body, p_.outputs[o], o, fmt::format("set{}", o), ""); },
        [&] {
          if (outs.size() == 1) {
            body_line(body, "          const T y = O::splat(set{}[j]), x = O::broadcast(x{} + i + j);", outs[0], outs[0]);
          } else {
            body_line(body, "          const T y{{set{}[j], set{}[j]}}, x = O::pair(x{} + i + j, x{} + i + j);", outs[0], outs[1], outs[0], outs[1]);
          }
          indented(body, code.step, "          ");
        });
  }

  /// The samples W::width at a time: whole vectors from i, then the rest (if any) at i = whole.
  /// For each vector `fold` writes its code, then `step` that of each of its samples, i + j, in
  /// order (unrolled).
  template <class Fold, class Step>
  void vectors_then_samples(std::string& body, Fold fold, Step step) {
    body_line(body, "      constexpr std::size_t whole = samples / W::width * W::width;  // the samples in whole vectors; the rest after");
    for (const bool rest : {false, true}) {
      if (rest) {
        body_line(body, "      if constexpr (whole < samples) {{");
        body_line(body, "        constexpr std::size_t i = whole;");
      } else {
        body_line(body, "      for (std::size_t i = 0; i < whole; i += W::width) {{");
      }
      fold();
      body_line(body, "#pragma GCC unroll 16");
      body_line(body, "        for (std::size_t j = 0; j < {}; ++j) {{", rest ? "samples - whole" : "W::width");
      step();
      body_line(body, "        }}");
      body_line(body, "      }}");
    }
  }

  /// One evaluation's smallest, largest or mean of maximum over finite sets (`outs` = {o}, or
  /// two side by side in the two lanes), into `r`, on thresholds: over a maximum of minimums
  /// from +0 (a number >= -0.0 at every sample) fuzzylite's gt(y, y_max) is y >= above_max,
  /// the least value gt of y_max, and gt(y_max, y) is y_max >= above, y's own (O::gt_from,
  /// computed a vector of samples at a time beside the scan). So the chain from one sample to
  /// the next is a comparison and a select, where with d = y - y_max it was a subtraction more.
  /// The scan carries only the maximum (and its threshold) and `last`, the last sample where it
  /// moved: that is where x_smallest moves, and the largest of maximum's x_largest. For the
  /// mean, x_largest then runs on over the plateau from `last` up to the first sample lt the
  /// maximum, and that one is found afterwards from the thresholds kept in `above_at`.
  void maximum_vectors(std::string& body, const std::vector<std::size_t>& outs, std::string_view keyword, const std::string& r) {
    const bool mean = keyword == "MeanOfMaximum", largest = keyword == "LargestOfMaximum";
    thresholds_ = true;
    body_line(body, "      using W = vector_ops<wide>;");
    for (const std::size_t o : outs) wide_degrees(body, p_.outputs[o], o);
    if (largest)
      body_line(body, "      T y_max = O::splat(-1.0), last = O::splat(0.0);  // last: the last sample where ge(y, y_max)");
    else
      body_line(body, "      T above_max = O::splat({}), {}last = O::splat(0.0);  // the least value gt(value, y_max); the last sample where gt(y, y_max)",
                lit(near_of(-1.0)[3]), mean ? "y_max = O::splat(-1.0), " : "");
    body_line(body, "      T sample = O::splat(0.0);  // the sample's number, counted beside the scan");
    for (const std::size_t o : outs) {  // read back a sample at a time: loads, where taking lanes out of vectors took shuffles
      body_line(body, "      scalar set_at{}[samples + W::width];", o);
      body_line(body, "      scalar above_at{}[samples + W::width];  // each sample's least value gt(value, y)", o);
    }
    vectors_then_samples(
        body,
        [&] {
          for (const std::size_t o : outs) {
            wide_fold(body, p_.outputs[o], o, fmt::format("set{}", o), "");
            body_line(body, "        W::store(set_at{0} + i, set{0});", o);
            body_line(body, "        W::store(above_at{0} + i, W::gt_from(set{0}));", o);
          }
        },
        [&] {
          if (outs.size() == 1)
            body_line(body, "          const T y = O::splat(set_at{0}[i + j]), above = O::splat(above_at{0}[i + j]);", outs[0]);
          else
            body_line(body, "          const T y = O::pair(set_at{0} + i + j, set_at{1} + i + j), above = O::pair(above_at{0} + i + j, above_at{1} + i + j);", outs[0],
                      outs[1]);
          if (largest) {
            body_line(body, "          const M higher = y_max < above;");
          } else {
            body_line(body, "          const M higher = y >= above_max;");
            body_line(body, "          above_max = O::pick(higher, above, above_max);");
          }
          if (largest || mean) body_line(body, "          y_max = O::pick(higher, y, y_max);");  // the smallest needs only `last`
          body_line(body, "          last = O::pick(higher, sample, last);");
          body_line(body, "          sample = sample + O::splat(1.0);");
        });
    std::vector<std::string> smallest, largest_x;
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::size_t o = outs[k];
      smallest.push_back(fmt::format("x{}[std::ptrdiff_t(last[{}])]", o, k));  // (a signed conversion: no branch)
      if (!mean) continue;
      // The plateau's end: the first sample after `last` that is lt(y, y_max), or past the last.
      body_line(body, "      std::ptrdiff_t end{} = samples;", o);
      body_line(body, "      {{");
      body_line(body, "        const typename W::value top = W::splat(y_max[{0}]), from = W::splat(last[{0}]), none = W::splat(scalar(samples));", k);
      body_line(body, "        typename W::value first = none, at = W::load(lane_numbers);  // a lane past the samples reads as samples or more");
      body_line(body, "        for (std::size_t i = 0; i < samples; i += W::width) {{");
      body_line(body, "          first = W::min(first, W::pick(W::both(at > from, top >= W::load(above_at{} + i)), at, none));", o);
      body_line(body, "          at = at + W::splat(scalar(W::width));");
      body_line(body, "        }}");
      body_line(body, "        scalar lowest = first[0];");
      body_line(body, "        for (std::size_t k = 1; k < W::width; ++k) lowest = lowest < first[k] ? lowest : first[k];");
      body_line(body, "        end{} = std::ptrdiff_t(lowest);", o);
      body_line(body, "      }}");
      largest_x.push_back(fmt::format("x{}[end{} - 1]", o, o));
    }
    if (mean) {
      lane_numbers_ = true;
      body_line(body, "      {} = 0.5 * (T{{{}}} + T{{{}}});", r, fmt::join(largest_x, ", "), fmt::join(smallest, ", "));
    } else {
      body_line(body, "      {} = T{{{}}};", r, fmt::join(smallest, ", "));
    }
  }

  /// The batch's scan of one output: its lanes are states, so the set is folded sample by
  /// sample, over each run of samples only the activations whose tables are not +0 there. A
  /// centroid skips the samples where the set is +0: the area and moment (never -0, the
  /// samples' x finite) stay as they are.
  void scan_samples(std::string& body, const SystemProgram::Output& out, std::size_t o, const ScanCode& code, bool centroid) {
    indented(body, code.start, "    ");
    const std::vector<SampleRun> runs = sample_runs(out);
    for (const SampleRun& run : runs) {
      std::vector<std::string> terms;
      for (std::size_t k = 0; k < run.active.size(); ++k)
        if (run.active[k]) terms.push_back(p_.terms[out.activations[k].term].name);
      if (terms.empty() && centroid) continue;
      if (runs.size() == 1 && terms.size() == run.active.size())
        body_line(body, "    for (std::size_t i = 0; i < samples; ++i) {{");
      else
        body_line(body, "    for (std::size_t i = {}; i < {}; ++i) {{  // {}", run.begin, run.end, terms.empty() ? "every term is +0" : fmt::format("{}", fmt::join(terms, ", ")));
      body_line(body, "      T y = O::splat(0.0);");
      lane_fold(body, out, o, "y", "      ", [](const std::string& table) { return fmt::format("O::broadcast({} + i)", table); }, run.active);
      body_line(body, "      const T x = O::broadcast(x{} + i);", o);
      indented(body, code.step, "      ");
      body_line(body, "    }}");
    }
  }

  /// A sequential scan of one output.
  void scan_one(std::string& body, const SystemProgram::Output& out, std::size_t o, std::string_view keyword, const std::string& r) {
    const std::string low = fmt::format("O::splat({})", lit(out.low)), high = fmt::format("O::splat({})", lit(out.high));
    const ScanCode code = scan(keyword, finite_set(out), low, high, r), one = scan(keyword, finite_set(out), low, high, r, true);
    degrees(body, out, o);
    if (thresholds(keyword, out)) {
      body_line(body, "    if constexpr (O::width == 1 && vector_ops<wide>::width >= 4) {{  // on thresholds (gt_from); with two lanes the plain scan");
      maximum_vectors(body, {o}, keyword, r);
      body_line(body, "    }} else if constexpr (O::width == 1) {{");
    } else {
      body_line(body, "    if constexpr (O::width == 1) {{");
    }
    scan_vectors(body, {o}, one);
    indented(body, one.result, "      ");
    body_line(body, "    }} else {{");
    std::string samples;
    scan_samples(samples, out, o, code, keyword == "Centroid");
    indented(body, samples, "  ");
    indented(body, code.result, "      ");
    body_line(body, "    }}");
  }

  static constexpr Slot no_partner = static_cast<Slot>(-1);
  static constexpr Slot absorbed = no_partner - 1;

  /// For each defuzzify slot, a later one it shares one evaluation's two lanes with (or
  /// no_partner): both outputs scanned the same way over as many samples, and the later one's
  /// activations ready at the first. Laundry's two 500-sample means of maximum, one chain.
  std::vector<Slot> partners() const {
    std::vector<Slot> partner(p_.code.size(), no_partner);
    std::vector<bool> taken(p_.code.size(), false);
    const auto scanned = [&](std::size_t o) -> std::string_view {
      const Defuzzifier& d = p_.outputs[o].defuzzifier;
      if (d.family != Defuzzifier::Family::integral || !reads_samples(p_.outputs[o]) || !std::isfinite(p_.outputs[o].low + p_.outputs[o].high)) return {};
      const std::string_view keyword = integral_defuzzifier_specs()[d.spec].keyword;
      return sequential_scan(keyword) ? keyword : std::string_view{};
    };
    for (std::size_t a = 0; a < p_.code.size(); ++a) {
      if (p_.code[a].op != Op::defuzzify || taken[a] || scanned(p_.code[a].index).empty()) continue;
      const auto& first = p_.outputs[p_.code[a].index];
      for (std::size_t b = a + 1; b < p_.code.size(); ++b) {
        if (p_.code[b].op != Op::defuzzify || taken[b]) continue;
        const auto& second = p_.outputs[p_.code[b].index];
        bool ready = true;
        for (const auto& act : second.activations) ready = ready && act.degree < a && act.fired < a;
        if (ready && scanned(p_.code[b].index) == scanned(p_.code[a].index) && second.defuzzifier.resolution == first.defuzzifier.resolution &&
            finite_set(second) == finite_set(first)) {
          partner[a] = static_cast<Slot>(b);
          taken[a] = taken[b] = true;
          break;
        }
      }
    }
    return partner;
  }

  /// Whether the header scans the output's samples: its defuzzifier integrates or searches the
  /// set, and some rule concludes it or MATLAB's evalfis defuzzifies it all the same (fuzzylite
  /// gives an output whose set has no term its default, or its previous value, without a scan).
  bool reads_samples(const SystemProgram::Output& out) const {
    const Defuzzifier& d = out.defuzzifier;
    if (d.family == Defuzzifier::Family::fis) return fis_defuzzifier_specs()[d.spec].defuzzify;
    return d.family == Defuzzifier::Family::integral && !out.activations.empty();
  }

  /// The set is a finite number at every sample, compared through a tolerance: a max_fold of
  /// minimums only (each at most its table's finite value).
  bool finite_set(const SystemProgram::Output& out) const {
    const FoldPlan fold_plan = plan(out);
    return fold_plan.max_fold && std::all_of(fold_plan.plain_min.begin(), fold_plan.plain_min.end(), [](bool m) { return m; }) && p_.tolerance.epsilon > 0;
  }

  /// Whether one evaluation scans for the maximum on thresholds (maximum_vectors) where the
  /// vectors are wide: it takes more operations a sample than the plain scan but fewer on its
  /// chain, which pays with four lanes or more (Laundry 12-16% faster with AVX-512) and not with
  /// SSE2's two (22% slower), which keep the plain scan.
  bool thresholds(std::string_view keyword, const SystemProgram::Output& out) const {
    return finite_set(out) && sequential_scan(keyword) && keyword != "Centroid";
  }

  /// Two outputs' integrals: one evaluation scans both at once, the first in lane 0 and the
  /// second in lane 1 (every operation is lane by lane, so each lane's bits are as if alone);
  /// the batch, whose lanes are states, scans them one after the other.
  void paired_integral(std::string& body, Slot first, Slot second) {
    paired_ = true;
    const std::size_t o = p_.code[first].index, q = p_.code[second].index;
    const auto& out = p_.outputs[o];
    const auto& other = p_.outputs[q];
    const std::string_view keyword = integral_defuzzifier_specs()[out.defuzzifier.spec].keyword;
    body_line(body, "  T {}, {};", name(first), name(second));
    body_line(body, "  {{  // {}: {}; {}: {}", out.name, describe(out), other.name, describe(other));
    body_line(body, "    constexpr std::size_t samples = {};", out.defuzzifier.resolution);
    degrees(body, out, o);
    degrees(body, other, q);
    const ScanCode both = scan(keyword, finite_set(out), fmt::format("T{{{}, {}}}", lit(out.low), lit(other.low)),
                               fmt::format("T{{{}, {}}}", lit(out.high), lit(other.high)), "const T side_by_side");
    if (thresholds(keyword, out)) {
      body_line(body, "    if constexpr (O::width == 1 && vector_ops<wide>::width >= 4) {{  // on thresholds: {} in the first lane, {} in the second",
                out.name, other.name);
      maximum_vectors(body, {o, q}, keyword, "const T side_by_side");
      body_line(body, "      {} = side_by_side;", name(first));
      body_line(body, "      {} = T{{side_by_side[1]}};", name(second));
      body_line(body, "    }} else if constexpr (O::width == 1) {{");
    } else {
      body_line(body, "    if constexpr (O::width == 1) {{  // {} in the first lane, {} in the second", out.name, other.name);
    }
    scan_vectors(body, {o, q}, both);
    indented(body, both.result, "      ");
    body_line(body, "      {} = side_by_side;", name(first));
    body_line(body, "      {} = T{{side_by_side[1]}};", name(second));
    body_line(body, "    }} else {{  // one after the other");
    for (const auto& [slot, index] : {std::pair{first, o}, std::pair{second, q}}) {
      const auto& v = p_.outputs[index];
      const ScanCode code = scan(keyword, finite_set(v), fmt::format("O::splat({})", lit(v.low)), fmt::format("O::splat({})", lit(v.high)), name(slot));
      std::string samples;
      scan_samples(samples, v, index, code, keyword == "Centroid");
      body_line(body, "      {{");
      indented(body, samples, "    ");
      indented(body, code.result, "        ");
      body_line(body, "      }}");
    }
    body_line(body, "    }}");
    body_line(body, "  }}");
  }

  void integral(std::string& body, Slot slot, std::size_t o) {
    const auto& out = p_.outputs[o];
    const Defuzzifier& d = out.defuzzifier;
    const bool fis = d.family == Defuzzifier::Family::fis;
    const std::string keyword(fis ? fis_defuzzifier_specs()[d.spec].keyword : integral_defuzzifier_specs()[d.spec].keyword);
    body_line(body, "  T {};", name(slot));
    body_line(body, "  {{  // {}: {}", out.name, describe(out));
    const std::string r = name(slot), xs = fmt::format("x{}", o);
    if (!reads_samples(out)) {  // fuzzylite takes an output's default (or previous value) where its set has no term
      body_line(body, "    {} = O::splat(nan);  // no rule concludes it: never read", r);
      body_line(body, "  }}");
      return;
    }
    body_line(body, "    constexpr std::size_t samples = {};", d.resolution);
    if (!fis && !std::isfinite(out.low + out.high)) {  // fuzzylite's integral defuzzifiers give NaN over an infinite range
      body_line(body, "    {} = O::splat(nan);", r);
      body_line(body, "  }}");
      return;
    }
    if (!fis && sequential_scan(keyword)) {
      scan_one(body, out, o, keyword, r);
      body_line(body, "  }}");
      return;
    }
    sample_set(body, out, o, keyword == "Bisector");
    const auto loop = [&](const std::string& i) { body_line(body, "    for (std::size_t {0} = 0; {0} < samples; ++{0}) {{", i); };
    if (keyword == "Bisector") {
      // Fills from both ends, one sample at a time on the side with less area: the
      // side's next sample is a gather at its count.
      body_line(body, "    T left_area = O::splat(0.0), right_area = O::splat(0.0), x_left = O::splat({}), x_right = O::splat({});", lit(out.low),
                lit(out.high));
      body_line(body, "    M left = O::never(), right = O::never();  // counts: a true mask lane is -1");
      loop("k");
      body_line(body, "      const M to_left = O::le(left_area, right_area);");
      set_at(body, out, o, "y_left", "left", true, false);
      set_at(body, out, o, "y_right", "right", true, true);
      body_line(body, "      x_left = O::pick(to_left, O::gather({}, left), x_left);", xs);
      body_line(body, "      x_right = O::pick(to_left, x_right, O::gather({} + samples, right));", xs);
      body_line(body, "      left_area = O::pick(to_left, left_area + y_left, left_area);");
      body_line(body, "      right_area = O::pick(to_left, right_area, right_area + y_right);");
      body_line(body, "      left -= to_left;");
      body_line(body, "      right -= O::negate(to_left);");
      body_line(body, "    }}");
      body_line(body, "    {} = (left_area * x_right + right_area * x_left) / (left_area + right_area);", r);
    } else if (keyword == "centroid") {
      body_line(body, "    T area = O::splat(0.0), moment = O::splat(0.0);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      area = area + y;");
      body_line(body, "      moment = moment + y * {}[i];", xs);
      body_line(body, "    }}");
      body_line(body, "    {} = O::pick(area == O::splat(0.0), O::splat({}), moment / area);", r, lit((out.low + out.high) / 2));
    } else if (keyword == "bisector") {
      body_line(body, "    T area = O::splat(0.0);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      area = area + y;");
      body_line(body, "    }}");
      body_line(body, "    T running = O::splat(0.0), at = O::splat(samples);");
      body_line(body, "    M found = O::never();");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      running = running + y;");
      body_line(body, "      const M first = O::both(O::negate(found), running >= area / 2.0);");
      body_line(body, "      at = O::pick(first, O::splat(static_cast<scalar>(i)), at);");
      body_line(body, "      found = O::either(found, first);");
      body_line(body, "    }}");
      body_line(body, "    {} = O::pick(area == O::splat(0.0), O::splat({}), {} + {} * at);", r, lit((out.low + out.high) / 2), lit(out.low),
                lit((out.high - out.low) / (d.resolution - 1)));
    } else if (keyword == "mom" || keyword == "som" || keyword == "lom") {
      body_line(body, "    T y_max = O::splat(-inf);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      y_max = O::pick(y_max < y, y, y_max);");
      body_line(body, "    }}");
      if (keyword == "mom") {
        body_line(body, "    T sum = O::splat(0.0), count = O::splat(0.0);");
        loop("i");
        set_at(body, out, o, "y", "i", false, false);
        body_line(body, "      const M top = y == y_max;");
        body_line(body, "      sum = O::pick(top, sum + static_cast<scalar>(i), sum);");
        body_line(body, "      count = O::pick(top, count + 1.0, count);");
        body_line(body, "    }}");
        body_line(body, "    {} = {} + {} * sum / count;", r, lit(out.low), lit((out.high - out.low) / (d.resolution - 1)));
      } else {
        // MATLAB picks among the maxima by |x|, the first in order on a tie, from ±(2^31 - 1).
        const bool smallest = keyword == "som";
        body_line(body, "    T best = O::splat({}), at = O::splat(0.0);", smallest ? "2147483647.0" : "-2147483647.0");
        loop("i");
        set_at(body, out, o, "y", "i", false, false);
        body_line(body, "      const T magnitude = O::splat(std::fabs({}[i]));", xs);
        body_line(body, "      const M better = O::both(y == y_max, best {} magnitude);", smallest ? ">" : "<");
        body_line(body, "      best = O::pick(better, magnitude, best);");
        body_line(body, "      at = O::pick(better, O::splat(static_cast<scalar>(i)), at);");
        body_line(body, "    }}");
        body_line(body, "    {} = {} + {} * at;", r, lit(out.low), lit((out.high - out.low) / (d.resolution - 1)));
      }
    } else {
      throw CodegenError(fmt::format("defuzzifier {} has no code", keyword));
    }
    body_line(body, "  }}");
  }

  void finish(std::string& body, Slot slot, const SystemProgram::Instruction& k) {
    const auto& out = p_.outputs[k.index];
    const std::string r = name(slot), a = name(k.a);
    body_line(body, "  // {}: its value", out.name);
    if (p_.stateful) body_line(body, "  memory.last_finite.{0} = O::pick(O::isfinite(memory.value.{0}), memory.value.{0}, memory.last_finite.{0});", out.name);
    std::string fallback = fmt::format("O::splat({})", lit(out.default_value));
    if (p_.semantics == Semantics::matlab) {
      body_line(body, "  T {} = O::pick({}, {}, {});", r, name(p_.any_rule_fired), a, fallback);
    } else {
      if (out.lock_previous)
        fallback = fmt::format("O::pick(O::isnan(memory.last_finite.{0}), {1}, memory.last_finite.{0})", out.name, fallback);
      body_line(body, "  T {} = O::pick({}, {}, {});", r, name(out.any_fired), a, fallback);
    }
    if (out.lock_range) body_line(body, "  {0} = O::lock({0}, {1}, {2});", r, lit(out.low), lit(out.high));
    if (p_.stateful) body_line(body, "  memory.value.{} = {};", out.name, r);
    if (finished_.size() <= k.index) finished_.resize(k.index + 1, false);
    finished_[k.index] = true;
  }

  // ---- around the body

  void prelude() {
    line("namespace detail {{");
    line("constexpr scalar tolerance = {};  // fuzzylite's macheps: values closer than this are equal", lit(p_.tolerance.epsilon));
    line("constexpr scalar nan = std::numeric_limits<scalar>::quiet_NaN();");
    line("constexpr scalar inf = std::numeric_limits<scalar>::infinity();");
    line("}}  // namespace detail");
    line("");
  }

  void structs() {
    line("/// The inputs, in the order of {}.", std::filesystem::path(p_.source).filename().string());
    line("struct Inputs {{");
    for (const auto& v : p_.inputs) line("  scalar {};", v.name);
    line("}};");
    line("");
    line("struct Outputs {{");
    for (const auto& v : p_.outputs) line("  scalar {};", v.name);
    line("}};");
    line("");
    if (p_.stateful) {
      std::string nans;
      for (std::size_t o = 0; o < p_.outputs.size(); ++o) nans += fmt::format("{}detail::nan", o == 0 ? "" : ", ");
      line("/// What one stream of evaluations carries from each to the next (fuzzylite keeps it in its");
      line("/// Engine): each output's value, and its last finite one, which lock-previous falls back on.");
      line("struct State {{");
      line("  Outputs value{{{}}};", nans);
      line("  Outputs last_finite{{{}}};", nans);
      line("}};");
    } else {
      line("/// Nothing to carry from one evaluation to the next: no output locks its previous value and");
      line("/// no formula reads an output. Here so that code over any fuzzc header can pass one.");
      line("struct State {{}};");
    }
    line("constexpr bool has_state = {};", p_.stateful ? "true" : "false");
    line("");
  }

  /// The support code in detail:: that the body (written first) found it needs.
  void helpers() {
    SupportNeeds needs;
    needs.single = single_;
    needs.tolerance = p_.tolerance.epsilon;
    needs.paired = paired_;
    needs.paired_terms = paired_terms_;
    needs.thresholds = thresholds_;
    needs.ranked = !ranked_.empty();
    needs.libm = libm_;
    needs.helpers = helpers_;
    needs.inverses = inverses_;
    out_ += code(support_code(needs));
  }

  /// The widest vector's lanes: the zeros after each table, so that a last vector of samples reads within it.
  std::size_t pad_lanes() const { return 64 / (single_ ? sizeof(float) : sizeof(double)); }

  void tables() {
    tables_ = true;  // numbers already in the scalar: nothing to rewrite
    if (lane_numbers_) {
      std::vector<double> numbers(pad_lanes());
      for (std::size_t k = 0; k < numbers.size(); ++k) numbers[k] = static_cast<double>(k);
      line("constexpr scalar lane_numbers[] = {{{}}};  // each lane's place in a vector of samples", lst(numbers));
    }
    const auto with_ends_repeated = [](std::vector<double> v) {  // the first and the last once more (see discrete)
      v.insert(v.begin(), v.front());
      v.push_back(v.back());
      return v;
    };
    for (std::size_t d = 0; d < discretes_.size(); ++d) {
      line("constexpr scalar discrete{}_x[] = {{{}}};", d, lst(with_ends_repeated(discretes_[d].first)));
      line("constexpr scalar discrete{}_y[] = {{{}}};", d, lst(with_ends_repeated(discretes_[d].second)));
    }
    for (std::size_t o = 0; o < p_.outputs.size(); ++o) {
      const auto& out = p_.outputs[o];
      const Defuzzifier& d = out.defuzzifier;
      const bool fis = d.family == Defuzzifier::Family::fis;
      if (!reads_samples(out)) continue;
      const bool bisector = !fis && integral_defuzzifier_specs()[d.spec].keyword == "Bisector";
      std::vector<double> xs;
      for (int i = 0; i < d.resolution; ++i) xs.push_back(fis ? matlab_sample(out.low, out.high, d.resolution, i) : fuzzylite_sample(out.low, out.high, d.resolution, i));
      for (int j = 0; bisector && j < d.resolution; ++j) xs.push_back(fuzzylite_sample_from_high(out.low, out.high, d.resolution, j));
      line("// {}: where its defuzzifier samples it{}, and each activated term there", out.name, bisector ? " (from the low end, then from the high end)" : "");
      xs.resize(xs.size() + pad_lanes(), 0.0);  // as the tables: a last vector of samples reads past the end
      line("constexpr scalar x{}[] = {{  // then {} zeros\n    {}}};", o, pad_lanes(), lst(xs));
      std::vector<std::string> names(out.tables.size());
      for (const auto& a : out.activations) names[a.table] = p_.terms[a.term].name;
      for (std::size_t t = 0; t < out.tables.size(); ++t) {
        std::vector<double> padded = out.tables[t];
        const std::size_t zeros = pad_lanes();
        padded.resize(padded.size() + zeros, 0.0);  // the last vector of samples may read past the end
        line("constexpr scalar table{}_{}[] = {{  // {}, then {} zeros\n    {}}};", o, t, names[t], zeros, lst(padded));
      }
    }
    line("");
    tables_ = false;
  }

  void entry_points() {
    const bool state = p_.stateful;
    std::string inputs_lanes, outputs_lanes;
    for (const auto& v : p_.inputs) inputs_lanes += fmt::format("{0}detail::lane{{in.{1}, in.{1}}}", inputs_lanes.empty() ? "" : ", ", v.name);
    for (const auto& v : p_.outputs) outputs_lanes += fmt::format("{}y.{}[0]", outputs_lanes.empty() ? "" : ", ", v.name);
    line("/// The outputs at `in`{}.", state ? ", advancing `state`" : "");
    line("inline Outputs evaluate(const Inputs& in{}) noexcept {{", state ? ", State& state" : "");
    line("  const detail::In<detail::lane> x{{{}}};", inputs_lanes);
    if (state) {
      line("  detail::Memory<detail::lane> memory{{}};");
      for (const auto& v : p_.outputs) {
        line("  memory.value.{0}[0] = state.value.{0};", v.name);
        line("  memory.last_finite.{0}[0] = state.last_finite.{0};", v.name);
      }
    }
    line("  const detail::Out<detail::lane> y = detail::evaluate<detail::vector_ops<detail::lane, 1>>(x{});", state ? ", memory" : "");
    if (state)
      for (const auto& v : p_.outputs) {
        line("  state.value.{0} = memory.value.{0}[0];", v.name);
        line("  state.last_finite.{0} = memory.last_finite.{0}[0];", v.name);
      }
    line("  return Outputs{{{}}};", outputs_lanes);
    line("}}");
    line("");
    if (!state) {
      line("inline Outputs evaluate(const Inputs& in, State&) noexcept {{ return evaluate(in); }}");
      line("");
    }
    line("/// Structure of arrays: n values per input and per output, none overlapping another.");
    line("struct InputArrays {{");
    for (const auto& v : p_.inputs) line("  const scalar* {};", v.name);
    line("}};");
    line("struct OutputArrays {{");
    for (const auto& v : p_.outputs) line("  scalar* {};", v.name);
    line("}};");
    line("");
    line("namespace detail {{");
    line("/// field(p[j]) in lane j: an input's values or a field of the states from p on. Filled in a");
    line("/// vector of its own: GCC 12 warns that lane writes into a member of a value-initialised");
    line("/// struct may read it uninitialised.");
    line("template <class S, class F>");
    line("FUZZC_INLINE wide lanes_of(const S* p, F field) noexcept {{");
    line("  wide v{{}};");
    line("  for (std::size_t j = 0; j < sizeof(wide) / sizeof(scalar); ++j) v[j] = field(p[j]);");
    line("  return v;");
    line("}}");
    line("}}  // namespace detail");
    line("");
    line("/// out[i] = evaluate(in[i]{}) for i < n, FUZZC_BATCH_BYTES of states at a time, each element", state ? ", states[i]" : "");
    line("/// equal to evaluate()'s{}.", state ? " (one State per stream)" : "");
    line("inline void evaluate(const InputArrays& in, const OutputArrays& out, std::size_t n{}) noexcept {{", state ? ", State* states" : "");
    line("  constexpr std::size_t width = sizeof(detail::wide) / sizeof(scalar);");
    // Not i + width <= n: inlined with a constant n, GCC's -O3 then warns of the tail loop's
    // overflow (-Waggressive-loop-optimizations) though it never runs past n.
    line("  const std::size_t whole = n - n % width;  // the states that fill whole vectors");
    line("  std::size_t i = 0;");
    line("  for (; i < whole; i += width) {{");
    line("    detail::In<detail::wide> x{{}};");
    if (state) {
      line("    detail::Memory<detail::wide> memory{{}};");
      for (const auto& v : p_.outputs)
        for (const std::string_view part : {"value", "last_finite"})
          line("    memory.{0}.{1} = detail::lanes_of(states + i, [](const State& s) {{ return s.{0}.{1}; }});", part, v.name);
    }
    for (const auto& v : p_.inputs) line("    x.{0} = detail::lanes_of(in.{0} + i, [](scalar v) {{ return v; }});", v.name);
    line("    const detail::Out<detail::wide> y = detail::evaluate<detail::vector_ops<detail::wide>>(x{});", state ? ", memory" : "");
    line("    for (std::size_t j = 0; j < width; ++j) {{");
    for (const auto& v : p_.outputs) line("      out.{0}[i + j] = y.{0}[j];", v.name);
    if (state)
      for (const auto& v : p_.outputs) {
        line("      states[i + j].value.{0} = memory.value.{0}[j];", v.name);
        line("      states[i + j].last_finite.{0} = memory.last_finite.{0}[j];", v.name);
      }
    line("    }}");
    line("  }}");
    std::string fields;
    for (const auto& v : p_.inputs) fields += fmt::format("{}in.{}[i]", fields.empty() ? "" : ", ", v.name);
    line("  for (; i < n; ++i) {{");
    line("    const Outputs o = evaluate(Inputs{{{}}}{});", fields, state ? ", states[i]" : "");
    for (const auto& v : p_.outputs) line("    out.{0}[i] = o.{0};", v.name);
    line("  }}");
    line("}}");
    line("");
    if (!state) {
      line("inline void evaluate(const InputArrays& in, const OutputArrays& out, std::size_t n, State*) noexcept {{ evaluate(in, out, n); }}");
      line("");
    }
  }

  SystemProgram p_;  ///< a copy, its variables named for C++
  const CodegenOptions& o_;
  std::vector<std::string> renamed_;
  std::string ns_;
  std::string out_;
  std::vector<bool> masks_;
  std::vector<Slot> input_slots_;
  std::vector<bool> finished_;
  std::set<std::string> libm_, helpers_, inverses_;
  std::set<std::uint32_t> ranked_;  // the rankings whose places are computed
  bool single_ = false;             // --scalar float
  bool tables_ = false;             // writing the tables (their numbers are literals of the scalar)
  bool paired_ = false;        // two outputs share one evaluation's lanes somewhere: vector_ops needs pair()
  bool paired_terms_ = false;  // and two terms: vector_ops needs second()
  bool thresholds_ = false;    // a scan reads each sample's gt threshold: vector_ops needs gt_from()
  bool lane_numbers_ = false;  // a scan counts samples a vector at a time: lane_numbers[]
  std::vector<std::pair<std::vector<double>, std::vector<double>>> discretes_;
};

}  // namespace

std::string generate_header(const SystemProgram& program, const CodegenOptions& options) { return SystemWriter(program, options).header(); }

}  // namespace fuzzy
