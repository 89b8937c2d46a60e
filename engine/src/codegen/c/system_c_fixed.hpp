#pragma once
// Fixed point (Q15, Q31) for the C99 writer of a System header (system_c.cpp):
// how each value of the IR is carried as an integer, and each instruction
// computed on integers. The writer keeps its frame (the structs, the batch
// forms, one `const` per slot in the IR's order) and asks this for the
// arithmetic.
//
// Every value has a scale: real = centre + Q / ONE · half, ONE = 2^bits − 1.
//   an input          its range: Q saturated to ±ONE (beyond the range no
//                     membership changes, as the inputs are clipped there);
//   a degree          [0, 1] as [0, ONE] (memberships, rule strengths, hedges);
//   an output         the hull of what it can take (an integral output: its range;
//                     a weighted average: its consequents over the input box; a
//                     weighted sum: ± the sum of their magnitudes);
//   a weighted sum    Σ degree · (z − centre) / half · ONE, so that dividing by
//                     Σ degree gives the output's Q (the centre cancels).
// The condition under which a system has a fixed-point header: every input term
// piecewise linear (TermSpec::polyline), every consequent a Constant or Linear
// term or an integral output's set (tabulated, of any shape), the hedges and
// norms those of fixed_expression(), no state and no ranking. Anything else is
// refused with a CodegenError at the part's line.

#include <string>
#include <vector>

#include "fuzzy/engine/system_program.hpp"

namespace fuzzy::system_code {

class FixedPoint {
 public:
  /// Throws CodegenError, at the part's origin, where `program` holds something fixed point
  /// does not compute (see above).
  FixedPoint(const SystemProgram& program, int bits);

  /// The header's first comment's lines on what the integers mean.
  [[nodiscard]] std::vector<std::string> comment() const;
  /// The typedefs and the arithmetic's helpers (prefix P_).
  [[nodiscard]] std::string support() const;
  /// Whether slot s is written where it is read (a number, whose integer depends on the reader).
  [[nodiscard]] bool inlined(SystemProgram::Slot s) const;
  /// Slot s's expression (any op but defuzzify and finish), in P_ names.
  [[nodiscard]] std::string expression(SystemProgram::Slot s) const;
  /// An integral output's tables (appended to `tables`) and the body lines that compute slot
  /// s from them; `helper` is the defuzzifier's helper the writer must define.
  void defuzzify(SystemProgram::Slot s, std::string& body, std::string& tables, std::string& helper) const;
  /// The finish of an output: its value or default, locked to its range where it is.
  [[nodiscard]] std::string finish(SystemProgram::Slot s) const;
  /// An output's value as the struct holds it.
  [[nodiscard]] std::string saturated(const std::string& value) const;
  /// The conversions between real values and the Q formats, in double (prefix P_).
  [[nodiscard]] std::string conversions() const;
  /// A fixed-point defuzzifier's helper, by the writer's key ("integral:Centroid", "fis:mom").
  [[nodiscard]] static std::string_view defuzzifier_helper(const std::string& key);

  struct Scale {
    double centre = 0.0, half = 1.0;
  };
  enum class Kind { number, mask, degree, input, output, weighted };
  struct Value {
    Kind kind = Kind::number;
    std::size_t index = 0;  ///< input or output
  };

 private:
  [[nodiscard]] std::int64_t one() const { return (std::int64_t{1} << bits_) - 1; }
  [[nodiscard]] int acc_bits() const { return bits_ == 15 ? 32 : 64; }
  [[nodiscard]] std::string integer(std::int64_t v) const;
  [[nodiscard]] std::int64_t quantise(double v, const Scale& s) const;
  [[nodiscard]] Scale scale_of(const Value& v) const;
  [[nodiscard]] std::string operand(SystemProgram::Slot s, const Value& as) const;
  [[nodiscard]] std::string polyline(const Term& t, std::size_t input, const std::string& x) const;
  [[nodiscard]] std::string linear(const Term& t, std::size_t output) const;
  [[nodiscard]] std::string table(const std::string& name, const std::vector<std::int64_t>& values, const std::string& what) const;
  void infer();
  void scale_outputs();

  const SystemProgram& p_;
  int bits_;
  std::vector<Value> values_;
  std::vector<Scale> inputs_, outputs_;
};

}  // namespace fuzzy::system_code
