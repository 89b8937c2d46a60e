#pragma once
// The flat IR of a System: one evaluation as a straight-line program over
// slots, with no control flow left. Rule strengths, activation methods,
// chained tests of outputs and the weighted defuzzifiers are instructions;
// each rule's firing is a mask slot, so a rule that does not fire is
// selected away rather than skipped. The integral defuzzifiers keep their
// output terms' memberships at every sample as tables (constants of the
// system: the terms depend on x alone), and are computed over a fixed number
// of samples whatever the inputs.
//
// Every instruction computes what the interpreter (fuzzy/engine/inference.hpp)
// computes for it, in the same order of operations, so the in-process
// evaluator below and the generated header give the interpreter's outputs bit
// for bit. The header generator reads this and nothing else.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

struct SystemProgram {
  using Slot = std::uint32_t;

  enum class Op : std::uint8_t {
    number,      ///< `value`
    input,       ///< input `index`, clamped to its range under lock-range
    output,      ///< output `index`'s value when this evaluation began (the state's);
                 ///< once it is finished, readers take its finish slot instead
    membership,  ///< terms[index] at slot a (its context: the inputs, the outputs' values)
    inverse,     ///< terms[index]'s Tsukamoto value for degree a, in the range of output `b`
    hedge,       ///< hedge_specs()[index] of slot a, `value` its exponent
    tnorm,       ///< tnorm_specs()[index](a, b)
    snorm,       ///< snorm_specs()[index](a, b)
    add,         ///< a + b
    multiply,    ///< a · b
    divide,      ///< a / b
    fires,       ///< mask: a > 0 by the tolerance (what makes a rule trigger)
    compare,     ///< mask: threshold_comparisons()[index](a, `value`)
    both,        ///< mask: a and b
    either,      ///< mask: a or b
    pick,        ///< mask a ? b : c (a mask or a value, as b and c are)
    rank,        ///< the place (0 first) at which rankings[index] triggers its rule `b`, or the
                 ///< number of its rules where it does not fire; a the rule's degree
    defuzzify,   ///< output `index`'s integral defuzzifier over its activations and tables
    finish,      ///< output `index`'s new value from its defuzzified value a: the default
                 ///< when nothing fired (or the last value, under lock-previous), then lock-range
  };
  struct Instruction {
    Op op = Op::number;
    std::uint32_t index = 0;
    Slot a = 0, b = 0, c = 0;
    double value = 0.0;
  };

  /// A conclusion as the output's defuzzifier sees it: the term, the degree it
  /// was activated with, and the mask of whether it was.
  struct Activation {
    std::uint32_t term = 0;         ///< into terms
    Slot degree = 0;
    Slot fired = 0;
    std::size_t implication = no_operator;  ///< its block's, into tnorm_specs()
    std::uint32_t table = 0;        ///< integral defuzzifiers: into Output::tables
    /// fuzzc's semantics, where an activation is one output term's: the rules it gathers, as
    /// "line 72, Table 6: phi3 is Z and ..." (the header's comments name them).
    std::vector<std::string> rules;
  };

  /// Highest and Lowest: a block's rules in the order they trigger (ranked_rules()).
  struct Ranking {
    bool greatest_first = true;  ///< Highest
    std::vector<Slot> degrees;   ///< the rules' degrees, in rule order
    std::size_t places = 0;      ///< how many it triggers at most: min(count, rules)
  };

  struct Input {
    std::string name;
    double low = 0.0, high = 0.0;
    bool lock_range = false;
    std::string unit;    ///< as the file gives it (fuzzc's semantics), else empty
    std::string origin;  ///< where it is declared, "file:line"
  };

  struct Output {
    std::string name;
    std::string unit;    ///< as for inputs
    std::string origin;
    bool enabled = true;
    double low = 0.0, high = 0.0;
    bool lock_range = false;
    bool lock_previous = false;
    double default_value = 0.0;
    Defuzzifier defuzzifier;
    std::size_t aggregation = no_operator;
    std::vector<Activation> activations;  ///< in triggering order
    Slot any_fired = 0;                   ///< mask: some activation fired
    Slot value = 0;                       ///< its finish (a disabled output: its state's value)
    /// Integral defuzzifiers: the output terms at each sample (where the
    /// defuzzifier's family samples; the bisector's second grid after the first).
    std::vector<std::vector<double>> tables;
  };

  std::string system;
  std::string source;
  Semantics semantics = Semantics::fuzzylite;
  Tolerance tolerance;
  std::size_t rule_count = 0;
  std::size_t conjunction = no_operator;  ///< the first rule block's, into tnorm_specs() (for descriptions)
  std::vector<Input> inputs;
  std::vector<Output> outputs;
  std::vector<Term> terms;  ///< every term an instruction or an activation names
  std::vector<Instruction> code;  ///< slot s is code[s]
  std::vector<Ranking> rankings;
  /// What a slot means to a reader ("Ambient is DARK", "rule 2 fires: if ..."), for the
  /// header's comments and the dump; empty where nothing needs saying. One per slot.
  std::vector<std::string> notes;
  /// Where in the source each slot's value is written, "file:line[:col]" (a membership: its
  /// term's; what a rule computes: the rule's), for diagnostics; empty where no one place is.
  std::vector<std::string> origins;
  Slot any_rule_fired = 0;        ///< mask: some rule of the system fired (MATLAB's default)
  /// Whether an evaluation reads the state: lock-previous, a Function term
  /// reading an output, or a disabled output (which keeps its value).
  bool stateful = false;

  /// The number of samples an integral output's tables hold per term.
  [[nodiscard]] static int samples(const Output& output) noexcept;
};

/// How many of an instruction's a, b, c (in that order) are slots it reads: the others
/// name an output, a rule, or nothing.
[[nodiscard]] std::size_t slot_operands(SystemProgram::Op op) noexcept;

/// f(slot) for each slot instruction k reads; k may be const or not (f may then rename them).
template <class Instruction, class F>
void for_each_operand(Instruction& k, F f) {
  decltype(&k.a) operands[] = {&k.a, &k.b, &k.c};
  for (std::size_t i = 0; i < slot_operands(k.op); ++i) f(*operands[i]);
}

/// A system the compiler cannot turn into straight-line code, and where:
/// `origin` is the part's "file:line" (empty if unknown).
struct SystemCompileError : std::runtime_error {
  SystemCompileError(std::string where, const std::string& message) : std::runtime_error(message), origin(std::move(where)) {}
  std::string origin;
};

/// Lowers a system into the flat IR, the interpreter's evaluation unrolled in its
/// order, before any pass. Throws SystemCompileError.
[[nodiscard]] SystemProgram lower(const System& system);

/// An IR → IR rewrite that leaves every output's bits as they were wherever its
/// condition holds, and the program unchanged where it does not.
struct Pass {
  std::string_view name;
  std::string_view exact_when;  ///< the condition under which it applies, in words
  SystemProgram (*run)(SystemProgram program);
};
/// The passes compile() runs, in order (ir/passes/).
[[nodiscard]] std::span<const Pass> passes();

/// lower() and then every pass: what the evaluators and header writers read.
[[nodiscard]] SystemProgram compile(const System& system);

/// What an evaluation of a program carries to the next: each output's value
/// and its last finite value (NaN at first), as fuzzy::SystemState.
struct ProgramState {
  std::vector<double> values;
  std::vector<double> previous;
};
[[nodiscard]] ProgramState initial_state(const SystemProgram& program);

/// The in-process evaluator: runs the program's instructions in order, then
/// each output's defuzzifier over its tables. The interpreter's outputs bit for bit.
/// `slots` is scratch space (resized as needed), so a caller can evaluate without allocating
/// (but for Highest and Lowest, which rank the degrees in a vector).
void evaluate(const SystemProgram& program, std::span<const double> inputs, ProgramState& state, std::vector<double>& slots);

/// The program as text, one line per slot, then each output's activations.
[[nodiscard]] std::string dump(const SystemProgram& program);

}  // namespace fuzzy
