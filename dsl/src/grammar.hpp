#pragma once
// The .fuzzy grammar (PEGTL 3). One rule per line; rules that name something
// the AST keeps have their own type so actions.hpp can attach to them, and every
// rule used under must<> has its message in errors.hpp. docs/language.md is the
// reader's version of this file.

#include <tao/pegtl.hpp>

namespace fuzzy::dsl::grammar {

using namespace tao::pegtl;

// Layout: spaces, tabs, newlines (LF or CRLF) and '#' comments.
struct comment : seq<one<'#'>, until<eolf>> {};
struct blank : sor<space, comment> {};
struct skip : star<blank> {};
struct byte_order_mark : utf8::one<0xfeff> {};

// Keywords are reserved: no variable or term may be called `is`.
struct kw_system : TAO_PEGTL_KEYWORD("system") {};
struct kw_input : TAO_PEGTL_KEYWORD("input") {};
struct kw_output : TAO_PEGTL_KEYWORD("output") {};
struct kw_range : TAO_PEGTL_KEYWORD("range") {};
struct kw_default : TAO_PEGTL_KEYWORD("default") {};
struct kw_conjunction : TAO_PEGTL_KEYWORD("conjunction") {};
struct kw_aggregation : TAO_PEGTL_KEYWORD("aggregation") {};
struct kw_defuzzifier : TAO_PEGTL_KEYWORD("defuzzifier") {};
struct kw_map : TAO_PEGTL_KEYWORD("map") {};
struct kw_when : TAO_PEGTL_KEYWORD("when") {};
struct kw_if : TAO_PEGTL_KEYWORD("if") {};
struct kw_then : TAO_PEGTL_KEYWORD("then") {};
struct kw_and : TAO_PEGTL_KEYWORD("and") {};
struct kw_is : TAO_PEGTL_KEYWORD("is") {};
// What `semantics fuzzylite` adds.
struct kw_semantics : TAO_PEGTL_KEYWORD("semantics") {};
struct kw_block : TAO_PEGTL_KEYWORD("block") {};
struct kw_disjunction : TAO_PEGTL_KEYWORD("disjunction") {};
struct kw_implication : TAO_PEGTL_KEYWORD("implication") {};
struct kw_activation : TAO_PEGTL_KEYWORD("activation") {};
struct kw_or : TAO_PEGTL_KEYWORD("or") {};
struct kw_with : TAO_PEGTL_KEYWORD("with") {};
struct kw_height : TAO_PEGTL_KEYWORD("height") {};
struct kw_function : TAO_PEGTL_KEYWORD("function") {};
struct kw_inf : TAO_PEGTL_KEYWORD("inf") {};
struct kw_nan : TAO_PEGTL_KEYWORD("nan") {};
struct keyword : sor<kw_system, kw_input, kw_output, kw_range, kw_default, kw_conjunction, kw_aggregation, kw_defuzzifier, kw_map, kw_when, kw_if, kw_then, kw_and, kw_is,
                     kw_semantics, kw_block, kw_disjunction, kw_implication, kw_activation, kw_or, kw_with, kw_height, kw_function, kw_inf, kw_nan> {};
struct name : seq<not_at<keyword>, identifier> {};

// Numbers: 12, -0.011, .5, 1e-3. A letter straight after one is an error, not a unit.
struct sign : one<'+', '-'> {};
struct digits : plus<digit> {};
struct fraction : seq<one<'.'>, digits> {};
struct mantissa : sor<seq<digits, opt<fraction>>, fraction> {};
struct exponent_digits : seq<opt<sign>, digits> {};
struct exponent : seq<one<'e', 'E'>, must<exponent_digits>> {};
struct finite_number : seq<opt<sign>, mantissa, opt<exponent>, not_at<identifier_other>> {};
struct number : sor<finite_number, seq<opt<sign>, kw_inf>, kw_nan> {};  // lowering says where inf and nan may stand

// Punctuation, one type per place it is expected so each gets its own message.
struct equals : one<'='> {};
struct comma : one<','> {};
struct colon : one<':'> {};
struct unit_text : seq<star<one<' ', '\t'>>, not_one<']', ' ', '\t', '\r', '\n'>, star<not_one<']', '\r', '\n'>>> {};  // not only blanks
struct unit_close : one<']'> {};
struct unit : seq<one<'['>, must<unit_text>, must<unit_close>> {};

// system NAME [semantics fuzzylite|matlab]
struct system_name : name {};
struct system_decl : seq<kw_system, skip, must<system_name>, skip> {};
struct semantics_name : name {};
struct semantics_decl : seq<kw_semantics, skip, must<semantics_name>, skip> {};

// Words after a variable's range or a block's name: lock_range, lock_previous, disabled.
// A name followed by '=' is a term, not a flag: the brace was forgotten.
struct flag : seq<name, not_at<star<blank>, one<'='>>> {};

// input NAME [unit] range LOW .. HIGH { TERM = shape(a, b, ...) ... }
struct input_name : name {};
struct range_low : number {};
struct range_dots : string<'.', '.'> {};
struct range_high : number {};
struct input_range : seq<kw_range, skip, must<range_low>, skip, must<range_dots>, skip, must<range_high>, skip> {};
struct shape_name : name {};
struct shape_open : one<'('> {};
struct breakpoint : number {};
struct shape_close : one<')'> {};
struct shape_close_empty : one<')'> {};
struct breakpoint_list : seq<breakpoint, skip, star<comma, skip, must<breakpoint>, skip>, must<shape_close>> {};
struct shape_call : seq<shape_name, skip, must<shape_open>, skip, sor<breakpoint_list, must<shape_close_empty>>> {};
// function(FORMULA): the formula as text, parentheses balanced, on one line.
struct function_start : kw_function {};
struct formula_open : one<'('> {};
struct formula_nested : seq<one<'('>, star<sor<formula_nested, not_one<'(', ')', '\r', '\n'>>>, one<')'>> {};
struct formula_text : star<sor<formula_nested, not_one<'(', ')', '\r', '\n'>>> {};
struct formula_close : one<')'> {};
struct function_call : seq<function_start, skip, must<formula_open>, formula_text, must<formula_close>> {};
struct height_value : number {};
struct height_clause : seq<kw_height, skip, must<height_value>, skip> {};
struct term_shape : seq<sor<function_call, shape_call>, skip, opt<height_clause>> {};
struct input_term_name : name {};
struct input_term_equals : equals {};
struct input_term : seq<input_term_name, skip, must<input_term_equals>, skip, must<term_shape>, skip> {};
struct input_open : one<'{'> {};
struct input_close : one<'}'> {};
struct input_flag : flag {};
struct input_decl : seq<kw_input, skip, must<input_name>, skip, opt<unit, skip>, opt<input_range>, star<input_flag, skip>, must<input_open>, skip, star<input_term>, must<input_close>, skip> {};

// An operator's arguments: numbers, comparisons and words (not a term's name before '=').
struct comparison : sor<string<'<', '='>, string<'>', '='>, string<'=', '='>, string<'!', '='>, one<'<', '>'>> {};
struct operator_argument : sor<number, comparison, seq<name, not_at<skip, equals>>> {};

// output NAME [unit] [range LOW .. HIGH] [flags] { TERM = value ... default = value }
struct output_name : name {};
struct singleton : number {};
struct output_term_name : name {};
struct output_term_equals : equals {};
struct output_term_value : sor<singleton, term_shape> {};
struct output_term : seq<output_term_name, skip, must<output_term_equals>, skip, must<output_term_value>, skip> {};
struct default_value : number {};
struct default_equals : equals {};
struct output_default : seq<kw_default, skip, must<default_equals>, skip, must<default_value>, skip> {};
struct setting_keyword : sor<kw_aggregation, kw_defuzzifier> {};
struct setting_value : name {};
struct output_setting : seq<setting_keyword, skip, must<setting_value>, skip, star<operator_argument, skip>> {};
struct output_open : one<'{'> {};
struct output_close : one<'}'> {};
struct output_range_low : number {};
struct output_range_high : number {};
struct output_range : seq<kw_range, skip, must<output_range_low>, skip, must<range_dots>, skip, must<output_range_high>, skip> {};
struct output_flag : flag {};
struct output_decl : seq<kw_output, skip, must<output_name>, skip, opt<unit, skip>, opt<output_range>, star<output_flag, skip>, must<output_open>, skip, star<sor<output_default, output_setting, output_term>>, must<output_close>, skip> {};

// conjunction min | aggregation max | defuzzifier weighted_average, and under
// semantics fuzzylite disjunction, implication, activation, each with arguments
struct operator_keyword : sor<kw_conjunction, kw_aggregation, kw_defuzzifier, kw_disjunction, kw_implication, kw_activation> {};
struct operator_value : name {};
struct operator_decl : seq<operator_keyword, skip, must<operator_value>, skip, star<operator_argument, skip>> {};

// VARIABLE is [HEDGE ...] TERM, joined by `and` and (semantics fuzzylite) `or`
// and parentheses; `and` binds more tightly, both group to the left.
struct condition_variable : name {};
struct condition_is : kw_is {};
// A word followed by `is` starts the next clause: it is not this clause's term.
struct term_word : seq<name, not_at<star<blank>, kw_is>> {};
struct condition_term : term_word {};
// semantics matlab: Octave's power hedge after the term, TERM^EXPONENT
struct condition_exponent : number {};
struct condition_power : seq<one<'^'>, skip, must<condition_exponent>, skip> {};
struct condition : seq<condition_variable, skip, must<condition_is>, skip, must<condition_term>, skip, star<condition_term, skip>, opt<condition_power>> {};
struct disjunction;
struct condition_open : one<'('> {};
struct condition_close : one<')'> {};
struct condition_group : seq<condition_open, skip, must<disjunction>, must<condition_close>, skip> {};
struct condition_operand : sor<condition_group, condition> {};
struct conjunction_operand : condition_operand {};
struct conjunction_keyword : kw_and {};
struct conjunction_chain : seq<condition_operand, star<conjunction_keyword, skip, must<conjunction_operand>>> {};
struct disjunction_operand : conjunction_chain {};
struct disjunction_keyword : kw_or {};
struct disjunction : seq<conjunction_chain, star<disjunction_keyword, skip, must<disjunction_operand>>> {};
struct conditions : must<disjunction> {};

// if CONDITIONS then OUTPUT is [HEDGE ...] TERM [and OUTPUT is TERM ...] [with WEIGHT]
struct conclusion_variable : name {};
struct conclusion_is : kw_is {};
struct conclusion_term : term_word {};
struct conclusion_exponent : number {};
struct conclusion_power : seq<one<'^'>, skip, must<conclusion_exponent>, skip> {};
struct conclusion : seq<conclusion_variable, skip, must<conclusion_is>, skip, must<conclusion_term>, skip, star<conclusion_term, skip>, opt<conclusion_power>> {};
struct rule_start : kw_if {};
struct rule_then : kw_then {};
struct rule_weight : number {};
struct rule_with : seq<kw_with, skip, must<rule_weight>, skip> {};
struct rule_decl : seq<rule_start, skip, conditions, must<rule_then>, skip, must<conclusion>, star<kw_and, skip, must<conclusion>>, opt<rule_with>> {};

// map OUTPUT[, OUTPUT] [when CONDITIONS] {
//   ROW_VAR[, ROW_VAR] \ COLUMN_VAR : COLUMN_TERM ...
//   ROW_TERM : CELL ...
// }
// A header or cell word followed by ':' starts the next row instead.
struct map_start : kw_map {};
struct map_output : name {};
struct map_outputs : seq<map_output, skip, star<comma, skip, must<map_output>, skip>> {};
struct when_clause : seq<kw_when, skip, conditions> {};
struct map_open : one<'{'> {};
struct row_variable : name {};
struct header_backslash : one<'\\'> {};
struct column_variable : name {};
struct header_colon : colon {};
struct ends_row_label : seq<skip, colon> {};
// An axis label with hedges (semantics fuzzylite): (HEDGE ... TERM), blanks only inside.
struct hedged_label : seq<one<'('>, star<blank>, name, star<plus<blank>, name>, star<blank>, one<')'>> {};
struct column_label : seq<sor<hedged_label, name>, not_at<ends_row_label>> {};
struct grid_header : seq<row_variable, skip, star<comma, skip, must<row_variable>, skip>, must<header_backslash>, skip, must<column_variable>, skip, must<header_colon>, skip, must<column_label>, skip, star<column_label, skip>> {};
struct row_label : sor<hedged_label, name> {};
struct row_colon : colon {};
struct empty_cell : one<'-'> {};
struct cell : seq<sor<empty_cell, name>, not_at<ends_row_label>> {};
struct grid_row : seq<row_label, skip, must<row_colon>, skip, star<cell, skip>> {};
struct map_close : one<'}'> {};
struct map_decl : seq<map_start, skip, must<map_outputs>, opt<when_clause>, must<map_open>, skip, must<grid_header>, star<grid_row>, must<map_close>, skip> {};

// block NAME [disabled] { operators, rules and maps } (semantics fuzzylite)
struct block_name : name {};
struct block_flag : flag {};
struct block_open : one<'{'> {};
struct block_close : one<'}'> {};
struct block_member : sor<operator_decl, map_decl, rule_decl> {};
struct block_decl : seq<kw_block, skip, must<block_name>, skip, star<block_flag, skip>, must<block_open>, skip, star<block_member>, must<block_close>, skip> {};

struct declaration : sor<input_decl, output_decl, operator_decl, map_decl, rule_decl, block_decl> {};
struct end_of_file : eof {};
struct file : seq<opt<byte_order_mark>, skip, must<system_decl>, opt<semantics_decl>, star<declaration>, must<end_of_file>> {};
// Where parsing resumes after a syntax error: at a line that starts a declaration.
struct declaration_start : sor<kw_input, kw_output, kw_map, kw_if, kw_conjunction, kw_aggregation, kw_defuzzifier, kw_disjunction, kw_implication, kw_activation, kw_block> {};
struct rest_of_file : seq<star<declaration>, must<end_of_file>> {};

}  // namespace fuzzy::dsl::grammar
