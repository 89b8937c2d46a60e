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

struct InputTerm {
  Name name;
  Name shape;
  std::vector<Number> breakpoints;
};

struct InputDecl {
  Name name;
  std::optional<std::string> unit;
  std::optional<Number> range_low;
  std::optional<Number> range_high;
  std::vector<InputTerm> terms;
  Position open, close;  ///< the braces
};

struct OutputTerm {
  Name name;
  Number value;
};

struct OutputDecl {
  Name name;
  std::optional<std::string> unit;
  std::vector<OutputTerm> terms;
  std::optional<Number> default_value;
  Position open, close;  ///< the braces
};

/// `conjunction min`, `aggregation max`, `defuzzifier weighted_average`.
struct OperatorDecl {
  Name keyword;
  Name value;
};

/// `variable is term`, in a condition or a conclusion.
struct Clause {
  Name variable;
  Name term;
};

/// `if a is X and b is Y then out is Z`.
struct RuleDecl {
  Position position;
  std::vector<Clause> conditions;
  std::vector<Clause> conclusions;
};

struct GridRow {
  Name label;
  std::vector<Name> cells;  ///< "-" for an empty cell
};

/// A rule map: for each output, the matching row variable (by position) and the
/// column variable select the cell; the `when` clauses hold for every cell.
struct MapDecl {
  Position position;
  std::vector<Name> outputs;
  std::vector<Clause> when;
  std::vector<Name> row_variables;
  Name column_variable;
  std::vector<Name> columns;
  std::vector<GridRow> rows;
  Position open, close;  ///< the braces
};

using Declaration = std::variant<InputDecl, OutputDecl, OperatorDecl, RuleDecl, MapDecl>;

/// A '#' comment: nothing to the meaning, kept so `fuzzc fmt` can put it back.
struct Comment {
  std::string text;  ///< from '#' to the end of the line, trailing blanks dropped
  Position position;
};

struct File {
  Name system;
  std::vector<Declaration> declarations;  ///< in source order
  std::vector<Comment> comments;          ///< in source order
};

}  // namespace fuzzy::dsl::ast
