// fuzzylite's FLL, read line by line as fuzzylite's FllImporter does
// (`key: value`, `#` comments, blocks opened by InputVariable, OutputVariable
// and RuleBlock), with every word's place kept for the messages. Rules and
// formulas are read once every variable is known.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/engine/spec_list.hpp"
#include "suggestion.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {
namespace {

/// fuzzylite keeps only [A-Za-z0-9_.] of a name.
std::string valid_name(std::string_view text) {
  std::string out;
  for (const char c : text)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') out += c;
  return out;
}

/// A rule line kept for the second pass.
struct PendingRule {
  std::size_t block;
  Word text;
};
struct PendingFormula {
  bool output;
  std::size_t variable;
  std::size_t term;
  Word text;
  ReadSoFar scope;  ///< the variables read before this term's, in the file's order
};

class Reader {
 public:
  Reader(const Source& source, Diagnostics& diagnostics) : source_(source), diagnostics_(diagnostics) {}

  std::optional<System> read() {
    system_.source = source_.name;
    const std::string_view text = source_.text;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      line = line.substr(0, line.find('#'));
      read_line(trimmed(line, start));
      if (end == text.size()) break;
      start = end + 1;
    }
    for (const PendingFormula& f : formulas_) read_formula(f);
    for (const PendingRule& r : rules_) read_rule(r);
    check_outputs();
    if (diagnostics_.has_errors()) return std::nullopt;
    return std::move(system_);
  }

 private:
  enum class Section { none, input, output, block };

  void error(std::size_t byte, std::string message) { diagnostics_.error(position_at(source_.text, byte), std::move(message)); }
  std::string origin(std::size_t byte) const { return fmt::format("{}:{}", source_.name, position_at(source_.text, byte).line); }
  void warning(std::size_t byte, std::string message) { diagnostics_.warning(position_at(source_.text, byte), std::move(message)); }

  void read_line(Word line) {
    if (line.text.empty()) return;
    const std::size_t colon = line.text.find(':');
    if (colon == std::string_view::npos) {
      error(line.byte, "expected 'key: value'");
      return;
    }
    const Word key = trimmed(line.text.substr(0, colon), line.byte);
    const Word value = trimmed(line.text.substr(colon + 1), line.byte + colon + 1);
    if (key.text == "Engine") {
      system_.name = std::string(value.text);
    } else if (key.text == "description" && section_ == Section::none) {
      system_.description = std::string(value.text);
    } else if (key.text == "InputVariable") {
      section_ = Section::input;
      system_.inputs.push_back({});
      system_.inputs.back().name = variable_name(value, "input variable");
      system_.inputs.back().origin = origin(key.byte);
    } else if (key.text == "OutputVariable") {
      section_ = Section::output;
      system_.outputs.push_back({});
      system_.outputs.back().name = variable_name(value, "output variable");
      system_.outputs.back().origin = origin(key.byte);
    } else if (key.text == "RuleBlock") {
      section_ = Section::block;
      system_.blocks.push_back({});
      block_scopes_.push_back({system_.inputs.size(), system_.outputs.size()});
      system_.blocks.back().name = std::string(value.text);
      system_.blocks.back().origin = origin(key.byte);
    } else if (section_ == Section::input) {
      input_key(system_.inputs.back(), key, value);
    } else if (section_ == Section::output) {
      output_key(system_.outputs.back(), key, value);
    } else if (section_ == Section::block) {
      block_key(system_.blocks.back(), key, value);
    } else {
      error(key.byte, fmt::format("'{}' outside a block: expected Engine, description, InputVariable, OutputVariable or RuleBlock", key.text));
    }
  }

  std::string variable_name(Word value, std::string_view what) {
    std::string name = valid_name(value.text);
    if (name.empty()) {
      error(value.byte, fmt::format("expected the {}'s name", what));
    } else if (const auto [first, inserted] = variable_names_.try_emplace(name, value.byte); !inserted) {
      error(value.byte, fmt::format("a variable named '{}' is already declared", name));
      diagnostics_.note(position_at(source_.text, first->second), "first declared here");
    }
    return name;
  }

  void input_key(SystemInput& in, Word key, Word value) {
    if (key.text == "description") in.description = std::string(value.text);
    else if (key.text == "enabled") boolean(value, in.enabled);
    else if (key.text == "range") range(value, in.low, in.high);
    else if (key.text == "lock-range") boolean(value, in.lock_range);
    else if (key.text == "term") term(in.terms, value, false, system_.inputs.size() - 1);
    else error(key.byte, fmt::format("unknown key '{}' in an InputVariable: expected description, enabled, range, lock-range or term", key.text));
  }

  void output_key(SystemOutput& out, Word key, Word value) {
    if (key.text == "description") out.description = std::string(value.text);
    else if (key.text == "enabled") boolean(value, out.enabled);
    else if (key.text == "range") range(value, out.low, out.high);
    else if (key.text == "lock-range") boolean(value, out.lock_range);
    else if (key.text == "lock-previous" || key.text == "lock-valid") boolean(value, out.lock_previous);
    else if (key.text == "default") {
      const auto v = fll_number(value.text);
      if (v) out.default_value = *v;
      else error(value.byte, fmt::format("expected the default value, a number or nan, not '{}'", value.text));
    } else if (key.text == "aggregation" || key.text == "accumulation") {
      out.aggregation = norm(snorm_specs(), value, "S-norm");
    } else if (key.text == "defuzzifier") defuzzifier(out.defuzzifier, value);
    else if (key.text == "term") term(out.terms, value, true, system_.outputs.size() - 1);
    else
      error(key.byte, fmt::format("unknown key '{}' in an OutputVariable: expected description, enabled, range, lock-range, "
                                  "aggregation, defuzzifier, default, lock-previous or term", key.text));
  }

  void block_key(RuleBlock& block, Word key, Word value) {
    if (key.text == "description") block.description = std::string(value.text);
    else if (key.text == "enabled") boolean(value, block.enabled);
    else if (key.text == "conjunction") block.conjunction = norm(tnorm_specs(), value, "T-norm");
    else if (key.text == "disjunction") block.disjunction = norm(snorm_specs(), value, "S-norm");
    else if (key.text == "implication") {
      block.implication = norm(tnorm_specs(), value, "T-norm");
    } else if (key.text == "activation") activation(block, value);
    else if (key.text == "rule") rules_.push_back({system_.blocks.size() - 1, value});
    else
      error(key.byte, fmt::format("unknown key '{}' in a RuleBlock: expected description, enabled, conjunction, disjunction, "
                                  "implication, activation or rule", key.text));
  }

  void boolean(Word value, bool& out) {
    if (value.text == "true") out = true;
    else if (value.text == "false") out = false;
    else error(value.byte, fmt::format("expected true or false, not '{}'", value.text));
  }

  void range(Word value, double& low, double& high) {
    const auto w = split_words(value.text, value.byte);
    if (w.size() != 2) {
      error(value.byte, "expected the range as two numbers, 'LOW HIGH'");
      return;
    }
    const auto lo = fll_number(w[0].text), hi = fll_number(w[1].text);
    if (!lo || std::isnan(*lo)) return error(w[0].byte, fmt::format("expected the low end of the range, a number, not '{}'", w[0].text));
    if (!hi || std::isnan(*hi)) return error(w[1].byte, fmt::format("expected the high end of the range, a number, not '{}'", w[1].text));
    low = *lo;
    high = *hi;
  }

  template <class Specs>
  std::size_t norm(const Specs& specs, Word value, std::string_view what) {
    if (value.text == "none" || value.text.empty()) return no_operator;
    if (const auto i = find_spec(specs, value.text)) return *i;
    error(value.byte, fmt::format("unknown {} '{}': expected none, {}", what, value.text, keywords_of(specs)));
    return no_operator;
  }

  void activation(RuleBlock& block, Word value) {
    const auto w = split_words(value.text, value.byte);
    if (w.empty() || w[0].text == "none") return;
    if (const auto t = find_spec(tnorm_specs(), w[0].text); t && w.size() == 1) {
      // fuzzylite 5 wrote the implication here; fuzzylite 6 still reads it so.
      warning(w[0].byte, fmt::format("'activation: {}' is fuzzylite 5's way to say 'implication: {}'", w[0].text, w[0].text));
      block.implication = *t;
      return;
    }
    (void)read_activation(w, Spelling::fll, block, complain_);
  }

  void defuzzifier(Defuzzifier& d, Word value) {
    const auto w = split_words(value.text, value.byte);
    if (w.empty() || w[0].text == "none") {
      d = {};
      return;
    }
    (void)read_defuzzifier(w, Spelling::fll, d, complain_);
  }

  void term(std::vector<Term>& terms, Word value, bool output, std::size_t variable) {
    const std::size_t declared = terms.size();
    read_term(terms, value, output, variable);
    // A term whose line has an error after its name still has that name, so that a rule naming
    // it adds no 'unknown term' to the error already reported (its rule is dropped quietly).
    const auto w = split_words(value.text, value.byte);
    if (terms.size() == declared && !w.empty() && !valid_name(w[0].text).empty() && !index_by_name(terms, w[0].text))
      unreadable_terms_.insert({output, variable, valid_name(w[0].text)});
  }

  /// Whether `name` is a term of the variable whose line could not be read.
  bool unreadable(bool output, std::size_t variable, std::string_view name) const {
    return unreadable_terms_.count({output, variable, std::string(name)}) > 0;
  }

  void read_term(std::vector<Term>& terms, Word value, bool output, std::size_t variable) {
    const auto w = split_words(value.text, value.byte);
    if (w.size() < 2) return error(value.byte, "expected a term as 'NAME Class PARAMETERS...'");
    Term t;
    t.name = valid_name(w[0].text);
    const Position at = position_at(source_.text, value.byte);
    t.origin = fmt::format("{}:{}:{}", source_.name, at.line, at.column);
    if (t.name.empty()) return error(w[0].byte, "expected the term's name");
    for (const Term& other : terms)
      if (other.name == t.name) return error(w[0].byte, fmt::format("a term named '{}' is already declared in this variable", t.name));
    const auto spec = find_spec(term_specs(), w[1].text);
    if (!spec) return error(w[1].byte, fmt::format("unknown term class '{}': expected {}", w[1].text, keywords_of(term_specs())));
    t.spec = *spec;
    const TermSpec& s = term_specs()[*spec];
    if (s.arity == TermArity::formula) {
      const std::size_t offset = w[1].byte + w[1].text.size() - value.byte;
      const Word formula = trimmed(value.text.substr(offset), value.byte + offset);
      if (formula.text.empty()) return error(w[1].byte, "a Function term needs its formula after 'Function'");
      t.formula.source = std::string(formula.text);
      // Its own variable is the last of its kind so far.
      const ReadSoFar scope{system_.inputs.size() - (output ? 0 : 1), system_.outputs.size() - (output ? 1 : 0)};
      formulas_.push_back({output, variable, terms.size(), formula, scope});
      terms.push_back(std::move(t));
      return;
    }
    std::vector<double> numbers;
    for (std::size_t i = 2; i < w.size(); ++i) {
      const auto v = fll_number(w[i].text);
      if (!v) return error(w[i].byte, fmt::format("expected a number, not '{}'", w[i].text));
      if (std::isnan(*v)) return error(w[i].byte, fmt::format("a {} term's parameters must be numbers, not nan", s.keyword));
      if (std::isinf(*v) && !s.infinite) return error(w[i].byte, fmt::format("a {} term's parameters must be finite", s.keyword));
      numbers.push_back(*v);
    }
    const auto usage = [&] {
      return fmt::format("{} takes {}{}", s.keyword, s.parameters, s.height ? " [height]" : "");
    };
    switch (s.arity) {
      case TermArity::fixed:
        if (numbers.size() < s.count) return error(w.back().byte, fmt::format("too few numbers: {}", usage()));
        if (numbers.size() > s.count + (s.height ? 1 : 0)) return error(w[2 + s.count + (s.height ? 1 : 0)].byte, fmt::format("too many numbers: {}", usage()));
        break;
      case TermArity::pairs:
        if (numbers.size() < 2) return error(w.back().byte, fmt::format("too few numbers: {}", usage()));
        for (std::size_t k = 1; k < numbers.size() / 2; ++k)
          if (numbers[2 * k] < numbers[2 * k - 2])
            return error(w[2 + 2 * k].byte, "a Discrete term's points must be in increasing x (fuzzylite does not sort them)");
        break;
      case TermArity::coefficients:
      case TermArity::formula: break;
    }
    if (s.height && (s.arity == TermArity::fixed ? numbers.size() > s.count : numbers.size() % 2 == 1)) {
      t.height = numbers.back();
      numbers.pop_back();
    }
    if (s.arity == TermArity::coefficients) linear_terms_.push_back({output, variable, terms.size(), w[1]});
    t.parameters = std::move(numbers);
    terms.push_back(std::move(t));
  }

  // ---- second pass: formulas -------------------------------------------------

  void read_formula(const PendingFormula& f) {
    Term& t = f.output ? system_.outputs[f.variable].terms[f.term] : system_.inputs[f.variable].terms[f.term];
    (void)fuzzy::dsl::read_formula(f.text, system_, f.scope, t.formula, complain_);
  }

  // ---- second pass: rules ----------------------------------------------------

  class RuleParser {
   public:
    RuleParser(Reader& reader, const System& system, const RuleBlock& block, ReadSoFar scope, std::vector<Word> words, SystemRule& rule)
        : reader_(reader), system_(system), block_(block), scope_(scope), words_(std::move(words)), rule_(rule) {}

    bool parse(std::size_t end_byte) {
      end_byte_ = end_byte;
      if (!keyword("if", "a rule starts with 'if'")) return false;
      if (!disjunction()) return false;
      if (!keyword("then", "expected 'and', 'or' or 'then' after the condition")) return false;
      do {
        if (!conclusion()) return false;
      } while (accept("and"));
      if (accept("with")) {
        const Word* w = peek();
        const auto v = w ? fll_number(w->text) : std::nullopt;
        if (!v || !std::isfinite(*v)) return fail(w ? w->byte : end_byte_, "expected the rule's weight, a number, after 'with'");
        rule_.weight = *v;
        ++at_;
      }
      if (const Word* w = peek()) return fail(w->byte, fmt::format("expected 'and' or 'with' after the conclusion, not '{}'", w->text));
      return true;
    }

   private:
    bool not_read_yet(const Word& name) {
      return fail(name.byte, fmt::format("'{}' is declared after this rule block: fuzzylite parses each rule as it reads the block, and "
                                         "drops one naming a variable it has not read yet (with a line in its log)",
                                         name.text));
    }

    bool fail(std::size_t byte, std::string message) {
      reader_.error(byte, std::move(message));
      return false;
    }
    const Word* peek() const { return at_ < words_.size() ? &words_[at_] : nullptr; }
    bool accept(std::string_view text) {
      if (const Word* w = peek(); w && w->text == text) {
        ++at_;
        return true;
      }
      return false;
    }
    bool keyword(std::string_view text, std::string_view message) {
      if (accept(text)) return true;
      return fail(peek() ? peek()->byte : end_byte_, std::string(message));
    }

    std::size_t node(Condition c) {
      rule_.nodes.push_back(std::move(c));
      return rule_.nodes.size() - 1;
    }

    /// `or` binds less tightly than `and`; both group to the left, as in fuzzylite.
    bool disjunction() {
      if (!conjunction()) return false;
      while (peek() && peek()->text == "or") {
        const Word op = *peek();
        ++at_;
        const std::size_t left = rule_.nodes.size() - 1;
        if (!conjunction()) return false;
        if (block_.disjunction == no_operator) return fail(op.byte, "this rule block has no disjunction for 'or' (disjunction: none)");
        node({Condition::Kind::disjunction, {}, left, rule_.nodes.size() - 1});
      }
      return true;
    }

    bool conjunction() {
      if (!operand()) return false;
      while (peek() && peek()->text == "and") {
        const Word op = *peek();
        ++at_;
        const std::size_t left = rule_.nodes.size() - 1;
        if (!operand()) return false;
        if (block_.conjunction == no_operator) return fail(op.byte, "this rule block has no conjunction for 'and' (conjunction: none)");
        node({Condition::Kind::conjunction, {}, left, rule_.nodes.size() - 1});
      }
      return true;
    }

    bool operand() {
      const Word* w = peek();
      if (!w) return fail(end_byte_, "expected a condition, 'VARIABLE is TERM'");
      if (w->text == "(") {
        const Word open = *w;
        if (++nesting_ > nesting_limit) return fail(open.byte, too_deep_message());
        ++at_;
        if (!disjunction()) return false;
        --nesting_;
        if (!accept(")")) return fail(peek() ? peek()->byte : open.byte, peek() ? "expected 'and', 'or' or ')'" : "this '(' is not closed");
        return true;
      }
      Proposition p;
      const Word name = *w;
      if (++propositions_ > proposition_limit) return fail(name.byte, too_long_message());
      ++at_;
      if (const auto i = system_.input_index(name.text)) {
        if (*i >= scope_.inputs) return not_read_yet(name);
        p.variable = *i;
      } else if (const auto o = system_.output_index(name.text)) {
        if (*o >= scope_.outputs) return not_read_yet(name);
        p.on_output = true;  // a chained system: the activation this output has so far
        p.variable = *o;
      } else {
        return fail(name.byte, fmt::format("unknown variable '{}'{}", name.text, suggestion(name.text, variable_names(system_))));
      }
      if (!keyword("is", fmt::format("expected 'is' after '{}'", name.text))) return false;
      if (!hedges_and_term(p.on_output, p.variable, p.hedges, p.term, true)) return false;
      node({Condition::Kind::proposition, std::move(p), 0, 0});
      return true;
    }

    /// Hedges first (a word that names one of fuzzylite's hedges is one, as in
    /// fuzzylite), then the term or `any`.
    bool hedges_and_term(bool output, std::size_t variable, std::vector<Hedge>& hedges, std::size_t& term, bool allow_any) {
      const std::vector<Term>& terms = output ? system_.outputs[variable].terms : system_.inputs[variable].terms;
      while (const Word* w = peek()) {
        const auto h = find_spec(hedge_specs(), w->text);
        if (!h || hedge_specs()[*h].takes_exponent) break;
        ++at_;
        hedges.push_back({*h});
        if (hedge_specs()[*h].replaces_term) {
          if (!allow_any) return fail(w->byte, "'any' has no place in a conclusion");
          term = no_term;
          return true;
        }
      }
      const Word* w = peek();
      if (!w) return fail(end_byte_, "expected a term");
      const auto t = index_by_name(terms, w->text);
      if (!t && reader_.unreadable(output, variable, w->text)) return false;  // its own error is reported
      if (!t) return fail(w->byte, fmt::format("unknown term '{}'{}", w->text, suggestion(w->text, names_of(terms))));
      term = *t;
      ++at_;
      return true;
    }

    bool conclusion() {
      const Word* w = peek();
      if (!w) return fail(end_byte_, "expected a conclusion, 'OUTPUT is TERM'");
      const Word name = *w;
      ++at_;
      const auto o = system_.output_index(name.text);
      if (!o) return fail(name.byte, system_.input_index(name.text) ? fmt::format("'{}' is an input: a rule concludes outputs", name.text)
                                                            : fmt::format("unknown output variable '{}'", name.text));
      if (*o >= scope_.outputs) return not_read_yet(name);
      if (!keyword("is", fmt::format("expected 'is' after '{}'", name.text))) return false;
      Conclusion c;
      c.output = *o;
      if (!hedges_and_term(true, *o, c.hedges, c.term, false)) return false;
      concluded_at_.push_back(name.byte);
      rule_.conclusions.push_back(std::move(c));
      return true;
    }

    Reader& reader_;
    const System& system_;
    const RuleBlock& block_;
    ReadSoFar scope_;  ///< the variables fuzzylite holds when it reads the block
    std::vector<Word> words_;
    SystemRule& rule_;
    std::size_t at_ = 0;
    std::size_t end_byte_ = 0;
    std::size_t nesting_ = 0;       ///< parentheses open at this point
    std::size_t propositions_ = 0;  ///< read so far in this rule

   public:
    std::vector<std::size_t> concluded_at_;  ///< where each conclusion names its output
  };

  void read_rule(const PendingRule& pending) {
    RuleBlock& block = system_.blocks[pending.block];
    SystemRule rule;
    rule.text = std::string(pending.text.text);
    rule.origin = origin(pending.text.byte);
    RuleParser parser(*this, system_, block, block_scopes_[pending.block], split_words(pending.text.text, pending.text.byte, "()"), rule);
    if (!parser.parse(pending.text.byte + pending.text.text.size())) return;
    for (std::size_t c = 0; c < rule.conclusions.size(); ++c)
      conclusions_.push_back({pending.block, rule.conclusions[c].output, rule.conclusions[c].term, parser.concluded_at_[c]});
    block.rules.push_back(std::move(rule));
  }

  // ---- checks fuzzylite leaves to run time -----------------------------------

  void check_outputs() {
    std::vector<std::pair<const Term*, std::size_t>> linear;
    for (const auto& [output, variable, term, word] : linear_terms_)
      linear.emplace_back(output ? &system_.outputs[variable].terms[term] : &system_.inputs[variable].terms[term], word.byte);
    check_system(system_, conclusions_, linear, Spelling::fll, complain_);
  }

  const Source& source_;
  Diagnostics& diagnostics_;
  System system_;
  Section section_ = Section::none;
  std::map<std::string, std::size_t> variable_names_;  ///< name -> byte of its first declaration
  std::vector<PendingRule> rules_;
  std::vector<PendingFormula> formulas_;
  std::vector<ReadSoFar> block_scopes_;  ///< per block: the variables read before it
  std::vector<Concluded> conclusions_;
  Complain complain_ = [this](std::size_t byte, std::string message) { error(byte, std::move(message)); };
  struct LinearTerm {
    bool output;
    std::size_t variable, term;
    Word word;
  };
  std::vector<LinearTerm> linear_terms_;
  std::set<std::tuple<bool, std::size_t, std::string>> unreadable_terms_;  // (output, variable, name)
};

}  // namespace

std::optional<System> read_fll(const Source& source, Diagnostics& diagnostics) { return Reader(source, diagnostics).read(); }

}  // namespace fuzzy::dsl
