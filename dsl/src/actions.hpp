#pragma once
// Grammar actions: each named token appends to the syntax tree under
// construction. The grammar commits (must<>) right after the token that
// starts a declaration, term or clause, so no action runs for input that is
// later backtracked over.

#include <algorithm>
#include <cstdlib>
#include <string>

#include "fuzzy/dsl/ast.hpp"
#include "grammar.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {

struct Builder {
  ast::File file;
  std::optional<std::string>* unit = nullptr;  ///< where a `[unit]` goes
  ast::Condition* condition = nullptr;         ///< where a condition goes
  std::vector<Position> operators;             ///< `and` / `or` keywords whose right operand is being read
  ast::InputTerm* term = nullptr;              ///< the term whose shape is being read
  std::size_t nesting = 0;                     ///< parentheses open (errors.hpp's control counts them)
  ast::OutputTerm* output_term = nullptr;      ///< the output term being read
  ast::OperatorDecl* op = nullptr;             ///< the operator or output setting being read
  std::size_t block = 0;                       ///< the block being read (index + 1), 0 at the top level
  std::size_t block_declaration = 0;           ///< its place among the declarations

  template <class Decl>
  Decl& current() { return std::get<Decl>(file.declarations.back()); }

  /// The term a shape belongs to: an input's, or the set an output term is.
  ast::InputTerm& shaped_term() {
    if (term == nullptr) term = &output_term->set.emplace();
    return *term;
  }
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
    b.term = &b.current<ast::InputDecl>().terms.emplace_back();
    b.term->name = name_of(in);
  }
};
template <> struct action<grammar::input_flag> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::InputDecl>().flags.push_back(name_of(in)); }
};

// a term's shape, on an input or an output
template <> struct action<grammar::shape_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.shaped_term().shape = name_of(in); }
};
template <> struct action<grammar::function_start> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.shaped_term().shape = name_of(in); }
};
template <> struct action<grammar::formula_text> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.shaped_term().formula = ast::Formula{in.string(), position_of(in)}; }
};
template <> struct action<grammar::breakpoint> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.shaped_term().breakpoints.push_back(number_of(in)); }
};
template <> struct action<grammar::height_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.shaped_term().height = number_of(in); }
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
    b.output_term = &b.current<ast::OutputDecl>().terms.emplace_back();
    b.output_term->name = name_of(in);
    b.term = nullptr;
  }
};
template <> struct action<grammar::singleton> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.output_term->value = number_of(in); }
};
template <> struct action<grammar::output_range_low> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().range_low = number_of(in); }
};
template <> struct action<grammar::output_range_high> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().range_high = number_of(in); }
};
template <> struct action<grammar::output_flag> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().flags.push_back(name_of(in)); }
};
template <> struct action<grammar::setting_keyword> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.op = &b.current<ast::OutputDecl>().settings.emplace_back();
    b.op->keyword = name_of(in);
  }
};
template <> struct action<grammar::setting_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.op->value = name_of(in); }
};
template <> struct action<grammar::default_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::OutputDecl>().default_value = number_of(in); }
};

// operators
template <> struct action<grammar::operator_keyword> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::OperatorDecl>);
    b.op = &b.current<ast::OperatorDecl>();
    b.op->keyword = name_of(in);
    b.op->block = b.block;
  }
};
template <> struct action<grammar::operator_value> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.op->value = name_of(in); }
};
template <> struct action<grammar::operator_argument> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.op->arguments.push_back(name_of(in)); }
};

// conditions go wherever the enclosing rule or map pointed `condition`, in postfix order
template <> struct action<grammar::condition_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    const auto clauses = std::count_if(b.condition->begin(), b.condition->end(), [](const ast::ConditionNode& n) { return n.kind == ast::ConditionNode::Kind::clause; });
    if (static_cast<std::size_t>(clauses) >= proposition_limit) throw tao::pegtl::parse_error(too_long_message(), in);
    b.condition->emplace_back().clause.variable = name_of(in);
  }
};
/// A term after a term: the earlier words were hedges.
template <typename Input>
void add_term(ast::Clause& clause, const Input& in) {
  if (!clause.term.text.empty()) clause.hedges.push_back(std::move(clause.term));
  clause.term = name_of(in);
}
template <> struct action<grammar::condition_term> {
  template <typename Input> static void apply(const Input& in, Builder& b) { add_term(b.condition->back().clause, in); }
};
template <> struct action<grammar::condition_exponent> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.condition->back().clause.power = number_of(in); }
};
template <> struct action<grammar::conjunction_keyword> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.operators.push_back(position_of(in)); }
};
template <> struct action<grammar::disjunction_keyword> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.operators.push_back(position_of(in)); }
};
template <ast::ConditionNode::Kind kind>
struct operator_node {
  template <typename Input> static void apply(const Input&, Builder& b) {
    b.condition->push_back({kind, {}, b.operators.back()});
    b.operators.pop_back();
  }
};
template <> struct action<grammar::conjunction_operand> : operator_node<ast::ConditionNode::Kind::conjunction> {};
template <> struct action<grammar::condition_group> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.condition->push_back({ast::ConditionNode::Kind::group, {}, position_of(in)}); }
};
template <> struct action<grammar::disjunction_operand> : operator_node<ast::ConditionNode::Kind::disjunction> {};

// plain rules
template <> struct action<grammar::rule_start> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::RuleDecl>);
    b.current<ast::RuleDecl>().position = position_of(in);
    b.current<ast::RuleDecl>().block = b.block;
    b.condition = &b.current<ast::RuleDecl>().conditions;
  }
};
template <> struct action<grammar::conclusion_variable> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.current<ast::RuleDecl>().conclusions.emplace_back().variable = name_of(in);
  }
};
template <> struct action<grammar::conclusion_term> {
  template <typename Input> static void apply(const Input& in, Builder& b) { add_term(b.current<ast::RuleDecl>().conclusions.back(), in); }
};
template <> struct action<grammar::conclusion_exponent> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::RuleDecl>().conclusions.back().power = number_of(in); }
};
template <> struct action<grammar::rule_weight> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::RuleDecl>().weight = number_of(in); }
};

// blocks
template <> struct action<grammar::block_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::BlockDecl>);
    b.current<ast::BlockDecl>().name = name_of(in);
    b.block_declaration = b.file.declarations.size() - 1;
    b.block = static_cast<std::size_t>(std::count_if(b.file.declarations.begin(), b.file.declarations.end(), [](const ast::Declaration& d) {
      return std::holds_alternative<ast::BlockDecl>(d);
    }));
  }
};
template <> struct action<grammar::block_flag> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::BlockDecl>().flags.push_back(name_of(in)); }
};
template <> struct action<grammar::block_open> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::BlockDecl>().open = position_of(in); }
};
template <> struct action<grammar::block_close> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    std::get<ast::BlockDecl>(b.file.declarations[b.block_declaration]).close = position_of(in);
    b.block = 0;
  }
};

// system
template <> struct action<grammar::semantics_name> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.file.semantics = name_of(in); }
};

// rule maps
template <> struct action<grammar::map_start> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    b.file.declarations.emplace_back(std::in_place_type<ast::MapDecl>);
    b.current<ast::MapDecl>().position = position_of(in);
    b.current<ast::MapDecl>().block = b.block;
    b.condition = &b.current<ast::MapDecl>().when;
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
/// An axis label, `term` or `(hedge ... term)`: the words with their places (one line, blanks between).
template <typename Input>
std::vector<ast::Name> label_words(const Input& in) {
  const ast::Name whole = name_of(in);
  if (whole.text.front() != '(') return {whole};
  std::vector<ast::Name> words;
  const std::string& t = whole.text;
  for (std::size_t at = 1; at < t.size();) {
    if (t[at] == ' ' || t[at] == '\t' || t[at] == ')') {
      ++at;
      continue;
    }
    const std::size_t end = t.find_first_of(" \t)", at);
    words.push_back({t.substr(at, end - at), {whole.position.line, whole.position.column + at, whole.position.byte + at}});
    at = end;
  }
  return words;
}
template <> struct action<grammar::column_label> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    auto words = label_words(in);
    auto& map = b.current<ast::MapDecl>();
    map.columns.push_back(std::move(words.back()));
    words.pop_back();
    map.column_hedges.push_back(std::move(words));
  }
};
template <> struct action<grammar::row_label> {
  template <typename Input> static void apply(const Input& in, Builder& b) {
    auto words = label_words(in);
    auto& row = b.current<ast::MapDecl>().rows.emplace_back();
    row.label = std::move(words.back());
    words.pop_back();
    row.hedges = std::move(words);
  }
};
template <> struct action<grammar::cell> {
  template <typename Input> static void apply(const Input& in, Builder& b) { b.current<ast::MapDecl>().rows.back().cells.push_back(name_of(in)); }
};

}  // namespace fuzzy::dsl
