#pragma once
// The syntax tree of a .fuzzy file, as written: names are still names, and
// every node keeps where it stands so later passes can point at it.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/dsl/diagnostics.hpp"

namespace fuzzy::dsl::ast {

struct Name {
  std::string text;
  Position position;
};

struct Number {
  double value = 0.0;
  std::string text;  ///< as written
  Position position;
};

/// `function(formula)`: the formula's text, read by the FLL formula parser.
struct Formula {
  std::string text;
  Position position;
};

/// `shape(arguments) [height H]`, or (outputs only) a number or `function(...)`.
struct InputTerm {
  Name name;
  Name shape;
  std::vector<Number> breakpoints;  ///< the shape's arguments
  std::optional<Number> height;
  std::optional<Formula> formula;   ///< for `function(...)`; `shape` is then "function"
};

struct InputDecl {
  Name name;
  std::optional<std::string> unit;
  std::optional<Number> range_low;
  std::optional<Number> range_high;
  std::vector<Name> flags;  ///< lock_range, disabled
  std::vector<InputTerm> terms;
  Position open, close;  ///< the braces
};

/// `conjunction min`, `aggregation max`, `defuzzifier weighted_average`, and
/// under `semantics fuzzylite` also disjunction, implication, activation, with
/// their arguments (`defuzzifier centroid 200`, `activation threshold >= 0.5`).
struct OperatorDecl {
  Name keyword;
  Name value;
  std::vector<Name> arguments;  ///< numbers and words as written
  std::size_t block = 0;        ///< 0 at the top level, else the BlockDecl's index + 1
};

struct OutputTerm {
  Name name;
  Number value;                  ///< a singleton, when `set` is empty
  std::optional<InputTerm> set;  ///< `shape(...)`, `linear(...)` or `function(...)` (semantics fuzzylite)
};

struct OutputDecl {
  Name name;
  std::optional<std::string> unit;
  std::optional<Number> range_low;
  std::optional<Number> range_high;
  std::vector<Name> flags;  ///< lock_range, lock_previous, disabled
  std::vector<OutputTerm> terms;
  std::optional<Number> default_value;
  std::vector<OperatorDecl> settings;  ///< its own aggregation and defuzzifier
  Position open, close;  ///< the braces
};

/// `variable is [hedges] term`, in a condition or a conclusion.
struct Clause {
  Name variable;
  std::vector<Name> hedges;  ///< as written, before the term
  Name term;
  std::optional<Number> power;  ///< `term^p` (semantics matlab): Octave's hedge μ^p, applied first
};

/// A condition in postfix order: clauses, `and` / `or` over the two before,
/// and `group` after what the file put in parentheses (for fmt; no meaning).
struct ConditionNode {
  enum class Kind : unsigned char { clause, conjunction, disjunction, group };
  Kind kind = Kind::clause;
  Clause clause;
  Position position;  ///< the operator's keyword
};
using Condition = std::vector<ConditionNode>;

/// `if a is X and b is Y then out is Z [with W]`.
struct RuleDecl {
  Position position;
  Condition conditions;
  std::vector<Clause> conclusions;
  std::optional<Number> weight;
  std::size_t block = 0;
};

/// `block NAME [disabled] { operators, rules and maps }` (semantics fuzzylite).
struct BlockDecl {
  Name name;
  std::vector<Name> flags;
  Position open, close;
};

struct GridRow {
  Name label;                ///< the row's term
  std::vector<Name> hedges;  ///< `(very hot)`: the hedges before it (semantics fuzzylite)
  std::vector<Name> cells;  ///< "-" for an empty cell
};

/// A rule map: for each output, the matching row variable (by position) and the
/// column variable select the cell; the `when` clauses hold for every cell.
struct MapDecl {
  Position position;
  std::vector<Name> outputs;
  Condition when;
  std::vector<Name> row_variables;
  Name column_variable;
  std::vector<Name> columns;                     ///< the columns' terms
  std::vector<std::vector<Name>> column_hedges;  ///< the hedges before each (semantics fuzzylite)
  std::vector<GridRow> rows;
  Position open, close;  ///< the braces
  std::size_t block = 0;
};

using Declaration = std::variant<InputDecl, OutputDecl, OperatorDecl, RuleDecl, MapDecl, BlockDecl>;

/// A '#' comment: nothing to the meaning, kept so `fuzzc fmt` can put it back.
struct Comment {
  std::string text;  ///< from '#' to the end of the line, trailing blanks dropped
  Position position;
};

struct File {
  Name system;
  std::optional<Name> semantics;  ///< `semantics fuzzylite` or `matlab`: the file means what fuzzylite 6 or MATLAB's evalfis computes
  std::vector<Declaration> declarations;  ///< in source order
  std::vector<Comment> comments;          ///< in source order
};

}  // namespace fuzzy::dsl::ast
