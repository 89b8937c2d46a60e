#pragma once
// What the writers of a System header share (system_writing.cpp): how its code is spelled
// in the header's scalar, slot names, and what its comments say of an output.

#include <fmt/format.h>

#include <array>
#include <string>
#include <string_view>
#include <utility>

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

/// What an output's defuzzification is, for the header's comments.
[[nodiscard]] std::string describe(const SystemProgram::Output& out);
/// "1 rule", "3 rules": n and the noun, plural but for one.
[[nodiscard]] std::string counted(std::size_t n, std::string_view noun);

/// Whether the header scans the output's samples: its defuzzifier integrates or searches the
/// set, and some rule concludes it or MATLAB's evalfis defuzzifies it all the same (fuzzylite
/// gives an output whose set has no term its default, or its previous value, without a scan).
[[nodiscard]] bool reads_samples(const SystemProgram::Output& out);

}  // namespace fuzzy::system_code
