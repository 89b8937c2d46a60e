#pragma once
// What the writers of a System header share (system_writing.cpp): how its code is spelled
// in the header's scalar, slot names, and what its comments say of an output.

#include <fmt/format.h>

#include <array>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy::system_code {

/// A slot that shares its lanes with no other: a term, or an output's integral.
inline constexpr SystemProgram::Slot no_partner = static_cast<SystemProgram::Slot>(-1);

/// How the header's code is spelled in its scalar.
struct Spelling {
  bool single = false;   ///< --scalar float
  double tolerance = 0;  ///< fuzzylite's macheps; 0: MATLAB's exact comparisons

  /// A line of code in the header's scalar: the helpers' and the generators' own constants
  /// and intrinsics are written for double, and in float become float's (2.0f, _mm_min_ps).
  [[nodiscard]] std::string code(std::string text) const;
  /// v as a literal of the scalar.
  [[nodiscard]] std::string lit(double v) const;
  /// For a term's number v, the numbers a `near<P>` holds in the scalar: the x that the
  /// comparisons with v through the tolerance call lt, eq and gt, as bounds {below, low,
  /// high, above} (NaN where there are none).
  [[nodiscard]] std::array<double, 4> near(double v) const;
};

/// Appends one line of code to `body`, spelled in the header's scalar.
template <class... Args>
void append_line(std::string& body, const Spelling& spelling, fmt::format_string<Args...> f, Args&&... args) {
  body += spelling.code(fmt::format(f, std::forward<Args>(args)...));
  body += '\n';
}

/// A slot's name in the evaluation's body.
[[nodiscard]] inline std::string slot_name(SystemProgram::Slot s) { return fmt::format("s{}", s); }

/// A code table's expression (system_code.hpp) with its operands {a} and {b} (and {e}) filled in.
[[nodiscard]] std::string expand(std::string_view code, const std::string& a, const std::string& b, const std::string& e = "");

/// `name` as an identifier of C and C++: what is neither a letter, a digit nor _ becomes _ (a
/// FIS's 'Food-Quality' is Food_Quality), a leading digit gets a v before it, a keyword or a
/// name the headers declare for themselves (scalar, Inputs, ...) a _ after it.
[[nodiscard]] std::string identifier(const std::string& name);
/// Names the program's inputs and outputs as identifier() has them; returns a note for each
/// one changed ("input 'Food-Quality' is Food_Quality"). Throws CodegenError where two
/// variables of a kind would get one name.
std::vector<std::string> name_variables(SystemProgram& program, std::string_view language);

/// Which slots hold masks (a rule fires, a comparison holds) rather than values.
[[nodiscard]] std::vector<bool> mask_slots(const SystemProgram& program);
/// A keyword as its helper is named (Triangle: triangle).
[[nodiscard]] std::string lower(std::string_view keyword);

/// Each input's slot (the IR computes every input once).
[[nodiscard]] std::vector<SystemProgram::Slot> input_slots(const SystemProgram& program);
/// The inputs a term's code names besides its argument: a Linear's first coefficients', a
/// Function's formula's; none for the others.
[[nodiscard]] std::vector<std::size_t> inputs_read(const SystemProgram& program, const Term& term);

/// Which slots a header computes, and how many computed slots (and outputs) read each: marked
/// from the outputs back through each slot's operands, so that what nothing reads (the
/// never-firing mask, MATLAB's any-rule mask under fuzzylite) is left out.
struct Liveness {
  std::vector<bool> used;
  std::vector<std::size_t> readers;
};
[[nodiscard]] Liveness liveness(const SystemProgram& program, const std::vector<SystemProgram::Slot>& input_slots);

/// A Linear term's value as the interpreter sums it, in system_code.hpp's vocabulary: each
/// coefficient times its input from +0 in order, then the constant.
[[nodiscard]] std::string linear_code(const SystemProgram& program, const Term& term, const Spelling& spelling,
                                      const std::vector<SystemProgram::Slot>& input_slots);
/// A Function term's postfix formula as one expression over `x` (its argument), in the same
/// vocabulary; `output(o)` is how output o's value reads where the formula is computed. Adds
/// the C library functions it calls to `calls`.
[[nodiscard]] std::string formula_code(const Formula& formula, const std::string& x, const std::vector<SystemProgram::Slot>& input_slots,
                                       const Spelling& spelling, const std::function<std::string(std::size_t)>& output, std::set<std::string>& calls);

/// What an output's defuzzification is, for the header's comments.
[[nodiscard]] std::string describe(const SystemProgram::Output& out);
/// "1 rule", "3 rules": n and the noun, plural but for one.
[[nodiscard]] std::string counted(std::size_t n, std::string_view noun);

/// Whether the header scans the output's samples: its defuzzifier integrates or searches the
/// set, and some rule concludes it or MATLAB's evalfis defuzzifies it all the same (fuzzylite
/// gives an output whose set has no term its default, or its previous value, without a scan).
[[nodiscard]] bool reads_samples(const SystemProgram::Output& out);
/// What an integral output's defuzzifier gives where the header does not scan its set (no
/// rule concludes it, or fuzzylite's range is not finite): the interpreter's constant.
[[nodiscard]] double unscanned_value(const SystemProgram::Output& out, const Tolerance& tolerance);
/// Where an integral output's defuzzifier samples its set, in the order of its tables (the
/// Bisector's from the high end after those from the low end).
[[nodiscard]] std::vector<double> sample_points(const SystemProgram::Output& out);

}  // namespace fuzzy::system_code
