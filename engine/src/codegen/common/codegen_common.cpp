#include "common/codegen_common.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "fuzzy/engine/pairwise.hpp"
#include "fuzzy/engine/shortest.hpp"

namespace fuzzy::codegen_detail {
namespace {

// C++20's keywords and C99's that C++ lacks.
constexpr std::array keywords{
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
    "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
    "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
    "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
    "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
    "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short", "signed",
    "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw",
    "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
    "wchar_t", "while", "xor", "xor_eq", "restrict", "_Bool", "_Complex", "_Imaginary"};

// The C++ headers' own names that a variable, a member of their structs, cannot take: the
// types the members are declared with (a member named scalar changes what scalar means in its
// struct, one named T shadows the template parameter) and the structs (no member may name its
// class). The C header prefixes its own.
constexpr std::array cpp_header_names{"scalar", "T", "Inputs", "Outputs", "InputArrays", "OutputArrays", "In", "Out"};

}  // namespace

void check_name(const std::string& name, std::string_view what, std::string_view language, const std::string& origin) {
  const bool keyword = std::find(keywords.begin(), keywords.end(), name) != keywords.end();
  const bool reserved = name.find("__") != std::string::npos || (name.size() > 1 && name[0] == '_' && std::isupper(name[1]));
  if (keyword || reserved)
    throw CodegenError(fmt::format("{} '{}' cannot be a {} name ({}); rename it in the .fuzzy file", what, name, language,
                                   keyword ? "it is a keyword" : "it is reserved to the implementation"),
                       origin);
}

void check_variable_name(const std::string& name, std::string_view what, const std::string& origin) {
  check_name(name, what, "C++", origin);
  if (std::find(cpp_header_names.begin(), cpp_header_names.end(), name) != cpp_header_names.end())
    throw CodegenError(fmt::format("{} '{}' cannot be a C++ name (the header declares it for its own use); rename it in the .fuzzy file", what, name),
                       origin);
}

void fast_math_guard(std::string& out) {
  out += "#if defined(__FAST_MATH__) && !defined(FUZZC_ALLOW_FAST_MATH)\n"
         "#error \"-ffast-math changes this header's results (the compiler may then reorder its sums and drop its NaN tests): "
         "compile it without, or define FUZZC_ALLOW_FAST_MATH to take that\"\n"
         "#endif\n";
}

Emitter::Emitter(const FuzzcForm& program, const CodegenOptions& options, std::string zero, std::string one, std::string nan)
    : p_(program), o_(options), single_(options.scalar == "float"), nan_(std::move(nan)) {
  // Memberships are named INPUT_TERM (a suffix only where two would clash), steps tN.
  names_.assign(p_.slot_count(), "");
  names_[FuzzcForm::zero_slot] = std::move(zero);
  names_[FuzzcForm::one_slot] = std::move(one);
  std::set<std::string> taken;
  for (std::size_t m = 0; m < p_.memberships.size(); ++m) {
    std::string name = fmt::format("{}_{}", p_.inputs[p_.memberships[m].input].name, p_.memberships[m].term);
    if (!taken.insert(name).second) name = fmt::format("{}_{}", name, FuzzcForm::membership_slot(m));
    taken.insert(name);
    names_[FuzzcForm::membership_slot(m)] = name;
  }
  for (std::size_t s = 0; s < p_.steps.size(); ++s) names_[p_.step_slot(s)] = fmt::format("t{}", s);
}

std::string Emitter::upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string Emitter::number(double v) const {
  if (std::isnan(v)) return nan_;
  std::string text = single_ ? shortest(static_cast<float>(v)) : shortest(v);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  if (single_) text += 'f';
  return text;
}

// (x - a) * k with k < 0 is written (a - x) * -k: the same value up to the
// sign of a zero, which the clamp removes. It keeps GCC from seeing x * -k as
// -(x * k), sharing it with a rising edge and branching on the sign. Likewise
// x - 0 is x and x - (-a) is x + a, exactly.
std::string Emitter::ramp(const Ramp& r, const std::string& x) const {
  if (r.slope < 0.0) return fmt::format("({} - {}) * {}", number(r.anchor), x, number(-r.slope));
  if (r.anchor == 0.0) return fmt::format("{} * {}", x, number(r.slope));
  if (r.anchor < 0.0) return fmt::format("({} + {}) * {}", x, number(-r.anchor), number(r.slope));
  return fmt::format("({} - {}) * {}", x, number(r.anchor), number(r.slope));
}

std::string Emitter::membership(std::size_t m, const std::string& x, std::string_view lo, std::string_view mu) const {
  const auto& r = p_.memberships[m].ramps;
  const bool one_edge = r[0].anchor == r[1].anchor && r[0].slope == r[1].slope;
  return fmt::format("{}({})", mu, one_edge ? ramp(r[0], x) : fmt::format("{}({}, {})", lo, ramp(r[0], x), ramp(r[1], x)));
}

std::string Emitter::step(const FuzzcForm::Step& s, std::string_view lo, std::string_view hi, const std::vector<std::string>& names) const {
  const auto code = s.kind == FuzzcForm::StepKind::conjoin ? conjunction_specs[p_.operators.conjunction].code
                                                         : aggregation_specs[p_.operators.aggregation].code;
  return fmt::format(fmt::runtime(code), fmt::arg("a", names[s.a]), fmt::arg("b", names[s.b]), fmt::arg("lo", lo), fmt::arg("hi", hi));
}

void Emitter::term_comments(const FuzzcForm::Output& output, std::string_view indent, std::string_view open, std::string_view close) {
  for (const auto& term : output.terms) {
    line("{}{} {} = {} <- {}{}", indent, open, term.name, number(term.value),
         term.rules.empty() ? "no rule" : fmt::format("{} rule{}:", term.rules.size(), term.rules.size() == 1 ? "" : "s"), close);
    for (const auto& rule : term.rules) line("{}{}   {}{}", indent, open, rule, close);
  }
}

std::string Emitter::numerator(const FuzzcForm::Output& output, const std::string& zero, const std::vector<std::string>& names) const {
  std::vector<std::string> products;  // summed pairwise, as every fuzzc evaluator does
  for (const auto& term : output.terms)
    if (term.value != 0.0) products.push_back(fmt::format("{} * {}", names[term.activation], number(term.value)));
  return pairwise_sum_text(products, zero);
}

std::string Emitter::denominator(const FuzzcForm::Output& output, const std::string& zero, const std::vector<std::string>& names) const {
  std::vector<std::string> activations;
  for (const auto& term : output.terms) activations.push_back(names[term.activation]);
  return pairwise_sum_text(activations, zero);
}

std::string Emitter::source_file() const { return std::filesystem::path(p_.source).filename().string(); }

std::vector<bool> Emitter::slots_read(const std::vector<std::size_t>& outputs) const {
  std::vector<bool> read(p_.slot_count(), false);
  for (const auto o : outputs)
    for (const auto& term : p_.outputs[o].terms) read[term.activation] = true;
  for (std::size_t s = p_.steps.size(); s-- > 0;)
    if (read[p_.step_slot(s)]) read[p_.steps[s].a] = read[p_.steps[s].b] = true;
  return read;
}

std::vector<bool> Emitter::slots_read() const {
  std::vector<std::size_t> all(p_.outputs.size());
  for (std::size_t o = 0; o < all.size(); ++o) all[o] = o;
  return slots_read(all);
}

}  // namespace fuzzy::codegen_detail
