#pragma once
// The in-process evaluator of a program in fuzzc's semantics: runs its fuzzc
// form (fuzzy/engine/fuzzc_form.hpp) with no branch that depends on the data. Memberships are min/max arithmetic, steps are grouped by depth and kind
// into runs (one tight loop each, over index arrays), and "no rule fired" is a
// vector select; its only branches are loops over the program. The results
// equal the interpreter's bit for bit.
//
// An Evaluator keeps its scratch values, so one object serves one thread at a time.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "fuzzy/engine/fuzzc_form.hpp"
#include "fuzzy/engine/system_program.hpp"

namespace fuzzy {

class Evaluator {
 public:
  /// A compiled program (fuzzy::compile) in fuzzc's semantics; throws std::invalid_argument for any other.
  explicit Evaluator(const SystemProgram& program);

  /// inputs: one per program input; outputs: one per program output (declaration order).
  void evaluate(std::span<const double> inputs, std::span<double> outputs) noexcept;
  [[nodiscard]] std::vector<double> evaluate(std::span<const double> inputs);

  [[nodiscard]] std::size_t input_count() const noexcept { return input_count_; }
  [[nodiscard]] std::size_t output_count() const noexcept { return output_defaults_.size(); }

  /// Operands of the step runs, in evaluation order (for the kernels).
  struct Run {
    std::uint32_t begin = 0;  ///< first slot it writes
    std::uint32_t end = 0;
    bool conjoin = true;
  };

 private:
  explicit Evaluator(const FuzzcForm& form);
  using Kernel = void (*)(Evaluator&, const double* inputs, double* outputs) noexcept;
  template <std::size_t C, std::size_t A, std::size_t D>
  static void kernel(Evaluator& e, const double* inputs, double* outputs) noexcept;
  static Kernel pick(const Operators& ops);

  std::size_t input_count_ = 0;
  // memberships, one entry per membership slot (slots 2 .. 2 + m)
  std::vector<std::uint32_t> membership_input_;
  std::vector<Ramps> membership_ramps_;
  // steps: slot begin + i of a run = op(values[a[i]], values[b[i]])
  std::vector<Run> runs_;
  std::vector<std::uint32_t> operand_a_;  ///< indexed by slot
  std::vector<std::uint32_t> operand_b_;
  // defuzzification: terms of output o are [term_begin_[o], term_begin_[o + 1])
  std::vector<std::uint32_t> term_begin_;
  std::vector<std::uint32_t> term_activation_;
  std::vector<double> term_value_;
  std::vector<std::vector<std::uint32_t>> products_;  ///< per output, its terms whose value is not 0
  std::vector<double> output_defaults_;
  std::vector<double> values_;
  std::vector<double> sums_;  ///< working space for the defuzzifier's sums
  Kernel kernel_ = nullptr;
};

/// Any System compiled to its IR and run in process: one in fuzzc's semantics by
/// an Evaluator, any other by its SystemProgram's evaluator,
/// carrying the state (lock-previous) from one evaluation to the next. Either
/// way the outputs equal the generated header's bit for bit. One object serves
/// one thread at a time; copies share the compiled program and start from the
/// state the original had.
class SystemEvaluator {
 public:
  /// Throws SystemCompileError where the System cannot be compiled.
  explicit SystemEvaluator(const System& system);

  /// inputs: one per system input; outputs: one per system output (declaration order).
  void evaluate(std::span<const double> inputs, std::span<double> outputs);

  [[nodiscard]] std::size_t input_count() const noexcept { return inputs_; }
  [[nodiscard]] std::size_t output_count() const noexcept { return outputs_; }
  /// Whether an evaluation reads what earlier ones left (SystemProgram::stateful).
  [[nodiscard]] bool stateful() const noexcept { return program_ && program_->stateful; }

 private:
  std::size_t inputs_ = 0, outputs_ = 0;
  std::optional<Evaluator> fuzzc_;
  std::shared_ptr<const SystemProgram> program_;
  ProgramState state_;
  std::vector<double> slots_;
};

}  // namespace fuzzy
