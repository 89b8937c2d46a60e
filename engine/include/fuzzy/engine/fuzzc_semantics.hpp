#pragma once
// The lowered model: what a .fuzzy file means, with names resolved to indices.
// The DSL produces it; the interpreter, the compiler and the exporters read it.
// It is plain data: nothing here knows about source text.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/operators.hpp"
#include "fuzzy/engine/shapes.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct InputTerm {
  std::string name;
  std::size_t shape = 0;            ///< index into shape_specs
  std::vector<double> breakpoints;  ///< as written
  Ramps ramps;                      ///< shape_specs[shape].ramps(breakpoints)
};

struct Range {
  double low = 0.0;
  double high = 0.0;
};

struct InputVariable {
  std::string name;
  std::string unit;  ///< empty when the file gives none
  std::string origin;  ///< where it is declared, "file:line:column" (empty when made in code)
  std::optional<Range> range;
  std::vector<InputTerm> terms;
};

/// The input's declared range widened to hold every breakpoint (just the
/// breakpoints' span when no range is declared): beyond it each membership is constant.
[[nodiscard]] Range extent(const InputVariable& input);

struct OutputTerm {
  std::string name;
  double value = 0.0;  ///< a singleton
};

struct OutputVariable {
  std::string name;
  std::string unit;
  std::string origin;  ///< where it is declared, "file:line:column" (empty when made in code)
  std::vector<OutputTerm> terms;
  /// The value when no rule concluding this output fires; NaN when the file gives none.
  double default_value = std::numeric_limits<double>::quiet_NaN();
};

/// A rule's condition on an input that it does not test.
inline constexpr std::size_t any_term = std::numeric_limits<std::size_t>::max();

struct Rule {
  std::vector<std::size_t> conditions;  ///< per input (declaration order): a term index or any_term
  std::size_t output = 0;
  std::size_t term = 0;                 ///< index into outputs[output].terms
  std::string origin;                   ///< where it came from, e.g. "segway.fuzzy:88 row P, column N"
};

struct Model {
  std::string system;
  std::string source;  ///< the file it was read from, as given
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<Rule> rules;
  Operators operators;

  [[nodiscard]] std::optional<std::size_t> input_index(std::string_view name) const noexcept;
  [[nodiscard]] std::optional<std::size_t> output_index(std::string_view name) const noexcept;
};

/// A fuzzc-semantics input term as the .fuzzy file writes it: its shape and
/// breakpoints (the inverse of to_system's: Ramp(b, a) falling is shoulder_left(a, b)).
struct FuzzcShape {
  std::size_t shape;  ///< into shape_specs
  std::vector<double> breakpoints;
};
[[nodiscard]] FuzzcShape fuzzc_shape(const Term& term);

/// A fuzzc-semantics input's extent: its range (if it has one) widened to hold
/// every breakpoint, the breakpoints' span without one; beyond it each membership is constant.
[[nodiscard]] Range fuzzc_extent(const SystemInput& input);

/// The operators of a System in fuzzc's semantics, by the .fuzzy file's names.
[[nodiscard]] Operators fuzzc_operators(const System& system);

/// The model as a System in fuzzc's semantics (Semantics::fuzzc): each shape
/// as the fuzzylite class its ShapeSpec names, each singleton a Constant, one
/// rule block whose rules conjoin their conditions in input order.
[[nodiscard]] System to_system(const Model& model);

}  // namespace fuzzy
