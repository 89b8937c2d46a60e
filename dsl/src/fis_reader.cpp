// MATLAB's FIS, read line by line: [System], [InputN], [OutputN] and [Rules]
// sections of `Key=Value` lines (blanks around '=' allowed, as Octave writes
// them), '%' and '#' comments. Every value keeps its place for the messages;
// the System is built once the whole file is read.

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/engine/fis_names.hpp"
#include "fuzzy/engine/spec_list.hpp"
#include "system_syntax.hpp"

namespace fuzzy::dsl {
namespace {

/// The line up to its comment ('%' or '#' outside quotes).
std::string_view without_comment(std::string_view line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\'') quoted = !quoted;
    if (!quoted && (line[i] == '%' || line[i] == '#')) return line.substr(0, i);
  }
  return line;
}

struct MfLine {
  Word key;  ///< MF<k>
  Word name, type;
  std::vector<Word> parameters;
  std::size_t list_byte = 0;
};

struct Section {
  Word header;
  std::map<std::string, std::pair<Word, Word>, std::less<>> keys;  ///< key -> (key, value as written, quotes included)
  std::vector<MfLine> mfs;
  std::size_t mf_lines = 0;  ///< MF<n> lines seen, read or refused
};

class Reader {
 public:
  Reader(const Source& source, Diagnostics& diagnostics) : source_(source), diagnostics_(diagnostics) {}

  std::optional<System> read() {
    const std::string_view text = source_.text;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      read_line(trimmed(without_comment(text.substr(start, end - start)), start));
      if (end == text.size()) break;
      start = end + 1;
    }
    if (!diagnostics_.has_errors()) build();
    if (diagnostics_.has_errors()) return std::nullopt;
    return std::move(system_);
  }

 private:
  void error(std::size_t byte, std::string message) { diagnostics_.error(position_at(source_.text, byte), std::move(message)); }
  std::string origin(std::size_t byte) const { return fmt::format("{}:{}", source_.name, position_at(source_.text, byte).line); }

  // ---- pass 1: sections, keys and rule lines -------------------------------

  void read_line(Word line) {
    if (line.text.empty()) return;
    if (line.text.front() == '[') return open_section(line);
    if (skipping_) return;  // the lines of a section already refused
    if (current_ == nullptr && !in_rules_) return error(line.byte, "expected a section such as [System] first");
    if (in_rules_) return rules_.push_back(line);
    const std::size_t equals = line.text.find('=');
    if (equals == std::string_view::npos) return error(line.byte, "expected Key=Value");
    const Word key = trimmed(line.text.substr(0, equals), line.byte);
    const Word value = trimmed(line.text.substr(equals + 1), line.byte + equals + 1);
    if (key.text.empty()) return error(line.byte, "expected a key before '='");
    if (value.text.empty()) return error(value.byte, fmt::format("expected a value for {}", key.text));
    if (current_ != &system_section_ && key.text.starts_with("MF") && key.text.size() > 2 &&
        key.text.find_first_not_of("0123456789", 2) == std::string_view::npos)
      return read_mf(key, value);
    if (!current_->keys.emplace(std::string(key.text), std::pair{key, value}).second) return error(key.byte, fmt::format("{} is given twice", key.text));
  }

  void open_section(Word line) {
    current_ = nullptr;
    in_rules_ = false;
    skipping_ = true;  // until the header reads
    const std::size_t errors = diagnostics_.error_count();
    if (line.text.back() != ']') return error(line.byte + line.text.size(), "expected ']' closing the section name");
    const std::string_view name = line.text.substr(1, line.text.size() - 2);
    const auto numbered = [&](std::string_view prefix, std::vector<Section>& list) -> bool {
      if (!name.starts_with(prefix)) return false;
      const std::string_view digits = name.substr(prefix.size());
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) return false;
      if (std::strtoul(std::string(digits).c_str(), nullptr, 10) != list.size() + 1) {
        error(line.byte + 1 + prefix.size(), fmt::format("expected [{}{}] here: the sections are numbered in order", prefix, list.size() + 1));
        return true;
      }
      current_ = &list.emplace_back(Section{line, {}, {}, 0});
      return true;
    };
    if (name == "System") {
      if (seen_system_) return error(line.byte, "[System] is given twice");
      seen_system_ = true;
      system_section_.header = line;
      current_ = &system_section_;
    } else if (name == "Rules") {
      if (seen_rules_) return error(line.byte, "[Rules] is given twice");
      seen_rules_ = in_rules_ = true;
    } else if (!numbered("Input", inputs_) && !numbered("Output", outputs_)) {
      error(line.byte, fmt::format("unknown section [{}]; expected [System], [Input<n>], [Output<n>] or [Rules]", name));
    }
    skipping_ = diagnostics_.error_count() > errors;
  }

  /// MF<k>='name':'type',[p1 p2 ...]
  void read_mf(Word key, Word value) {
    MfLine mf{key, {}, {}, {}, 0};
    std::size_t at = 0;
    const std::string_view v = value.text;
    const auto blanks = [&] {
      while (at < v.size() && is_space(v[at])) ++at;
    };
    const auto quoted = [&](Word& out, std::string_view what) {
      blanks();
      if (at >= v.size() || v[at] != '\'') return error(value.byte + at, fmt::format("expected the {} in quotes", what)), false;
      const std::size_t close = v.find('\'', at + 1);
      if (close == std::string_view::npos) return error(value.byte + at, "this quote is not closed"), false;
      out = {v.substr(at + 1, close - at - 1), value.byte + at + 1};
      at = close + 1;
      return true;
    };
    const auto mark = [&](char c) {
      blanks();
      if (at >= v.size() || v[at] != c) return error(value.byte + std::min(at, v.size()), fmt::format("expected '{}'", c)), false;
      ++at;
      return true;
    };
    const std::size_t expected = ++current_->mf_lines;
    if (std::strtoul(std::string(key.text.substr(2)).c_str(), nullptr, 10) != expected)
      return error(key.byte, fmt::format("expected MF{} here: the terms are numbered in order", expected));
    if (!quoted(mf.name, "term's name") || !mark(':') || !quoted(mf.type, "membership function's type") || !mark(',')) return;
    blanks();
    mf.list_byte = value.byte + at;
    if (!numbers_in_brackets({v.substr(at), value.byte + at}, mf.parameters)) return;
    current_->mfs.push_back(std::move(mf));
  }

  /// `[a b c]` (blanks or commas between): the words, not yet numbers.
  bool numbers_in_brackets(Word text, std::vector<Word>& out) {
    if (text.text.empty() || text.text.front() != '[') return error(text.byte, "expected '[' before the numbers"), false;
    const std::size_t close = text.text.find(']');
    if (close == std::string_view::npos) return error(text.byte, "this '[' is not closed"), false;
    if (!trimmed(text.text.substr(close + 1), 0).text.empty()) return error(text.byte + close + 1, "expected nothing after ']'"), false;
    std::string_view inside = text.text.substr(1, close - 1);
    std::size_t at = 0;
    while (at < inside.size()) {
      while (at < inside.size() && (is_space(inside[at]) || inside[at] == ',')) ++at;
      const std::size_t begin = at;
      while (at < inside.size() && !is_space(inside[at]) && inside[at] != ',') ++at;
      if (at > begin) out.push_back({inside.substr(begin, at - begin), text.byte + 1 + begin});
    }
    return true;
  }

  // ---- values --------------------------------------------------------------

  std::optional<double> number(Word w, std::string_view what) {
    std::string lower(w.text);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto x = fll_number(lower);  // MATLAB writes Inf and NaN
    if (!x) return error(w.byte, fmt::format("expected {} as a number, got '{}'", what, w.text)), std::nullopt;
    if (!std::isfinite(*x)) return error(w.byte, fmt::format("{} must be finite, got {}", what, w.text)), std::nullopt;
    return x;
  }

  std::optional<std::size_t> count(Word w, std::string_view key) {
    const auto x = number(w, key);
    if (!x) return std::nullopt;
    if (*x < 0 || *x != std::floor(*x) || *x > 1e6) return error(w.byte, fmt::format("{} must be a whole number, got {}", key, w.text)), std::nullopt;
    return static_cast<std::size_t>(*x);
  }

  std::optional<Word> required(const Section& section, std::string_view key) {
    const auto it = section.keys.find(key);
    if (it == section.keys.end()) return error(section.header.byte, fmt::format("{} has no {}=", section.header.text, key)), std::nullopt;
    return it->second.second;
  }

  std::optional<Word> string_value(Word w, std::string_view key) {
    if (w.text.size() < 2 || w.text.front() != '\'' || w.text.back() != '\'')
      return error(w.byte, fmt::format("expected {} in quotes, got {}", key, w.text)), std::nullopt;
    return Word{w.text.substr(1, w.text.size() - 2), w.byte + 1};
  }

  std::optional<std::string_view> string_key(const Section& section, std::string_view key) {
    const auto w = required(section, key);
    if (!w) return std::nullopt;
    const auto s = string_value(*w, key);
    if (!s) return std::nullopt;
    return s->text;
  }

  /// Refuses the keys a section does not take (fuzzylite's FIS dialect adds some).
  void only_keys(const Section& section, std::initializer_list<std::string_view> allowed) {
    for (const auto& [key, written] : section.keys) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(written.first.byte, fmt::format("unknown key {} in {}; MATLAB's are {}", key, section.header.text, list));
    }
  }

  std::optional<std::size_t> norm(const Section& section, std::string_view key, std::span<const FisNorm> names, std::span<const NormSpec> specs) {
    const auto w = required(section, key);
    if (!w) return std::nullopt;
    const auto s = string_value(*w, key);
    if (!s) return std::nullopt;
    for (const FisNorm& n : names)
      if (n.fis == s->text) return *find_spec(specs, n.norm);
    std::string list;
    for (const FisNorm& n : names) list += (list.empty() ? "" : ", ") + std::string(n.fis);
    error(s->byte, fmt::format("unknown {} '{}' (fuzzc runs no user functions); expected {}", key, s->text, list));
    return std::nullopt;
  }

  // ---- pass 2: the System --------------------------------------------------

  void build() {
    if (!seen_system_) return error(0, "this file has no [System] section");
    const Section& s = system_section_;
    only_keys(s, {"Name", "Type", "Version", "NumInputs", "NumOutputs", "NumRules", "AndMethod", "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod"});
    system_.source = source_.name;
    system_.semantics = Semantics::matlab;
    system_.tolerance = Tolerance{0.0};
    if (const auto name = string_key(s, "Name")) system_.name = std::string(*name);
    const auto type = required(s, "Type");
    if (!type) return;
    const auto type_name = string_value(*type, "Type");
    if (!type_name) return;
    mamdani_ = type_name->text == "mamdani";
    if (!mamdani_ && type_name->text != "sugeno") return error(type_name->byte, fmt::format("unknown Type '{}'; expected mamdani or sugeno", type_name->text));

    const auto declared = [&](std::string_view key, std::size_t actual, std::string_view what) {
      const auto w = required(s, key);
      if (!w) return false;
      const auto n = count(*w, key);
      if (!n) return false;
      if (*n != actual) return error(w->byte, fmt::format("{}={} but the file has {} {}", key, *n, actual, what)), false;
      return true;
    };
    if (!declared("NumInputs", inputs_.size(), "[Input<n>] sections") || !declared("NumOutputs", outputs_.size(), "[Output<n>] sections") ||
        !declared("NumRules", rules_.size(), "rules"))
      return;
    if (inputs_.empty()) return error(s.header.byte, "a FIS needs at least one input");
    if (outputs_.empty()) return error(s.header.byte, "a FIS needs at least one output");

    RuleBlock block;
    block.origin = origin(s.header.byte);
    const auto conjunction = norm(s, "AndMethod", fis_tnorms(), tnorm_specs());
    const auto disjunction = norm(s, "OrMethod", fis_snorms(), snorm_specs());
    if (!conjunction || !disjunction) return;
    block.conjunction = *conjunction;
    block.disjunction = *disjunction;
    // A Sugeno system keeps them too, though evalfis ignores them there (Octave merges equal consequents with AggMethod).
    std::size_t aggregation = no_operator;
    if (mamdani_ || s.keys.contains("ImpMethod")) {
      const auto implication = norm(s, "ImpMethod", fis_tnorms(), tnorm_specs());
      if (!implication) return;
      block.implication = *implication;
    }
    if (mamdani_ || s.keys.contains("AggMethod")) {
      const auto aggregate = norm(s, "AggMethod", fis_snorms(), snorm_specs());
      if (!aggregate) return;
      aggregation = *aggregate;
    }
    const auto defuzzifier = defuzzify_method(s);
    if (!defuzzifier) return;

    for (const Section& in : inputs_) read_input(in);
    for (const Section& out : outputs_) read_output(out, aggregation, *defuzzifier);
    if (diagnostics_.has_errors()) return;
    for (const Word& rule : rules_) read_rule(rule, block);
    system_.blocks.push_back(std::move(block));
  }

  std::optional<Defuzzifier> defuzzify_method(const Section& s) {
    const auto w = required(s, "DefuzzMethod");
    if (!w) return std::nullopt;
    const auto name = string_value(*w, "DefuzzMethod");
    if (!name) return std::nullopt;
    const auto specs = fis_defuzzifier_specs();
    std::string list;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if ((specs[i].defuzzify != nullptr) != mamdani_) continue;
      if (specs[i].keyword == name->text) return Defuzzifier{Defuzzifier::Family::fis, i, fis_sample_points, WeightedType::automatic};
      list += (list.empty() ? "" : ", ") + std::string(specs[i].keyword);
    }
    error(name->byte, fmt::format("unknown DefuzzMethod '{}' for a {} system; expected {}", name->text, mamdani_ ? "mamdani" : "sugeno", list));
    return std::nullopt;
  }

  std::optional<std::pair<double, double>> range(const Section& section) {
    const auto w = required(section, "Range");
    if (!w) return std::nullopt;
    std::vector<Word> bounds;
    if (!numbers_in_brackets(*w, bounds)) return std::nullopt;
    if (bounds.size() != 2) return error(w->byte, fmt::format("Range takes two numbers, [low high]; got {}", bounds.size())), std::nullopt;
    const auto low = number(bounds[0], "the range's low end"), high = number(bounds[1], "the range's high end");
    if (!low || !high) return std::nullopt;
    if (!(*low < *high)) return error(w->byte, fmt::format("Range must have low < high, got [{} {}]", bounds[0].text, bounds[1].text)), std::nullopt;
    return std::pair{*low, *high};
  }

  /// A variable's Name=, refused when another input or output took it first:
  /// MATLAB's rules name variables by their place, but the .fuzzy file, a CSV
  /// header and every writer name them by Name.
  std::optional<std::string_view> name_key(const Section& section) {
    const auto w = required(section, "Name");
    if (!w) return std::nullopt;
    const auto name = string_value(*w, "Name");
    if (!name) return std::nullopt;
    const auto [first, inserted] = variable_names_.try_emplace(std::string(name->text), name->byte);
    if (!inserted) {
      error(name->byte, fmt::format("a variable named '{}' is already declared", name->text));
      diagnostics_.note(position_at(source_.text, first->second), "first declared here");
      return std::nullopt;
    }
    return name->text;
  }

  bool common(const Section& section, std::string& name, std::string& where, std::pair<double, double>& bounds) {
    only_keys(section, {"Name", "Range", "NumMFs", "MF<n>"});
    const auto n = name_key(section);
    const auto r = range(section);
    const auto mfs = required(section, "NumMFs");
    if (!n || !r || !mfs) return false;
    const auto k = count(*mfs, "NumMFs");
    if (!k) return false;
    if (*k != section.mfs.size()) return error(mfs->byte, fmt::format("NumMFs={} but {} has {} MF lines", *k, section.header.text, section.mfs.size())), false;
    name = std::string(*n);
    where = origin(section.header.byte);
    bounds = *r;
    return true;
  }

  void read_input(const Section& section) {
    SystemInput in;
    std::pair<double, double> bounds;
    if (!common(section, in.name, in.origin, bounds)) return;
    in.low = bounds.first;
    in.high = bounds.second;
    for (const MfLine& mf : section.mfs)
      if (auto t = term(mf, false)) in.terms.push_back(std::move(*t));
    system_.inputs.push_back(std::move(in));
  }

  void read_output(const Section& section, std::size_t aggregation, const Defuzzifier& defuzzifier) {
    SystemOutput out;
    std::pair<double, double> bounds;
    if (!common(section, out.name, out.origin, bounds)) return;
    out.low = bounds.first;
    out.high = bounds.second;
    out.aggregation = aggregation;
    out.defuzzifier = defuzzifier;
    out.default_value = (out.low + out.high) / 2;  // evalfis when no rule fires
    for (const MfLine& mf : section.mfs)
      if (auto t = term(mf, true)) out.terms.push_back(std::move(*t));
    system_.outputs.push_back(std::move(out));
  }

  std::optional<Term> term(const MfLine& mf, bool output) {
    const auto names = fis_terms();
    const auto entry = std::find_if(names.begin(), names.end(), [&](const FisTerm& f) { return f.fis == mf.type.text; });
    if (entry == names.end()) {
      std::string list;
      for (const FisTerm& f : names) list += (list.empty() ? "" : ", ") + std::string(f.fis);
      return error(mf.type.byte, fmt::format("unknown membership function '{}' (fuzzc runs no user functions); expected {}", mf.type.text, list)),
             std::nullopt;
    }
    const bool consequent_value = entry->fis == "constant" || entry->fis == "linear";
    if (consequent_value && !(output && !mamdani_))
      return error(mf.type.byte, fmt::format("'{}' is a Sugeno output's; {} takes membership functions", entry->fis, output ? "a mamdani output" : "an input")),
             std::nullopt;
    if (!consequent_value && output && !mamdani_)
      return error(mf.type.byte, fmt::format("a sugeno output takes 'constant' or 'linear', not '{}'", entry->fis)), std::nullopt;
    const std::size_t expected = entry->count != 0 ? entry->count : system_.inputs.size() + 1;
    if (mf.parameters.size() != expected)
      return error(mf.list_byte, fmt::format("'{}' takes {} parameters ({}), got {}", entry->fis, expected,
                                             entry->count != 0 ? std::string(entry->parameters) : fmt::format("one per input, then a constant"),
                                             mf.parameters.size())),
             std::nullopt;
    std::vector<double> p;
    for (const Word& w : mf.parameters) {
      const auto x = number(w, "a parameter");
      if (!x) return std::nullopt;
      p.push_back(*x);
    }
    if (const std::string problem = fis_parameter_problem(*entry, p); !problem.empty())
      return error(mf.list_byte, fmt::format("'{}' {}", entry->fis, problem)), std::nullopt;
    Term t;
    t.name = std::string(mf.name.text);
    const Position at = position_at(source_.text, mf.name.byte);
    t.origin = fmt::format("{}:{}:{}", source_.name, at.line, at.column);
    t.spec = *find_spec(term_specs(), entry->term);
    if (entry->count == 0) {
      t.parameters = p;
    } else {
      for (std::size_t k = 0; k < p.size(); ++k) t.parameters.push_back(p[entry->order[k]]);
    }
    return t;
  }

  // ---- rules ---------------------------------------------------------------

  /// `a1 ... an, c1 ... cm (weight) : connection`. A code k names term |k|
  /// (0: none), negative is NOT; Octave's fraction .f is the hedge μ^(10·f).
  void read_rule(Word line, RuleBlock& block) {
    const std::string_view t = line.text;
    const std::size_t comma = t.find(','), open = t.find('('), close = t.find(')'), colon = t.find(':');
    if (comma == std::string_view::npos || open == std::string_view::npos || close == std::string_view::npos || colon == std::string_view::npos ||
        !(comma < open && open < close && close < colon))
      return error(line.byte, "expected a rule as 'antecedents, consequents (weight) : connection', e.g. '1 2, 1 (1) : 1'");
    const auto antecedents = split_words(t.substr(0, comma), line.byte);
    const auto consequents = split_words(t.substr(comma + 1, open - comma - 1), line.byte + comma + 1);
    const Word weight_word = trimmed(t.substr(open + 1, close - open - 1), line.byte + open + 1);
    const auto connection_words = split_words(t.substr(colon + 1), line.byte + colon + 1);
    if (!trimmed(t.substr(close + 1, colon - close - 1), 0).text.empty()) return error(line.byte + close + 1, "expected ':' after the weight");
    if (antecedents.size() != system_.inputs.size())
      return error(line.byte, fmt::format("a rule has one code per input: expected {}, got {}", system_.inputs.size(), antecedents.size()));
    if (consequents.size() != system_.outputs.size())
      return error(line.byte + comma + 1, fmt::format("a rule has one code per output: expected {}, got {}", system_.outputs.size(), consequents.size()));
    if (connection_words.size() != 1 || (connection_words[0].text != "1" && connection_words[0].text != "2"))
      return error(line.byte + colon + 1, "expected the connection after ':', 1 (and) or 2 (or)");
    const bool is_and = connection_words[0].text == "1";

    SystemRule rule;
    rule.origin = origin(line.byte);
    rule.text = std::string(line.text);
    const auto w = number(weight_word, "the rule's weight");
    if (!w) return;
    if (*w < 0 || *w > 1) return error(weight_word.byte, fmt::format("a rule's weight is between 0 and 1, got {}", weight_word.text));
    rule.weight = *w;

    std::size_t propositions = 0;
    for (std::size_t i = 0; i < antecedents.size(); ++i) {
      const auto code = rule_code(antecedents[i], system_.inputs[i].terms.size(), fmt::format("input '{}'", system_.inputs[i].name));
      if (!code) return;
      if (code->term == 0) continue;
      if (++propositions > proposition_limit) return error(antecedents[i].byte, too_long_message());
      Proposition p{false, i, code->term - 1, {}};
      add_hedges(p.hedges, *code, code->exponent);
      add_operand(rule, Condition{Condition::Kind::proposition, std::move(p), 0, 0}, is_and);
    }
    if (rule.nodes.empty()) {
      // Every input "don't care": evalfis's AND of ones fires fully, its OR of zeros never.
      Proposition p{false, 0, no_term, {}};
      if (!is_and) p.hedges.push_back({*find_spec(hedge_specs(), "not")});
      p.hedges.push_back({*find_spec(hedge_specs(), "any")});
      rule.nodes.push_back({Condition::Kind::proposition, std::move(p), 0, 0});
    }
    for (std::size_t o = 0; o < consequents.size(); ++o) {
      const auto code = rule_code(consequents[o], system_.outputs[o].terms.size(), fmt::format("output '{}'", system_.outputs[o].name));
      if (!code) return;
      if (code->term == 0) continue;
      Conclusion c{o, code->term - 1, {}};
      if (mamdani_ && (code->negated || code->exponent != 0))
        return error(consequents[o].byte, "a mamdani consequent with NOT or a hedge changes the output set itself; fuzzc cannot express that yet");
      // Octave: the firing degree d becomes d^(1/h), then 1 - it under NOT.
      add_hedges(c.hedges, *code, code->exponent == 0 ? 0 : 1 / code->exponent);
      rule.conclusions.push_back(std::move(c));
    }
    block.rules.push_back(std::move(rule));
  }

  struct Code {
    std::size_t term;  ///< 1-based, 0: not tested / not concluded
    bool negated;
    double exponent;   ///< Octave's hedge, 0: none
  };

  std::optional<Code> rule_code(Word w, std::size_t terms, const std::string& variable) {
    const auto x = number(w, "a rule code");
    if (!x) return std::nullopt;
    const double magnitude = std::abs(*x);
    const double whole = std::trunc(magnitude);
    if (whole > static_cast<double>(terms))
      return error(w.byte, fmt::format("{} has {} terms; code {} names a term it does not have", variable, terms, w.text)), std::nullopt;
    // Octave's get_mf_index_and_hedge: round(100 · fraction) / 10.
    const double exponent = whole == 0 ? 0 : std::round(100 * (magnitude - whole)) / 10;
    return Code{static_cast<std::size_t>(whole), *x < 0, exponent};
  }

  static void add_hedges(std::vector<Hedge>& hedges, const Code& code, double exponent) {
    if (code.negated) hedges.push_back({*find_spec(hedge_specs(), "not")});
    if (exponent != 0) hedges.push_back({*find_spec(hedge_specs(), "power"), exponent});
  }

  /// evalfis folds a rule's antecedents from the first input to the last.
  static void add_operand(SystemRule& rule, Condition operand, bool is_and) {
    rule.nodes.push_back(std::move(operand));
    if (rule.nodes.size() == 1) return;
    const std::size_t last = rule.nodes.size() - 1;  // the root so far is just before it
    rule.nodes.push_back({is_and ? Condition::Kind::conjunction : Condition::Kind::disjunction, {}, last - 1, last});
  }

  const Source& source_;
  Diagnostics& diagnostics_;
  System system_;
  Section system_section_;
  std::vector<Section> inputs_, outputs_;
  Section* current_ = nullptr;
  bool seen_system_ = false, seen_rules_ = false, in_rules_ = false, skipping_ = false, mamdani_ = true;
  std::vector<Word> rules_;
  std::map<std::string, std::size_t, std::less<>> variable_names_;  ///< name -> byte of its first Name=
};

}  // namespace

std::optional<System> read_fis(const Source& source, Diagnostics& diagnostics) { return Reader(source, diagnostics).read(); }

}  // namespace fuzzy::dsl
