// The semantic pass for `semantics fuzzylite` and `semantics matlab`: a .fuzzy
// file to the System it means, names resolved and everything fuzzylite would
// find only when running checked here, each message at the token it is about
// (matlab_checks.hpp refuses what a FIS cannot hold). The words are the
// spec lists' own, in snake case (`sigmoid_difference`, `algebraic_product`).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/fis_names.hpp"
#include "fuzzy/engine/spec_list.hpp"
#include "matlab_checks.hpp"
#include "suggestion.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {
namespace {

constexpr Spelling fuzzy_spelling = Spelling::fuzzy;

class SystemLowering {
 public:
  SystemLowering(const Source& source, Diagnostics& diagnostics) : source_(source), diag_(diagnostics) {}

  std::optional<System> run(const ast::File& file) {
    if (file.semantics->text != "fuzzylite" && file.semantics->text != "matlab") {
      diag_.error(file.semantics->position, fmt::format("unknown semantics '{}'; fuzzc knows fuzzylite and matlab", file.semantics->text));
      return std::nullopt;
    }
    matlab_ = file.semantics->text == "matlab";
    if (matlab_) {
      check_matlab(file, diag_);
      system_.semantics = Semantics::matlab;
      system_.tolerance = Tolerance{0.0};
    }
    system_.name = file.system.text;
    system_.source = source_.name;
    // Blocks: the top level's (when it has operators, rules or maps) first, then each `block`.
    const bool top_block = std::any_of(file.declarations.begin(), file.declarations.end(), [](const ast::Declaration& d) {
      if (const auto* op = std::get_if<ast::OperatorDecl>(&d)) return op->block == 0 && is_block_operator(op->keyword.text);
      if (const auto* rule = std::get_if<ast::RuleDecl>(&d)) return rule->block == 0;
      if (const auto* map = std::get_if<ast::MapDecl>(&d)) return map->block == 0;
      return false;
    });
    // A FIS has its one block even without rules.
    const bool first_block = top_block || matlab_;
    if (first_block) system_.blocks.emplace_back();
    block_offset_ = first_block ? 0 : -1;
    for (const auto& d : file.declarations) {
      if (const auto* input = std::get_if<ast::InputDecl>(&d)) declare(*input);
      if (const auto* output = std::get_if<ast::OutputDecl>(&d)) declare(*output);
      if (const auto* block = std::get_if<ast::BlockDecl>(&d)) declare(*block);
    }
    for (const auto& d : file.declarations)
      if (const auto* op = std::get_if<ast::OperatorDecl>(&d)) declare(*op);
    apply_output_defaults();
    if (matlab_)
      for (auto& out : system_.outputs) out.default_value = (out.low + out.high) / 2;  // evalfis when no rule fires
    read_terms();
    for (const auto& d : file.declarations) {
      if (const auto* rule = std::get_if<ast::RuleDecl>(&d)) add(*rule);
      if (const auto* map = std::get_if<ast::MapDecl>(&d)) add(*map);
    }
    check_system(system_, concluded_, linear_terms_, fuzzy_spelling, complain_);
    if (matlab_) check_fis_outputs();
    if (diag_.has_errors()) return std::nullopt;
    return std::move(system_);
  }

 private:
  struct Variable {
    bool is_output = false;
    std::size_t index = 0;
    Position declared;
  };

  static bool is_block_operator(std::string_view keyword) {
    return keyword == "conjunction" || keyword == "disjunction" || keyword == "implication" || keyword == "activation";
  }

  void error(const Position& at, std::string message) { diag_.error(at, std::move(message)); }
  std::string origin(const Position& at) const { return fmt::format("{}:{}", source_.name, at.line); }

  std::size_t block_index(std::size_t block) const { return static_cast<std::size_t>(static_cast<long>(block) + block_offset_); }

  // ---- variables ----------------------------------------------------------

  bool declare_variable(const ast::Name& name, bool is_output, std::size_t index) {
    const auto [it, inserted] = variables_.try_emplace(name.text, Variable{is_output, index, name.position});
    if (inserted) return true;
    error(name.position, fmt::format("'{}' is declared twice", name.text));
    diag_.note(it->second.declared, "first declared here");
    return false;
  }

  /// lock_range, lock_previous, disabled: the ones `allowed` names.
  void flags(const std::vector<ast::Name>& written, std::initializer_list<std::string_view> allowed, bool* lock_range, bool* lock_previous,
             bool* enabled) {
    for (const auto& f : written) {
      if (std::find(allowed.begin(), allowed.end(), f.text) == allowed.end()) {
        std::string list;
        for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        error(f.position, fmt::format("unknown flag '{}'; expected {}", f.text, list));
      } else if (f.text == "lock_range") {
        *lock_range = true;
      } else if (f.text == "lock_previous") {
        *lock_previous = true;
      } else {
        *enabled = false;
      }
    }
  }

  void range(const std::optional<ast::Number>& low, const std::optional<ast::Number>& high, double& lo, double& hi) {
    if (!low || !high) return;
    for (const auto* n : {&*low, &*high})
      if (std::isnan(n->value)) error(n->position, "a range's ends are numbers, not nan");
    lo = low->value;
    hi = high->value;
  }

  void declare(const ast::InputDecl& decl) {
    SystemInput in;
    in.name = decl.name.text;
    in.origin = origin(decl.name.position);
    range(decl.range_low, decl.range_high, in.low, in.high);
    flags(decl.flags, {"lock_range", "disabled"}, &in.lock_range, nullptr, &in.enabled);
    if (!declare_variable(decl.name, false, system_.inputs.size())) return;
    inputs_.push_back(&decl);
    system_.inputs.push_back(std::move(in));
  }

  void declare(const ast::OutputDecl& decl) {
    SystemOutput out;
    out.name = decl.name.text;
    out.origin = origin(decl.name.position);
    range(decl.range_low, decl.range_high, out.low, out.high);
    flags(decl.flags, {"lock_range", "lock_previous", "disabled"}, &out.lock_range, &out.lock_previous, &out.enabled);
    if (decl.default_value) out.default_value = decl.default_value->value;
    if (!declare_variable(decl.name, true, system_.outputs.size())) return;
    std::set<std::string> given;
    for (const auto& op : decl.settings) {
      if (!given.insert(op.keyword.text).second) {
        error(op.keyword.position, fmt::format("output '{}' chooses its {} twice", decl.name.text, op.keyword.text));
        continue;
      }
      setting(op, out);
    }
    own_settings_.push_back(std::move(given));
    outputs_.push_back(&decl);
    system_.outputs.push_back(std::move(out));
  }

  void declare(const ast::BlockDecl& decl) {
    RuleBlock block;
    block.name = decl.name.text;
    block.origin = origin(decl.name.position);
    bool unused = false;
    flags(decl.flags, {"disabled"}, &unused, nullptr, &block.enabled);
    system_.blocks.push_back(std::move(block));
  }

  std::vector<Word> words_of(const ast::OperatorDecl& op) const {
    std::vector<Word> words{{op.value.text, op.value.position.byte}};
    for (const auto& a : op.arguments) words.push_back({a.text, a.position.byte});
    return words;
  }

  template <class Specs>
  std::size_t norm(const ast::OperatorDecl& op, const Specs& specs, std::string_view what) {
    if (!op.arguments.empty()) error(op.arguments.front().position, fmt::format("a {} takes no parameters", what));
    if (op.value.text == "none") return no_operator;
    if (const auto i = find_spelled(specs, op.value.text, fuzzy_spelling)) return *i;
    error(op.value.position, fmt::format("unknown {} '{}'; expected none, {}", what, op.value.text, spelled_list(specs, fuzzy_spelling)));
    return no_operator;
  }

  /// aggregation or defuzzifier: an output's own, or the top level's default for outputs without one.
  void setting(const ast::OperatorDecl& op, SystemOutput& out) {
    if (op.keyword.text == "aggregation") {
      out.aggregation = norm(op, snorm_specs(), "S-norm");
    } else if (op.value.text == "none") {
      out.defuzzifier = {};
    } else if (matlab_) {
      (void)read_fis_defuzzifier(words_of(op), out.defuzzifier, complain_);
    } else {
      (void)read_defuzzifier(words_of(op), fuzzy_spelling, out.defuzzifier, complain_);
    }
  }

  void declare(const ast::OperatorDecl& op) {
    const std::string key = fmt::format("{}/{}", op.block, op.keyword.text);
    const auto [it, inserted] = operators_set_.try_emplace(key, op.keyword.position);
    if (!inserted) {
      error(op.keyword.position, fmt::format("the {} is chosen twice{}", op.keyword.text, op.block == 0 ? "" : " in this block"));
      diag_.note(it->second, "first chosen here");
      return;
    }
    if (!is_block_operator(op.keyword.text)) {
      if (op.block != 0) {
        error(op.keyword.position, fmt::format("an output's {} is chosen in the output, not in a rule block", op.keyword.text));
        return;
      }
      defaults_.push_back(&op);  // for every output that does not choose its own
      return;
    }
    RuleBlock& block = system_.blocks[block_index(op.block)];
    if (op.keyword.text == "conjunction") block.conjunction = norm(op, tnorm_specs(), "T-norm");
    if (op.keyword.text == "disjunction") block.disjunction = norm(op, snorm_specs(), "S-norm");
    if (op.keyword.text == "implication") block.implication = norm(op, tnorm_specs(), "T-norm");
    if (op.keyword.text == "activation" && op.value.text != "none") (void)read_activation(words_of(op), fuzzy_spelling, block, complain_);
  }

  void apply_output_defaults() {
    for (const ast::OperatorDecl* op : defaults_)
      for (std::size_t o = 0; o < system_.outputs.size(); ++o)
        if (!own_settings_[o].contains(op->keyword.text)) setting(*op, system_.outputs[o]);
  }

  // ---- terms --------------------------------------------------------------

  void read_terms() {
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      for (const auto& t : inputs_[i]->terms) add_term(false, i, t.name, &t, nullptr);
    }
    for (std::size_t o = 0; o < outputs_.size(); ++o) {
      for (const auto& t : outputs_[o]->terms) add_term(true, o, t.name, t.set ? &*t.set : nullptr, &t.value);
    }
    // Every variable is known now, and no term moves any more.
    for (const auto& f : formulas_) {
      Term& t = term_at(f.output, f.variable, f.term);
      // The variables before its own, of each kind in its order (as the FLL export and an
      // import keep them); an input's formula may name an output, which an FLL file may declare first.
      const ReadSoFar scope = f.output ? ReadSoFar{system_.inputs.size(), f.variable} : ReadSoFar{f.variable, system_.outputs.size()};
      (void)read_formula({f.written->formula->text, f.written->formula->position.byte}, system_, scope, t.formula, complain_);
    }
    for (const auto& l : linear_at_) linear_terms_.emplace_back(&term_at(l.output, l.variable, l.term), l.byte);
  }

  Term& term_at(bool output, std::size_t variable, std::size_t term) {
    return output ? system_.outputs[variable].terms[term] : system_.inputs[variable].terms[term];
  }

  void add_term(bool output, std::size_t variable, const ast::Name& name, const ast::InputTerm* shaped, const ast::Number* value) {
    std::vector<Term>& terms = output ? system_.outputs[variable].terms : system_.inputs[variable].terms;
    if (std::any_of(terms.begin(), terms.end(), [&](const Term& t) { return t.name == name.text; })) {
      error(name.position, fmt::format("a term named '{}' is already declared in this variable", name.text));
      return;
    }
    Term t;
    t.name = name.text;
    t.origin = fmt::format("{}:{}:{}", source_.name, name.position.line, name.position.column);
    if (shaped == nullptr) {  // `name = 0.5`: a Constant
      t.spec = *find_spelled(term_specs(), "constant", fuzzy_spelling);
      if (!std::isfinite(value->value)) error(value->position, fmt::format("value '{}' is not a finite number", value->text));
      t.parameters = {value->value};
      terms.push_back(std::move(t));
      return;
    }
    const auto spec = find_spelled(term_specs(), shaped->shape.text, fuzzy_spelling);
    if (!spec) {
      error(shaped->shape.position,
            fmt::format("unknown shape '{}'; under semantics fuzzylite the shapes are {}", shaped->shape.text, spelled_list(term_specs(), fuzzy_spelling)));
      return;
    }
    t.spec = *spec;
    const TermSpec& s = term_specs()[*spec];
    const std::string keyword = spelled(s.keyword, fuzzy_spelling);
    if (shaped->height) {
      if (!s.height) error(shaped->height->position, fmt::format("a {} term has no height", keyword));
      else if (!std::isfinite(shaped->height->value)) error(shaped->height->position, "a term's height is a finite number");
      else t.height = shaped->height->value;
    }
    if (s.arity == TermArity::formula) {
      formulas_.push_back({output, variable, terms.size(), shaped});
      terms.push_back(std::move(t));
      return;
    }
    for (const auto& b : shaped->breakpoints) {
      if (std::isnan(b.value)) error(b.position, fmt::format("a {} term's parameters are numbers, not nan", keyword));
      else if (std::isinf(b.value) && !s.infinite) error(b.position, fmt::format("a {} term's parameters must be finite", keyword));
      t.parameters.push_back(b.value);
    }
    const std::size_t n = t.parameters.size();
    if (s.arity == TermArity::fixed && n != s.count)
      error(shaped->shape.position, fmt::format("'{}' takes {} numbers ({}), got {}", keyword, s.count, s.parameters, n));
    if (s.arity == TermArity::pairs) {
      if (n < 2 || n % 2 != 0) error(shaped->shape.position, fmt::format("'{}' takes x, y pairs, got {} numbers", keyword, n));
      for (std::size_t k = 1; k < n / 2; ++k)
        if (t.parameters[2 * k] < t.parameters[2 * k - 2])
          error(shaped->breakpoints[2 * k].position, "a discrete term's points must be in increasing x");
    }
    if (s.arity == TermArity::coefficients) linear_at_.push_back({output, variable, terms.size(), shaped->shape.position.byte});
    // What a FIS refuses in a membership function (matlab_checks refused the term classes it has none for).
    if (matlab_ && std::any_of(t.parameters.begin(), t.parameters.end(), [](double p) { return std::isinf(p); }))
      error(shaped->shape.position, "a FIS term's parameters are finite");
    if (const FisTerm* fis = matlab_ ? fis_term_of(s.keyword) : nullptr; fis != nullptr && fis->count == t.parameters.size())
      if (const std::string problem = fis_parameter_problem(*fis, fis_parameters(*fis, t.parameters)); !problem.empty())
        error(shaped->shape.position, fmt::format("'{}' is MATLAB's '{}', which {}", keyword, fis->fis, problem));
    terms.push_back(std::move(t));
  }

  // ---- rules --------------------------------------------------------------

  std::optional<Variable> variable(const ast::Name& name) {
    const auto it = variables_.find(name.text);
    if (it != variables_.end()) return it->second;
    error(name.position, fmt::format("unknown variable '{}'{}", name.text, suggestion(name.text, variable_names(system_))));
    return std::nullopt;
  }

  const std::vector<Term>& terms_of(const Variable& v) const {
    return v.is_output ? system_.outputs[v.index].terms : system_.inputs[v.index].terms;
  }

  std::optional<std::size_t> hedges(const std::vector<ast::Name>& written, std::vector<Hedge>& out) {
    for (const auto& h : written) {
      const auto index = find_spelled(hedge_specs(), h.text, fuzzy_spelling);
      if (!index || hedge_specs()[*index].replaces_term || hedge_specs()[*index].takes_exponent) {
        error(h.position, fmt::format("unknown hedge '{}'; expected {}", h.text, "extremely, not, seldom, somewhat or very"));
        return std::nullopt;
      }
      out.push_back({*index});
    }
    return out.size();
  }

  std::optional<std::size_t> term_named(const Variable& v, const ast::Name& term) {
    const auto& terms = terms_of(v);
    if (const auto index = index_by_name(terms, term.text)) return index;
    std::string list;
    for (const auto& t : terms) list += (list.empty() ? "" : ", ") + t.name;
    error(term.position, fmt::format("{} '{}' has no term '{}'{}; its terms are {}", v.is_output ? "output" : "input",
                                     v.is_output ? system_.outputs[v.index].name : system_.inputs[v.index].name, term.text,
                                     suggestion(term.text, names_of(terms)), list));
    return std::nullopt;
  }

  /// A FIS output is Mamdani (membership functions, an aggregation and the
  /// block's implication) or Sugeno (numbers and linear terms of one
  /// coefficient per input and a constant), all of it, used or not.
  void check_fis_outputs() {
    const RuleBlock* block = system_.blocks.empty() ? nullptr : &system_.blocks.front();
    for (std::size_t o = 0; o < system_.outputs.size(); ++o) {
      const SystemOutput& out = system_.outputs[o];
      const Position& at = outputs_[o]->name.position;
      if (out.defuzzifier.family != Defuzzifier::Family::fis) continue;  // no defuzzifier: matlab_checks said so
      const bool mamdani = fis_defuzzifier_specs()[out.defuzzifier.spec].defuzzify != nullptr;
      if (mamdani && (out.aggregation == no_operator || block == nullptr || block->implication == no_operator))
        error(at, fmt::format("output '{}' is Mamdani ({}): a FIS names its aggregation and implication", out.name,
                              fis_defuzzifier_specs()[out.defuzzifier.spec].keyword));
      for (const Term& t : out.terms) {
        const TermSpec& s = term_specs()[t.spec];
        if (s.takagi_sugeno == mamdani)
          error(at, fmt::format("output '{}' is {}, so term '{}' cannot be {}", out.name, mamdani ? "Mamdani" : "Sugeno", t.name,
                                mamdani ? "a number or linear(...)" : "a membership function"));
        if (s.arity == TermArity::coefficients && t.parameters.size() != system_.inputs.size() + 1)
          error(at, fmt::format("term '{}' of output '{}' has {} numbers; a FIS's linear term has one per input ({}) and a constant", t.name,
                                out.name, t.parameters.size(), system_.inputs.size()));
      }
    }
  }

  /// Octave's `term^p`, the hedge applied first (semantics matlab only).
  bool power(const ast::Clause& c, std::vector<Hedge>& out) {
    if (!c.power) return true;
    if (!matlab_) {
      error(c.power->position, "a power hedge (term^p, Octave's) needs 'semantics matlab'");
      return false;
    }
    if (!(std::isfinite(c.power->value) && c.power->value > 0)) {
      error(c.power->position, "the exponent of a power hedge is a positive number");
      return false;
    }
    out.push_back({*find_spec(hedge_specs(), "power"), c.power->value});
    return true;
  }

  /// A clause of a condition: `any` stands in place of a term.
  bool proposition(const ast::Clause& c, Proposition& p) {
    const auto v = variable(c.variable);
    if (!v) return false;
    p.on_output = v->is_output;
    p.variable = v->index;
    if (!hedges(c.hedges, p.hedges) || !power(c, p.hedges)) return false;
    if (c.term.text == "any") {
      p.hedges.push_back({*find_spelled(hedge_specs(), "any", fuzzy_spelling)});
      p.term = no_term;
      return true;
    }
    const auto t = term_named(*v, c.term);
    if (!t) return false;
    p.term = *t;
    return true;
  }

  /// The postfix condition as the System's nodes; `and`/`or` need the block's operators.
  bool condition(const ast::Condition& written, const RuleBlock& block, std::vector<Condition>& nodes) {
    std::vector<std::size_t> stack;
    for (const auto& n : written) {
      if (n.kind == ast::ConditionNode::Kind::group) continue;  // parentheses: the tree already says it
      if (n.kind == ast::ConditionNode::Kind::clause) {
        Condition c;
        if (!proposition(n.clause, c.proposition)) return false;
        nodes.push_back(std::move(c));
      } else {
        const bool is_and = n.kind == ast::ConditionNode::Kind::conjunction;
        if ((is_and ? block.conjunction : block.disjunction) == no_operator) {
          error(n.position, fmt::format("this rule block has no {} for '{}' ({} none)", is_and ? "conjunction" : "disjunction",
                                        is_and ? "and" : "or", is_and ? "conjunction" : "disjunction"));
          return false;
        }
        const std::size_t right = stack.back();
        stack.pop_back();
        const std::size_t left = stack.back();
        stack.pop_back();
        nodes.push_back({is_and ? Condition::Kind::conjunction : Condition::Kind::disjunction, {}, left, right});
      }
      stack.push_back(nodes.size() - 1);
    }
    return true;
  }

  bool conclusion(const ast::Clause& c, std::size_t block, Conclusion& out) {
    const auto v = variable(c.variable);
    if (!v) return false;
    if (!v->is_output) {
      error(c.variable.position, fmt::format("'{}' is an input: a rule concludes outputs", c.variable.text));
      return false;
    }
    out.output = v->index;
    if (!hedges(c.hedges, out.hedges) || !power(c, out.hedges)) return false;
    const Defuzzifier& d = system_.outputs[out.output].defuzzifier;
    if (matlab_ && !out.hedges.empty() && d.family == Defuzzifier::Family::fis && fis_defuzzifier_specs()[d.spec].defuzzify) {
      error(c.hedges.empty() ? c.power->position : c.hedges.front().position,
            "a mamdani consequent with NOT or a hedge changes the output set itself; fuzzc cannot express that yet");
      return false;
    }
    if (c.term.text == "any") {
      error(c.term.position, "'any' has no place in a conclusion");
      return false;
    }
    const auto t = term_named(*v, c.term);
    if (!t) return false;
    out.term = *t;
    concluded_.push_back({block, out.output, out.term, c.variable.position.byte});
    return true;
  }

  void add(const ast::RuleDecl& decl) {
    const std::size_t b = block_index(decl.block);
    RuleBlock& block = system_.blocks[b];
    SystemRule rule;
    rule.origin = origin(decl.position);
    const std::size_t end = decl.conclusions.back().term.position.byte + decl.conclusions.back().term.text.size();
    rule.text = source_.text.substr(decl.position.byte, end - decl.position.byte);
    bool ok = condition(decl.conditions, block, rule.nodes);
    for (const auto& c : decl.conclusions) ok = conclusion(c, b, rule.conclusions.emplace_back()) && ok;
    if (decl.weight) {
      if (!std::isfinite(decl.weight->value)) error(decl.weight->position, "a rule's weight is a finite number");
      rule.weight = decl.weight->value;
    }
    if (ok) block.rules.push_back(std::move(rule));
  }

  /// A cell is the rule `if <when> and ROW is LABEL and COLUMN is HEADER then OUTPUT is CELL`, folded in that order.
  void add(const ast::MapDecl& map) {
    const std::size_t b = block_index(map.block);
    RuleBlock& block = system_.blocks[b];
    if (map.row_variables.size() != map.outputs.size()) {
      error(map.row_variables.front().position, "give one row variable per output, in the same order");
      return;
    }
    for (const auto& row : map.rows) {
      if (row.cells.size() != map.columns.size()) {
        error(row.label.position, fmt::format("row '{}' has {} cells but the header has {} columns", row.label.text, row.cells.size(),
                                              map.columns.size()));
        continue;
      }
      for (std::size_t c = 0; c < map.columns.size(); ++c) {
        if (row.cells[c].text == "-") continue;
        for (std::size_t k = 0; k < map.outputs.size(); ++k) {
          ast::Condition written = map.when;
          std::string text;
          const auto clause = [&](const ast::Name& variable, const std::vector<ast::Name>& hedges, const ast::Name& term) {
            written.push_back({ast::ConditionNode::Kind::clause, {variable, hedges, term, std::nullopt}, variable.position});
            if (written.size() > 1) written.push_back({ast::ConditionNode::Kind::conjunction, {}, variable.position});
            text += fmt::format("{}{} is", text.empty() ? "" : " and ", variable.text);
            for (const auto& h : hedges) text.append(" ").append(h.text);
            text.append(" ").append(term.text);
          };
          clause(map.row_variables[k], row.hedges, row.label);
          clause(map.column_variable, map.column_hedges[c], map.columns[c]);
          SystemRule rule;
          rule.origin = origin(row.cells[c].position);
          rule.text = fmt::format("{} then {} is {}", text, map.outputs[k].text, row.cells[c].text);
          bool ok = condition(written, block, rule.nodes);
          ok = conclusion({map.outputs[k], {}, row.cells[c], std::nullopt}, b, rule.conclusions.emplace_back()) && ok;
          if (ok) block.rules.push_back(std::move(rule));
        }
      }
    }
  }

  // ---- formulas -----------------------------------------------------------

  struct PendingFormula {
    bool output;
    std::size_t variable, term;
    const ast::InputTerm* written;
  };

  const Source& source_;
  Diagnostics& diag_;
  System system_;
  long block_offset_ = 0;
  bool matlab_ = false;
  std::map<std::string, Variable, std::less<>> variables_;
  std::vector<const ast::InputDecl*> inputs_;
  std::vector<const ast::OutputDecl*> outputs_;
  std::vector<std::set<std::string>> own_settings_;
  std::vector<const ast::OperatorDecl*> defaults_;
  std::map<std::string, Position> operators_set_;
  std::vector<PendingFormula> formulas_;
  struct LinearAt {
    bool output;
    std::size_t variable, term, byte;
  };
  std::vector<LinearAt> linear_at_;
  std::vector<std::pair<const Term*, std::size_t>> linear_terms_;
  std::vector<Concluded> concluded_;
  Complain complain_ = [this](std::size_t byte, std::string message) { diag_.error(position_at(source_.text, byte), std::move(message)); };
};

}  // namespace

std::optional<System> lower_system(const ast::File& file, const Source& source, Diagnostics& diagnostics) {
  return SystemLowering(source, diagnostics).run(file);
}

}  // namespace fuzzy::dsl
