#pragma once
// Grammar actions: each named token appends to the syntax tree under
// construction. The grammar commits (must<>) right after the token that
// starts a declaration, term or clause, so no action runs for input that is
// later backtracked over.

#include <cstdlib>
#include <string>

#include "fuzzy/dsl/ast.hpp"
#include "grammar.hpp"

namespace fuzzy::dsl {

struct Builder {
  ast::File file;
  std::optional<std::string>* unit = nullptr;  ///< where a `[unit]` goes
  std::vector<ast::Clause>* clauses = nullptr;  ///< where a condition goes

  template <class Decl>
  Decl& current() { return std::get<Decl>(file.declarations.back()); }
};

template <typename Input>
Position position_of(const Input& in) {
  const auto p = in.position();
  return {p.line, p.column, p.byte};
}

template <typename Input>
ast::Name name_of(const Input& in) { return {in.string(), position_of(in)}; }

template <typename Input>
ast::Number number_of(const Input& in) {
  // strtod reads the grammar's numbers exactly (correctly rounded); it gives
  // ±HUGE_VAL on overflow, which lowering reports as not finite.
  std::string text = in.string();
  return {std::strtod(text.c_str(), nullptr), std::move(text), position_of(in)};
}

template <typename Rule>
struct action : tao::pegtl::nothing<Rule> {};

// Comments are matched only in layout, which no enclosing rule backtracks
// over (actions are off inside at<>/not_at<>), so each is seen once.
template <> struct action<grammar::comment> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    std::string text = in.string();
    text.erase(text.find_last_not_of(" \t\r\n") + 1);
    b.file.comments.push_back({std::move(text), position_of(in)});
  }
};

/// Records where a declaration's braces stand.
template <class Decl, bool opening>
struct brace_action {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    (opening ? b.current<Decl>().open : b.current<Decl>().close) = position_of(in);
  }
};
template <> struct action<grammar::input_open> : brace_action<ast::InputDecl, true> {};
template <> struct action<grammar::input_close> : brace_action<ast::InputDecl, false> {};
template <> struct action<grammar::output_open> : brace_action<ast::OutputDecl, true> {};
template <> struct action<grammar::output_close> : brace_action<ast::OutputDecl, false> {};
template <> struct action<grammar::map_open> : brace_action<ast::MapDecl, true> {};
template <> struct action<grammar::map_close> : brace_action<ast::MapDecl, false> {};

// system
template <> struct action<grammar::system_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.file.system = name_of(in); }
};

// units belong to the declaration being read
template <> struct action<grammar::unit_text> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    // `[ rad ]` is the unit "rad": the blanks inside the brackets are layout.
    std::string text = in.string();
    text.erase(text.find_last_not_of(" \t") + 1);
    text.erase(0, text.find_first_not_of(" \t"));
    *b.unit = std::move(text);
  }
};

// inputs
template <> struct action<grammar::input_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::InputDecl>);
    b.current<ast::InputDecl>().name = name_of(in);
    b.unit = &b.current<ast::InputDecl>().unit;
  }
};
template <> struct action<grammar::range_low> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::InputDecl>().range_low = number_of(in); }
};
template <> struct action<grammar::range_high> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::InputDecl>().range_high = number_of(in); }
};
template <> struct action<grammar::input_term_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.current<ast::InputDecl>().terms.emplace_back().name = name_of(in);
  }
};
template <> struct action<grammar::shape_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::InputDecl>().terms.back().shape = name_of(in); }
};
template <> struct action<grammar::breakpoint> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.current<ast::InputDecl>().terms.back().breakpoints.push_back(number_of(in));
  }
};

// outputs
template <> struct action<grammar::output_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::OutputDecl>);
    b.current<ast::OutputDecl>().name = name_of(in);
    b.unit = &b.current<ast::OutputDecl>().unit;
  }
};
template <> struct action<grammar::output_term_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.current<ast::OutputDecl>().terms.emplace_back().name = name_of(in);
  }
};
template <> struct action<grammar::singleton> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().terms.back().value = number_of(in); }
};
template <> struct action<grammar::default_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().default_value = number_of(in); }
};

// operators
template <> struct action<grammar::operator_keyword> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::OperatorDecl>);
    b.current<ast::OperatorDecl>().keyword = name_of(in);
  }
};
template <> struct action<grammar::operator_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OperatorDecl>().value = name_of(in); }
};

// conditions go wherever the enclosing rule or map pointed `clauses`
template <> struct action<grammar::condition_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.clauses->emplace_back().variable = name_of(in); }
};
template <> struct action<grammar::condition_term> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.clauses->back().term = name_of(in); }
};

// plain rules
template <> struct action<grammar::rule_start> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::RuleDecl>);
    b.current<ast::RuleDecl>().position = position_of(in);
    b.clauses = &b.current<ast::RuleDecl>().conditions;
  }
};
template <> struct action<grammar::conclusion_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.current<ast::RuleDecl>().conclusions.emplace_back().variable = name_of(in);
  }
};
template <> struct action<grammar::conclusion_term> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::RuleDecl>().conclusions.back().term = name_of(in); }
};

// rule maps
template <> struct action<grammar::map_start> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::MapDecl>);
    b.current<ast::MapDecl>().position = position_of(in);
    b.clauses = &b.current<ast::MapDecl>().when;
  }
};
template <> struct action<grammar::map_output> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().outputs.push_back(name_of(in)); }
};
template <> struct action<grammar::row_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().row_variables.push_back(name_of(in)); }
};
template <> struct action<grammar::column_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().column_variable = name_of(in); }
};
template <> struct action<grammar::column_label> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().columns.push_back(name_of(in)); }
};
template <> struct action<grammar::row_label> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().rows.emplace_back().label = name_of(in); }
};
template <> struct action<grammar::cell> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().rows.back().cells.push_back(name_of(in)); }
};

}  // namespace fuzzy::dsl
