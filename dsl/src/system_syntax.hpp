#pragma once
// What the FLL reader and the .fuzzy lowering of `semantics fuzzylite` share:
// how each spells the names of the spec lists, reading an activation method, a
// defuzzifier and a formula from their words, and the checks fuzzylite leaves
// to run time. Each reports through a callback that takes a byte offset.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/dsl/spelling.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// A word of a line and where it starts in the file.
struct Word {
  std::string_view text;
  std::size_t byte = 0;
};

/// The blanks that separate FLL's words (a line's end is not among them).
[[nodiscard]] inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// `text` (which starts at byte `base` of the file) without the blanks at its ends.
[[nodiscard]] Word trimmed(std::string_view text, std::size_t base);

/// The words of `text` (which starts at byte `base` of the file), split at
/// white space; each character of `marks` is a word of its own.
[[nodiscard]] std::vector<Word> split_words(std::string_view text, std::size_t base, std::string_view marks = {});

/// Reports an error at a byte of the file.
using Complain = std::function<void(std::size_t byte, std::string message)>;

/// A number as fuzzylite's Op::toScalar reads one: a whole decimal number, nan, inf or -inf.
[[nodiscard]] std::optional<double> fll_number(std::string_view text);

/// A whole number from `least` to `most` written as `w`, or nothing.
[[nodiscard]] std::optional<int> whole_number(const Word& w, int least, int most);

/// words[0] names the method (not none), the rest are its parameters. False after complaining.
bool read_activation(const std::vector<Word>& words, Spelling spelling, RuleBlock& block, const Complain& complain);

/// words[0] names the defuzzifier (not none), words[1] is its resolution or type. False after complaining.
bool read_defuzzifier(const std::vector<Word>& words, Spelling spelling, Defuzzifier& defuzzifier, const Complain& complain);

/// words[0] names one of MATLAB's defuzzification methods (semantics matlab),
/// words[1] a Mamdani one's number of points (101 when not given). False after complaining.
bool read_fis_defuzzifier(const std::vector<Word>& words, Defuzzifier& defuzzifier, const Complain& complain);

/// How deep parentheses (and prefix operators such as '~') may nest in a rule's
/// condition or a formula, in every format. Each level is a chain of the parsers'
/// own calls, so without a limit a file of nested parentheses would exhaust the
/// stack; no rule or formula written by a person comes near it.
inline constexpr std::size_t nesting_limit = 100;

/// How many propositions one rule's condition may test, in every format: a chain of
/// `and`s is a tree as deep as it is long, and later passes walk it recursively.
inline constexpr std::size_t proposition_limit = 1000;

/// The messages for a nesting past nesting_limit and a condition past proposition_limit.
[[nodiscard]] std::string too_deep_message();
[[nodiscard]] std::string too_long_message();

/// The variables fuzzylite's engine holds at a point of reading a file: it evaluates a
/// formula as it reads its term (at x = 0, to see that it can) and parses a rule as it reads
/// its block, so a formula naming any other variable makes the file fail to load, and a rule
/// naming one is dropped (with a line in its log).
struct ReadSoFar {
  std::size_t inputs = 0;   ///< the first `inputs` inputs
  std::size_t outputs = 0;  ///< and the first `outputs` outputs
};

/// Reads `text` (fuzzylite's formula language) into `formula` against the
/// system's variables read so far (`scope`). False after complaining.
bool read_formula(Word text, const System& system, ReadSoFar scope, Formula& formula, const Complain& complain);

/// A rule's conclusion, for the checks below.
struct Concluded {
  std::size_t block, output, term, byte;
};

/// What fuzzylite finds only when it runs: an output concluded without a
/// defuzzifier, integrated without aggregation or implication, inverted
/// (Tsukamoto) through a term that is not monotonic; a Linear term with more
/// coefficients than inputs and a constant.
void check_system(const System& system, const std::vector<Concluded>& concluded, const std::vector<std::pair<const Term*, std::size_t>>& linear_terms,
                  Spelling spelling, const Complain& complain);

}  // namespace fuzzy::dsl
