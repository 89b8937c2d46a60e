#pragma once
// What a syntax error says, keyed by the rule that was required (must<>) and
// not found. The parser raises only through must<>, so every entry here is an
// "expected ..." at the place the rule should have started.

#include "grammar.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {

template <typename Rule>
inline constexpr const char* error_message = nullptr;

// clang-format off
template <> inline constexpr auto error_message<grammar::system_decl> = "a .fuzzy file starts with 'system NAME'";
template <> inline constexpr auto error_message<grammar::system_name> = "expected the system's name after 'system'";
template <> inline constexpr auto error_message<grammar::end_of_file> = "expected a declaration: input, output, map, if, conjunction, aggregation or defuzzifier";
template <> inline constexpr auto error_message<grammar::exponent_digits> = "expected digits in the exponent";
template <> inline constexpr auto error_message<grammar::unit_text> = "expected a unit between '[' and ']'";
template <> inline constexpr auto error_message<grammar::unit_close> = "expected ']' to close the unit";

template <> inline constexpr auto error_message<grammar::input_name> = "expected the input's name after 'input'";
template <> inline constexpr auto error_message<grammar::range_low> = "expected the low end of the range, a number";
template <> inline constexpr auto error_message<grammar::range_dots> = "expected '..' between the ends of the range";
template <> inline constexpr auto error_message<grammar::range_high> = "expected the high end of the range, a number";
template <> inline constexpr auto error_message<grammar::input_open> = "expected '[unit]', 'range LOW .. HIGH' or '{' after the input's name";
template <> inline constexpr auto error_message<grammar::input_term_equals> = "expected '=' after the term's name";
template <> inline constexpr auto error_message<grammar::term_shape> = "expected a membership shape, e.g. 'triangle(-1, 0, 1)'";
template <> inline constexpr auto error_message<grammar::shape_open> = "expected '(' and the breakpoints after the shape's name";
template <> inline constexpr auto error_message<grammar::breakpoint> = "expected a breakpoint, a number";
template <> inline constexpr auto error_message<grammar::shape_close> = "expected ',' or ')' after a breakpoint";
template <> inline constexpr auto error_message<grammar::shape_close_empty> = "expected a breakpoint (a number) or ')' after '('";
template <> inline constexpr auto error_message<grammar::input_close> = "expected a term ('NAME = shape(...)') or '}' to close the input";

template <> inline constexpr auto error_message<grammar::output_name> = "expected the output's name after 'output'";
template <> inline constexpr auto error_message<grammar::output_open> = "expected '[unit]' or '{' after the output's name";
template <> inline constexpr auto error_message<grammar::output_term_equals> = "expected '=' after the term's name";
template <> inline constexpr auto error_message<grammar::output_term_value> = "expected the term's value, a number";
template <> inline constexpr auto error_message<grammar::default_equals> = "expected '=' after 'default'";
template <> inline constexpr auto error_message<grammar::default_value> = "expected the default value, a number";
template <> inline constexpr auto error_message<grammar::output_close> = "expected a term ('NAME = value'), 'default = value' or '}' to close the output";

template <> inline constexpr auto error_message<grammar::operator_value> = "expected the operator's name";
template <> inline constexpr auto error_message<grammar::setting_value> = "expected the operator's name";
template <> inline constexpr auto error_message<grammar::semantics_name> = "expected the semantics after 'semantics': fuzzylite or matlab";
template <> inline constexpr auto error_message<grammar::formula_open> = "expected '(' and the formula after 'function'";
template <> inline constexpr auto error_message<grammar::formula_close> = "expected ')' to close the formula (it stays on one line)";
template <> inline constexpr auto error_message<grammar::height_value> = "expected the term's height, a number";
template <> inline constexpr auto error_message<grammar::output_range_low> = "expected the low end of the range, a number";
template <> inline constexpr auto error_message<grammar::output_range_high> = "expected the high end of the range, a number";
template <> inline constexpr auto error_message<grammar::rule_weight> = "expected the rule's weight, a number, after 'with'";
template <> inline constexpr auto error_message<grammar::block_name> = "expected the block's name after 'block'";
template <> inline constexpr auto error_message<grammar::block_open> = "expected 'disabled' or '{' after the block's name";
template <> inline constexpr auto error_message<grammar::block_close> = "expected an operator, a rule, a map or '}' to close the block";

template <> inline constexpr auto error_message<grammar::disjunction> = "expected a condition, 'VARIABLE is TERM'";
template <> inline constexpr auto error_message<grammar::conjunction_operand> = "expected a condition, 'VARIABLE is TERM'";
template <> inline constexpr auto error_message<grammar::disjunction_operand> = "expected a condition, 'VARIABLE is TERM'";
template <> inline constexpr auto error_message<grammar::condition_close> = "expected 'and', 'or' or ')' after a condition";
template <> inline constexpr auto error_message<grammar::condition_is> = "expected 'is' after the variable";
template <> inline constexpr auto error_message<grammar::condition_term> = "expected a term after 'is'";
template <> inline constexpr auto error_message<grammar::condition_exponent> = "expected the exponent after '^', a number";
template <> inline constexpr auto error_message<grammar::conclusion_exponent> = "expected the exponent after '^', a number";
template <> inline constexpr auto error_message<grammar::rule_then> = "expected 'and' or 'then' after a condition";
template <> inline constexpr auto error_message<grammar::conclusion> = "expected a conclusion, 'OUTPUT is TERM'";
template <> inline constexpr auto error_message<grammar::conclusion_is> = "expected 'is' after the output";
template <> inline constexpr auto error_message<grammar::conclusion_term> = "expected a term after 'is'";

template <> inline constexpr auto error_message<grammar::map_outputs> = "expected the map's output after 'map'";
template <> inline constexpr auto error_message<grammar::map_output> = "expected another output after ','";
template <> inline constexpr auto error_message<grammar::map_open> = "expected ',', 'when' or '{' after the map's outputs";
template <> inline constexpr auto error_message<grammar::grid_header> = "expected the grid's header, 'ROW_VARIABLE \\ COLUMN_VARIABLE : TERM ...'";
template <> inline constexpr auto error_message<grammar::row_variable> = "expected another row variable after ','";
template <> inline constexpr auto error_message<grammar::header_backslash> = "expected ',' or '\\' after the row variable";
template <> inline constexpr auto error_message<grammar::column_variable> = "expected the column variable after '\\'";
template <> inline constexpr auto error_message<grammar::header_colon> = "expected ':' and the column terms after the column variable";
template <> inline constexpr auto error_message<grammar::column_label> = "expected the column terms after ':'";
template <> inline constexpr auto error_message<grammar::row_colon> = "expected ':' after the row's term";
template <> inline constexpr auto error_message<grammar::map_close> = "expected a row ('TERM : CELL ...') or '}' to close the map";
// clang-format on

/// The error table in the form must_if<> reads: a message for every rule under
/// must<> (checked at compile time), and no raising on ordinary backtracking.
struct syntax_errors {
  template <typename Rule>
  static constexpr const char* message = error_message<Rule>;
  template <typename Rule>
  static constexpr bool raise_on_failure = false;
};

/// The rules that recurse, a level of parentheses each: counted so that a file of
/// nested parentheses is refused where the level past nesting_limit opens, before
/// the recursion can exhaust the stack.
template <typename Rule>
inline constexpr bool nests = false;
template <> inline constexpr bool nests<grammar::condition_group> = true;
template <> inline constexpr bool nests<grammar::formula_nested> = true;

/// must_if's control (the table above), counting nesting in the state's `nesting`: every
/// attempt at a nesting rule counts while it runs, and one that starts at a '(' past the
/// limit is refused there.
template <typename Rule>
struct control : tao::pegtl::must_if<syntax_errors>::control<Rule> {
  using base = tao::pegtl::must_if<syntax_errors>::control<Rule>;

  template <typename ParseInput, typename State>
  static void start(const ParseInput& in, State& state) {
    if constexpr (nests<Rule>)
      if (++state.nesting > nesting_limit && !in.empty() && in.peek_char() == '(') throw tao::pegtl::parse_error(too_deep_message(), in);
    base::start(in, state);
  }
  template <typename ParseInput, typename State>
  static void success(const ParseInput& in, State& state) {
    if constexpr (nests<Rule>) --state.nesting;
    base::success(in, state);
  }
  template <typename ParseInput, typename State>
  static void failure(const ParseInput& in, State& state) {
    if constexpr (nests<Rule>) --state.nesting;
    base::failure(in, state);
  }
};

}  // namespace fuzzy::dsl
