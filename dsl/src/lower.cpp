// The semantic pass of a file in fuzzc's own semantics: resolves names, checks
// what the grammar cannot, and produces the System it means (Semantics::fuzzc).
// Every message points at the token it is about.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/shortest.hpp"
#include "fuzzy/engine/spec_list.hpp"
#include "suggestion.hpp"

namespace fuzzy::dsl {
namespace {

template <class Terms>
std::string term_list(const Terms& terms) {
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (i > 0) out += (i + 1 == terms.size()) ? " and " : ", ";
    out += terms[i].name;
  }
  return out;
}

class Lowering {
 public:
  Lowering(const Source& source, Diagnostics& diagnostics) : source_(source), diag_(diagnostics) {}

  /// "file:line:column", as the model keeps where a variable is declared.
  std::string origin(const Position& at) const { return fmt::format("{}:{}:{}", source_.name, at.line, at.column); }

  std::optional<System> run(const ast::File& file) {
    system_.name = file.system.text;
    system_.source = source_.name;
    system_.semantics = Semantics::fuzzc;
    system_.tolerance.epsilon = 0.0;
    refuse_fuzzylite_constructs(file);
    if (diag_.has_errors()) return std::nullopt;
    for (const auto& d : file.declarations) {
      if (const auto* input = std::get_if<ast::InputDecl>(&d)) declare(*input);
      if (const auto* output = std::get_if<ast::OutputDecl>(&d)) declare(*output);
      if (const auto* op = std::get_if<ast::OperatorDecl>(&d)) declare(*op);
    }
    if (system_.inputs.empty()) diag_.error(file.system.position, fmt::format("system '{}' declares no input", system_.name));
    if (system_.outputs.empty()) diag_.error(file.system.position, fmt::format("system '{}' declares no output", system_.name));
    for (const auto& d : file.declarations) {
      if (const auto* rule = std::get_if<ast::RuleDecl>(&d)) add(*rule);
      if (const auto* map = std::get_if<ast::MapDecl>(&d)) add(*map);
    }
    if (diag_.has_errors()) return std::nullopt;
    warn_partitions();  // unused terms and uncovered combinations: fuzzy::warnings, for every System
    finish();
    return std::move(system_);
  }

 private:
  struct Variable {
    bool is_output = false;
    std::size_t index = 0;
    Position declared;
  };
  struct RuleSite {
    std::size_t rule = 0;
    Position at;
  };
  /// A rule's condition on an input that it does not test.
  static constexpr std::size_t any_term = no_term;
  using Conditions = std::vector<std::size_t>;  ///< per input (declaration order): a term index or any_term
  struct Rule {
    Conditions conditions;
    std::size_t output = 0, term = 0;
    std::string origin;  ///< "line 72, Table 6"
  };

  // ---- what only `semantics fuzzylite` has ---------------------------------

  void needs_fuzzylite(Position at, std::string_view what) {
    diag_.error(at, fmt::format("{} needs 'semantics fuzzylite' after the system's name (fuzzc's own semantics has none)", what));
  }

  void refuse_in(const ast::InputTerm& t) {
    if (t.height) needs_fuzzylite(t.height->position, "a term's height");
    if (t.formula) needs_fuzzylite(t.shape.position, "a function term");
  }

  void refuse_in(const ast::Condition& condition) {
    for (const auto& node : condition) {
      if (node.kind == ast::ConditionNode::Kind::disjunction) needs_fuzzylite(node.position, "'or'");
      if (node.kind == ast::ConditionNode::Kind::clause && !node.clause.hedges.empty())
        needs_fuzzylite(node.clause.hedges.front().position, "a hedge");
      if (node.kind == ast::ConditionNode::Kind::clause) refuse_power(node.clause);
    }
  }

  void refuse_power(const ast::Clause& clause) {
    if (clause.power)
      diag_.error(clause.power->position, "a power hedge (term^p, Octave's) needs 'semantics matlab' after the system's name (fuzzc's own semantics has none)");
  }

  void refuse_in(const ast::OperatorDecl& op) {
    if (op.keyword.text == "disjunction" || op.keyword.text == "implication" || op.keyword.text == "activation")
      needs_fuzzylite(op.keyword.position, fmt::format("'{}'", op.keyword.text));
    else if (!op.arguments.empty())
      needs_fuzzylite(op.arguments.front().position, "an operator's parameters");
  }

  void refuse_fuzzylite_constructs(const ast::File& file) {
    for (const auto& d : file.declarations) {
      if (const auto* input = std::get_if<ast::InputDecl>(&d)) {
        for (const auto& f : input->flags) needs_fuzzylite(f.position, fmt::format("'{}'", f.text));
        for (const auto& t : input->terms) refuse_in(t);
      } else if (const auto* output = std::get_if<ast::OutputDecl>(&d)) {
        if (output->range_low) needs_fuzzylite(output->range_low->position, "an output's range");
        for (const auto& f : output->flags) needs_fuzzylite(f.position, fmt::format("'{}'", f.text));
        for (const auto& op : output->settings) needs_fuzzylite(op.keyword.position, fmt::format("an output's own {}", op.keyword.text));
        for (const auto& t : output->terms)
          if (t.set) needs_fuzzylite(t.set->shape.position, "an output term that is not a number");
      } else if (const auto* op = std::get_if<ast::OperatorDecl>(&d)) {
        refuse_in(*op);
      } else if (const auto* rule = std::get_if<ast::RuleDecl>(&d)) {
        refuse_in(rule->conditions);
        for (const auto& c : rule->conclusions) {
          if (!c.hedges.empty()) needs_fuzzylite(c.hedges.front().position, "a hedge");
          refuse_power(c);
        }
        if (rule->weight) needs_fuzzylite(rule->weight->position, "a rule's weight");
      } else if (const auto* map = std::get_if<ast::MapDecl>(&d)) {
        refuse_in(map->when);
        for (const auto& hedges : map->column_hedges)
          if (!hedges.empty()) needs_fuzzylite(hedges.front().position, "a hedge");
        for (const auto& row : map->rows)
          if (!row.hedges.empty()) needs_fuzzylite(row.hedges.front().position, "a hedge");
      } else if (const auto* block = std::get_if<ast::BlockDecl>(&d)) {
        needs_fuzzylite(block->name.position, "a rule block");
      }
    }
  }

  // ---- declarations -------------------------------------------------------

  bool declare_variable(const ast::Name& name, bool is_output, std::size_t index) {
    const auto [it, inserted] = variables_.try_emplace(name.text, Variable{is_output, index, name.position});
    if (inserted) return true;
    diag_.error(name.position, fmt::format("'{}' is declared twice", name.text));
    diag_.note(it->second.declared, "first declared here");
    return false;
  }

  std::optional<double> finite(const ast::Number& n, std::string_view what) {
    if (std::isfinite(n.value)) return n.value;
    diag_.error(n.position, fmt::format("{} '{}' is not a finite number", what, n.text));
    return std::nullopt;
  }

  template <class Terms>
  void unique_terms(const Terms& terms, std::string_view variable) {
    std::map<std::string_view, Position> seen;
    for (const auto& t : terms) {
      const auto [it, inserted] = seen.try_emplace(t.name.text, t.name.position);
      if (inserted) continue;
      diag_.error(t.name.position, fmt::format("'{}' has two terms named '{}'", variable, t.name.text));
      diag_.note(it->second, "the first is here");
    }
  }

  void declare(const ast::InputDecl& decl) {
    SystemInput input;
    input.name = decl.name.text, input.unit = decl.unit.value_or(""), input.origin = origin(decl.name.position);
    if (decl.range_low && decl.range_high) {
      const auto low = finite(*decl.range_low, "range end");
      const auto high = finite(*decl.range_high, "range end");
      if (low && high && !(*low < *high))
        diag_.error(decl.range_low->position, fmt::format("empty range: {} is not below {}", decl.range_low->text, decl.range_high->text));
      else if (low && high)
        input.low = *low, input.high = *high;
    }
    if (decl.terms.empty()) diag_.error(decl.name.position, fmt::format("input '{}' has no terms", decl.name.text));
    unique_terms(decl.terms, decl.name.text);
    // A term whose shape is wrong is still declared, so rules naming it do not add errors of their own.
    for (const auto& t : decl.terms) input.terms.push_back(lower_shape(t));
    if (!declare_variable(decl.name, false, system_.inputs.size())) return;
    input_terms_declared_.emplace_back();
    for (const auto& t : decl.terms) input_terms_declared_.back().push_back(t.name.position);
    system_.inputs.push_back(std::move(input));
  }

  /// The term a shape means: the fuzzylite class its ShapeSpec names, its breakpoints in that
  /// class's order. A term whose shape is wrong keeps its name alone.
  Term lower_shape(const ast::InputTerm& t) {
    Term term;
    term.name = t.name.text, term.spec = *find_spec(term_specs(), "Constant"), term.origin = origin(t.name.position);
    const auto shape = find_spec(shape_specs, t.shape.text);
    if (!shape) {
      diag_.error(t.shape.position, fmt::format("unknown shape '{}'; the shapes are {}", t.shape.text, keywords_of(shape_specs)));
      return term;
    }
    const ShapeSpec& spec = shape_specs[*shape];
    if (t.breakpoints.size() != spec.arity) {
      diag_.error(t.shape.position, fmt::format("'{}' takes {} breakpoints ({}), got {}", spec.keyword, spec.arity,
                                                spec.parameters, t.breakpoints.size()));
      return term;
    }
    bool all_finite = true;
    std::vector<double> breakpoints;
    for (const auto& b : t.breakpoints) {
      all_finite = finite(b, "breakpoint").has_value() && all_finite;
      breakpoints.push_back(b.value);
    }
    if (!all_finite) return term;
    if (!spec.ordered(breakpoints)) {
      std::string written;
      for (const auto& b : t.breakpoints) written += (written.empty() ? "" : ", ") + b.text;
      diag_.error(t.shape.position, fmt::format("the breakpoints of '{}' must satisfy {}; got {}", spec.keyword, spec.order, written));
      return term;
    }
    term.spec = *find_spec(term_specs(), spec.fll_class);
    for (std::size_t k = 0; k < spec.arity; ++k) term.parameters.push_back(breakpoints[spec.fll_order[k]]);
    return term;
  }

  void declare(const ast::OutputDecl& decl) {
    SystemOutput output;
    output.name = decl.name.text, output.unit = decl.unit.value_or(""), output.origin = origin(decl.name.position);
    if (decl.default_value)
      if (const auto value = finite(*decl.default_value, "default")) output.default_value = *value;
    if (decl.terms.empty()) diag_.error(decl.name.position, fmt::format("output '{}' has no terms", decl.name.text));
    unique_terms(decl.terms, decl.name.text);
    for (const auto& t : decl.terms) {
      (void)finite(t.value, "value");
      Term& term = output.terms.emplace_back();
      term.name = t.name.text, term.spec = *find_spec(term_specs(), "Constant"), term.parameters = {t.value.value};
      term.origin = origin(t.name.position);
    }
    if (!declare_variable(decl.name, true, system_.outputs.size())) return;
    system_.outputs.push_back(std::move(output));
  }

  template <class Specs>
  void choose(const ast::OperatorDecl& decl, const Specs& specs, std::size_t& slot) {
    const auto [it, inserted] = operators_set_.try_emplace(decl.keyword.text, decl.keyword.position);
    if (!inserted) {
      diag_.error(decl.keyword.position, fmt::format("the {} is chosen twice", decl.keyword.text));
      diag_.note(it->second, "first chosen here");
      return;
    }
    if (const auto index = find_spec(specs, decl.value.text))
      slot = *index;
    else
      diag_.error(decl.value.position,
                  fmt::format("unknown {} '{}'; expected {}", decl.keyword.text, decl.value.text, keywords_of(specs)));
  }

  void declare(const ast::OperatorDecl& decl) {
    if (decl.keyword.text == "conjunction") choose(decl, conjunction_specs, operators_.conjunction);
    if (decl.keyword.text == "aggregation") choose(decl, aggregation_specs, operators_.aggregation);
    if (decl.keyword.text == "defuzzifier") choose(decl, defuzzifier_specs, operators_.defuzzifier);
  }

  // ---- name resolution ----------------------------------------------------

  std::vector<std::string> variable_names(bool outputs) const {
    std::vector<std::string> names;
    for (const auto& [name, v] : variables_)
      if (v.is_output == outputs) names.push_back(name);
    return names;
  }

  /// The index of the input (want_output false) or output named `name`.
  std::optional<std::size_t> resolve(const ast::Name& name, bool want_output, std::string_view role) {
    const auto it = variables_.find(name.text);
    if (it == variables_.end()) {
      diag_.error(name.position, fmt::format("unknown {} '{}'{}", want_output ? "output" : "input", name.text,
                                             suggestion(name.text, variable_names(want_output))));
      return std::nullopt;
    }
    if (it->second.is_output != want_output) {
      diag_.error(name.position, fmt::format("'{}' is an {}; {}", name.text, want_output ? "input" : "output", role));
      return std::nullopt;
    }
    return it->second.index;
  }

  template <class Terms>
  static std::optional<std::size_t> term_index(const Terms& terms, std::string_view name) {
    const auto it = std::find_if(terms.begin(), terms.end(), [&](const auto& t) { return t.name == name; });
    if (it == terms.end()) return std::nullopt;
    return static_cast<std::size_t>(it - terms.begin());
  }

  /// Where else a term of this name is declared, to explain a term used on the wrong variable.
  std::string owner_of(std::string_view term) const {
    for (const auto& v : system_.inputs)
      if (term_index(v.terms, term)) return fmt::format("input '{}'", v.name);
    for (const auto& v : system_.outputs)
      if (term_index(v.terms, term)) return fmt::format("output '{}'", v.name);
    return {};
  }

  template <class Variable>
  std::optional<std::size_t> resolve_term(const Variable& variable, const ast::Name& term, std::string_view kind) {
    if (const auto index = term_index(variable.terms, term.text)) return index;
    const std::string owner = owner_of(term.text);
    if (!owner.empty())
      diag_.error(term.position, fmt::format("'{}' is a term of {}, not of {} '{}'", term.text, owner, kind, variable.name));
    else
      diag_.error(term.position, fmt::format("{} '{}' has no term '{}'; its terms are {}", kind, variable.name, term.text,
                                             term_list(variable.terms)));
    return std::nullopt;
  }

  std::optional<std::size_t> input_term(std::size_t input, const ast::Name& term) {
    return resolve_term(system_.inputs[input], term, "input");
  }
  std::optional<std::size_t> output_term(std::size_t output, const ast::Name& term) {
    return resolve_term(system_.outputs[output], term, "output");
  }

  /// Sets conditions[input] = term, rejecting a second test of the same input.
  bool condition(Conditions& conditions, std::vector<Position>& tested_at, std::size_t input, std::size_t term,
                 const ast::Name& where) {
    if (conditions[input] != any_term) {
      diag_.error(where.position, fmt::format("'{}' is tested twice in this rule", where.text));
      diag_.note(tested_at[input], "tested here first");
      return false;
    }
    conditions[input] = term;
    tested_at[input] = where.position;
    return true;
  }

  /// A condition in the thesis's semantics is a conjunction of clauses (the
  /// dialect check has refused `or` and hedges); grouping does not matter,
  /// since a rule folds its inputs in declaration order.
  bool clauses(const ast::Condition& written, Conditions& conditions, std::vector<Position>& tested_at) {
    bool ok = true;
    for (const auto& node : written) {
      if (node.kind != ast::ConditionNode::Kind::clause) continue;
      const ast::Clause& c = node.clause;
      const auto input = resolve(c.variable, false, "conditions test inputs");
      const auto term = input ? input_term(*input, c.term) : std::nullopt;
      ok = term && condition(conditions, tested_at, *input, *term, c.variable) && ok;
    }
    return ok;
  }

  // ---- rules --------------------------------------------------------------

  std::string describe(const Conditions& conditions) const {
    std::string out;
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      if (conditions[i] == any_term) continue;
      out += fmt::format("{}{} is {}", out.empty() ? "" : " and ", system_.inputs[i].name, system_.inputs[i].terms[conditions[i]].name);
    }
    return out;
  }

  /// Adds a rule unless an identical condition already concludes the same output.
  void emit(Rule rule, Position at) {
    const auto [it, inserted] = rule_sites_.try_emplace({rule.output, rule.conditions}, RuleSite{rules_.size(), at});
    if (!inserted) {
      const Rule& first = rules_[it->second.rule];
      const auto& terms = system_.outputs[rule.output].terms;
      if (first.term != rule.term) {
        diag_.error(at, fmt::format("'{}' is given two values when {}: {} here, {} before", system_.outputs[rule.output].name,
                                    describe(rule.conditions), terms[rule.term].name, terms[first.term].name));
        diag_.note(it->second.at, fmt::format("{} is concluded here", terms[first.term].name));
      } else {
        diag_.warning(at, fmt::format("this rule repeats an earlier one ({} then {} is {})", describe(rule.conditions),
                                      system_.outputs[rule.output].name, terms[rule.term].name));
        diag_.note(it->second.at, "the earlier rule");
      }
      return;
    }
    rules_.push_back(std::move(rule));
  }

  void add(const ast::RuleDecl& decl) {
    Conditions conditions(system_.inputs.size(), any_term);
    std::vector<Position> tested_at(system_.inputs.size());
    bool ok = clauses(decl.conditions, conditions, tested_at);
    for (const auto& c : decl.conclusions) {
      const auto output = resolve(c.variable, true, "a rule concludes an output");
      const auto term = output ? output_term(*output, c.term) : std::nullopt;
      if (!ok || !term) continue;
      emit({conditions, *output, *term, fmt::format("line {}", decl.position.line)}, c.variable.position);
    }
  }

  /// Each distinct name once; an error at every repeat.
  bool distinct(const std::vector<ast::Name>& names, std::string_view what) {
    std::map<std::string_view, Position> seen;
    bool ok = true;
    for (const auto& n : names) {
      const auto [it, inserted] = seen.try_emplace(n.text, n.position);
      if (inserted) continue;
      diag_.error(n.position, fmt::format("{} '{}' appears twice", what, n.text));
      diag_.note(it->second, "first here");
      ok = false;
    }
    return ok;
  }

  void add(const ast::MapDecl& map) {
    bool ok = distinct(map.outputs, "output");
    std::vector<std::size_t> outputs;
    for (const auto& o : map.outputs)
      if (const auto index = resolve(o, true, "a map's cells conclude an output")) outputs.push_back(*index);
    if (map.row_variables.size() != map.outputs.size()) {
      diag_.error(map.row_variables.front().position,
                  fmt::format("the map concludes {} output{} but its header names {} row variable{}; give one row variable "
                              "per output, in the same order",
                              map.outputs.size(), map.outputs.size() == 1 ? "" : "s", map.row_variables.size(),
                              map.row_variables.size() == 1 ? "" : "s"));
      ok = false;
    }
    std::vector<std::size_t> rows;
    for (const auto& r : map.row_variables)
      if (const auto index = resolve(r, false, "a grid's rows are an input's terms")) rows.push_back(*index);
    const auto column = resolve(map.column_variable, false, "a grid's columns are an input's terms");
    if (!ok || outputs.size() != map.outputs.size() || rows.size() != map.row_variables.size() || !column) return;

    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k] == *column) {
        diag_.error(map.row_variables[k].position, fmt::format("'{}' cannot be both the rows and the columns", map.column_variable.text));
        return;
      }
    Conditions base(system_.inputs.size(), any_term);
    std::vector<Position> tested_at(system_.inputs.size());
    if (!clauses(map.when, base, tested_at)) return;
    for (std::size_t k = 0; k < rows.size(); ++k)
      for (const std::size_t axis : {rows[k], *column})
        if (base[axis] != any_term) {
          const auto& axis_name = axis == *column ? map.column_variable : map.row_variables[k];
          diag_.error(axis_name.position, fmt::format("'{}' is fixed by 'when' and is also a grid axis", axis_name.text));
          diag_.note(tested_at[axis], "fixed here");
          return;
        }

    std::vector<std::optional<std::size_t>> columns;
    for (const auto& c : map.columns) columns.push_back(input_term(*column, c));
    ok = distinct(map.columns, "column") && std::all_of(columns.begin(), columns.end(), [](const auto& c) { return c.has_value(); });
    std::vector<ast::Name> labels;
    for (const auto& row : map.rows) labels.push_back(row.label);
    ok = distinct(labels, "row") && ok;
    if (!ok) return;

    const std::string title = comment_above(source_, map.position);
    for (const auto& row : map.rows) {
      std::vector<std::size_t> row_terms;
      for (const std::size_t r : rows)
        if (const auto t = input_term(r, row.label)) row_terms.push_back(*t);
      if (row_terms.size() != rows.size()) continue;
      if (row.cells.size() != columns.size()) {
        const Position at = row.cells.size() > columns.size() ? row.cells[columns.size()].position : row.label.position;
        diag_.error(at, fmt::format("row '{}' has {} cell{} but the header has {} column{}", row.label.text, row.cells.size(),
                                    row.cells.size() == 1 ? "" : "s", columns.size(), columns.size() == 1 ? "" : "s"));
        continue;
      }
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const ast::Name& cell = row.cells[c];
        if (cell.text == "-") continue;
        for (std::size_t k = 0; k < outputs.size(); ++k) {
          const auto term = output_term(outputs[k], cell);
          if (!term) continue;
          Conditions conditions = base;
          conditions[rows[k]] = row_terms[k];
          conditions[*column] = *columns[c];
          std::string origin = fmt::format("line {}{}", cell.position.line, title.empty() ? "" : ", " + title);
          emit({std::move(conditions), outputs[k], *term, std::move(origin)}, cell.position);
        }
      }
    }
  }

  // ---- warnings -----------------------------------------------------------

  /// The interval an input is judged over: its range, else its breakpoints' span.
  static Range span_of(const SystemInput& input) {
    if (std::isfinite(input.low)) return {input.low, input.high};
    return fuzzc_extent(input);
  }

  /// Two checks per input over its range: a term that is 0 all over it (its
  /// rules can never fire there), and memberships that do not add up to 1.
  /// Memberships are piecewise linear with kinks only at breakpoints, so their
  /// sum is checked at every breakpoint in the range and at its ends.
  void warn_partitions() {
    for (std::size_t i = 0; i < system_.inputs.size(); ++i) {
      const auto& input = system_.inputs[i];
      const Range range = span_of(input);
      std::vector<double> points{range.low, range.high};
      for (const auto& t : input.terms)
        for (const double b : t.parameters)
          if (b > range.low && b < range.high) points.push_back(b);
      std::sort(points.begin(), points.end());
      points.erase(std::unique(points.begin(), points.end()), points.end());
      // Midpoints too: a term whose support falls between two points shows there.
      const std::size_t corners = points.size();
      for (std::size_t k = 0; k + 1 < corners; ++k) points.push_back((points[k] + points[k + 1]) / 2);

      for (std::size_t t = 0; t < input.terms.size(); ++t) {
        const bool somewhere = std::any_of(points.begin(), points.end(), [&](double x) { return fuzzc_membership(input.terms[t], x) > 0; });
        if (somewhere) continue;
        const auto rules = std::count_if(rules_.begin(), rules_.end(), [&](const Rule& r) { return r.conditions[i] == t; });
        diag_.warning(input_terms_declared_[i][t],
                      fmt::format("term '{}' of input '{}' is 0 all over {} .. {}, so the {} testing it never {} there",
                                  input.terms[t].name, input.name, shortest(range.low), shortest(range.high),
                                  rules == 1 ? "rule" : fmt::format("{} rules", rules), rules == 1 ? "fires" : "fire"));
      }
      for (std::size_t k = 0; k < corners; ++k) {
        double sum = 0;
        for (const auto& term : input.terms) sum += fuzzc_membership(term, points[k]);
        if (std::abs(sum - 1) <= 1e-9) continue;
        diag_.warning(variables_.at(input.name).declared,
                      fmt::format("the memberships of '{}' add up to {} at {}, not 1 (checked at every breakpoint in {} .. {})",
                                  input.name, shortest(sum), shortest(points[k]), shortest(range.low), shortest(range.high)));
        break;
      }
    }
  }

  /// The rules into the System's one block, each output's operators set: the
  /// .fuzzy file's names as the norms and the weighted defuzzifier they are.
  void finish() {
    const std::string_view disjunction = aggregation_specs[operators_.aggregation].fll_disjunction;
    const std::string_view weighted = defuzzifier_specs[operators_.defuzzifier].fll;
    for (SystemOutput& out : system_.outputs) {
      out.aggregation = disjunction.empty() ? no_operator : *find_spec(snorm_specs(), disjunction);
      out.defuzzifier = {.family = Defuzzifier::Family::weighted,
                         .spec = *find_spec(weighted_defuzzifier_specs(), weighted.substr(0, weighted.find(' '))),
                         .type = WeightedType::takagi_sugeno};
    }
    RuleBlock& block = system_.blocks.emplace_back();
    block.conjunction = *find_spec(tnorm_specs(), conjunction_specs[operators_.conjunction].fll);
    for (Rule& r : rules_) {
      SystemRule& rule = block.rules.emplace_back();
      rule.origin = std::move(r.origin);
      for (std::size_t i = 0; i < r.conditions.size(); ++i) {  // conjoined in input order, as the thesis folds them
        if (r.conditions[i] == any_term) continue;
        rule.nodes.push_back({Condition::Kind::proposition, {false, i, r.conditions[i], {}}});
        if (rule.nodes.size() > 1)
          rule.nodes.push_back({Condition::Kind::conjunction, {}, rule.nodes.size() == 2 ? 0 : rule.nodes.size() - 2, rule.nodes.size() - 1});
      }
      if (rule.nodes.empty()) rule.nodes.push_back({Condition::Kind::proposition, {false, 0, no_term, {}}});
      rule.conclusions.push_back({r.output, r.term, {}});
      rule.text = rule_text(system_, rule, Grouping::needed);
    }
  }

  const Source& source_;
  Diagnostics& diag_;
  System system_;
  Operators operators_;
  std::vector<Rule> rules_;
  std::map<std::string, Variable, std::less<>> variables_;
  std::vector<std::vector<Position>> input_terms_declared_;
  std::map<std::string, Position, std::less<>> operators_set_;
  std::map<std::pair<std::size_t, Conditions>, RuleSite> rule_sites_;
};

}  // namespace

std::optional<System> lower(const ast::File& file, const Source& source, Diagnostics& diagnostics) {
  if (file.semantics) return lower_system(file, source, diagnostics);
  return Lowering(source, diagnostics).run(file);
}

}  // namespace fuzzy::dsl
