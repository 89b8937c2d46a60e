#pragma once
// What the C++ and the C header generators share: naming the IR's slots,
// writing numbers and membership ramps, and checking that a name is usable.

#include <fmt/format.h>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/fuzzc_form.hpp"

namespace fuzzy::codegen_detail {

/// Throws CodegenError (at `origin`) when `name` is a keyword of C or C++ or is reserved to
/// the implementation (the C header may be included from C++, so both count).
void check_name(const std::string& name, std::string_view what, std::string_view language, const std::string& origin = {});
/// check_name for a variable of a C++ header, a member of its structs: nor may it be one of the
/// names that header declares for itself (scalar, Inputs, ...).
void check_variable_name(const std::string& name, std::string_view what, const std::string& origin = {});

/// Appends the preprocessor lines that stop a floating-point header compiled with -ffast-math
/// (which GCC and clang announce by __FAST_MATH__), unless the user defines FUZZC_ALLOW_FAST_MATH.
void fast_math_guard(std::string& out);

/// The headers of a program in fuzzc's semantics, written from its fuzzc form
/// (cpp/codegen.cpp, c/codegen_c.cpp): what generate_header and generate_c_header give for it.
[[nodiscard]] std::string fuzzc_header(const FuzzcForm& form, const CodegenOptions& options);
[[nodiscard]] std::string fuzzc_c_header(const FuzzcForm& form, const CodegenOptions& options);

/// A generator's text and the names it gives the IR's values.
class Emitter {
 public:
  /// `zero` and `one` spell the constants 0 and 1 of the scalar type; `nan`
  /// spells a quiet NaN.
  Emitter(const FuzzcForm& program, const CodegenOptions& options, std::string zero, std::string one, std::string nan);

 protected:
  template <class... Args>
  void line(fmt::format_string<Args...> f, Args&&... args) {
    out_ += fmt::format(f, std::forward<Args>(args)...);
    out_ += '\n';
  }
  [[nodiscard]] static std::string upper(std::string s);
  /// A literal of the scalar type ("0.011", "12.0f"), or the NaN spelling.
  [[nodiscard]] std::string number(double v) const;
  /// (x - a) * k; see the definition for why it is spelled as it is.
  [[nodiscard]] std::string ramp(const Ramp& r, const std::string& x) const;
  /// The membership of slot m's term of `x`, with `lo` and `mu` naming the arithmetic.
  [[nodiscard]] std::string membership(std::size_t m, const std::string& x, std::string_view lo, std::string_view mu) const;
  /// One step's expression, with `lo` and `hi` naming the header's min and max.
  [[nodiscard]] std::string step(const FuzzcForm::Step& s, std::string_view lo, std::string_view hi) const { return step(s, lo, hi, names_); }
  [[nodiscard]] std::string step(const FuzzcForm::Step& s, std::string_view lo, std::string_view hi, const std::vector<std::string>& names) const;
  /// The rules that conclude each term, as comments; and the pairwise sums of
  /// Σ act·value and Σ act of `output`.
  void term_comments(const FuzzcForm::Output& output, std::string_view indent, std::string_view open, std::string_view close);
  /// Both over names_ unless given the slots' names.
  [[nodiscard]] std::string numerator(const FuzzcForm::Output& output, const std::string& zero) const { return numerator(output, zero, names_); }
  [[nodiscard]] std::string numerator(const FuzzcForm::Output& output, const std::string& zero, const std::vector<std::string>& names) const;
  [[nodiscard]] std::string denominator(const FuzzcForm::Output& output, const std::string& zero) const { return denominator(output, zero, names_); }
  [[nodiscard]] std::string denominator(const FuzzcForm::Output& output, const std::string& zero, const std::vector<std::string>& names) const;
  [[nodiscard]] std::string source_file() const;
  /// Per slot: whether the activations of `outputs` read it (directly or through other steps).
  [[nodiscard]] std::vector<bool> slots_read(const std::vector<std::size_t>& outputs) const;
  /// Per slot: whether any output reads it. A term no rule tests keeps its membership in the
  /// IR but gets no line in a header (it would be an unused variable).
  [[nodiscard]] std::vector<bool> slots_read() const;

  const FuzzcForm& p_;
  const CodegenOptions& o_;
  bool single_;
  std::vector<std::string> names_;  ///< per slot: memberships INPUT_TERM, steps tN, the constants
  std::string nan_;
  std::string out_;
};

}  // namespace fuzzy::codegen_detail
