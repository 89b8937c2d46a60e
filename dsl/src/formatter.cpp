// fuzzc fmt: the syntax tree back to text in one layout (see formatter.hpp).
// Code lines are laid out first, each remembering the source lines its tokens
// came from; comments are then merged in by byte offset, and blank lines are
// kept where the source had one between two elements.

#include "fuzzy/dsl/formatter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <variant>

namespace fuzzy::dsl {

namespace {

enum class Kind { code, opens, closes, comment };

struct Line {
  Kind kind = Kind::code;
  std::size_t depth = 0;
  std::string text;  ///< without the indent
  std::size_t first_byte = 0;
  std::size_t first_line = 0;
  std::size_t last_line = 0;
  std::string trailing;  ///< trailing comment, "" if none
};

/// The source lines and first byte a line's tokens come from.
class Extent {
 public:
  explicit Extent(const Position& first) : first_(first), last_line_(first.line) {}
  Extent& cover(const Position& p) { return cover_line(p.line); }
  Extent& cover_line(std::size_t line) {
    last_line_ = std::max(last_line_, line);
    return *this;
  }
  [[nodiscard]] Line line(Kind kind, std::size_t depth, std::string text) const {
    return {kind, depth, std::move(text), first_.byte, first_.line, last_line_, {}};
  }

 private:
  Position first_;
  std::size_t last_line_;
};

/// A line of an input or output block: a term `name = rest`, or an output's
/// own operator (`aligned` false: its keyword sets no column for the `=`).
struct Term {
  std::string name;
  std::string rest;
  Position at;
  std::size_t last_line;
  bool aligned = true;
};

std::string unit_suffix(const std::optional<std::string>& unit) { return unit ? fmt::format(" [{}]", *unit) : ""; }

std::string words(const std::vector<ast::Name>& list) {
  std::string out;
  for (const auto& w : list) out += " " + w.text;
  return out;
}

/// A map's row or column label: `term`, or `(hedge ... term)`.
std::string axis_label(const std::vector<ast::Name>& hedges, const ast::Name& term) {
  return hedges.empty() ? term.text : fmt::format("({} {})", words(hedges).substr(1), term.text);
}

std::string clause(const ast::Clause& c) {
  return fmt::format("{} is{} {}{}", c.variable.text, words(c.hedges), c.term.text, c.power ? "^" + c.power->text : "");
}

std::string clauses(const std::vector<ast::Clause>& list) {
  std::string out;
  for (const auto& c : list) out += (out.empty() ? "" : " and ") + clause(c);
  return out;
}

/// A postfix condition in infix, with the parentheses its tree needs: `and`
/// binds more tightly than `or`, and both group to the left.
std::string condition(const ast::Condition& nodes) {
  using K = ast::ConditionNode::Kind;
  struct Piece {
    std::string text;
    K kind;
  };
  std::vector<Piece> stack;
  for (const auto& node : nodes) {
    if (node.kind == K::clause) {
      stack.push_back({clause(node.clause), K::clause});
      continue;
    }
    if (node.kind == K::group) {  // the file's own parentheses stay
      stack.back() = {"(" + stack.back().text + ")", K::clause};
      continue;
    }
    Piece right = std::move(stack.back());
    stack.pop_back();
    Piece left = std::move(stack.back());
    stack.pop_back();
    const bool is_and = node.kind == K::conjunction;
    if (is_and && left.kind == K::disjunction) left.text = "(" + left.text + ")";
    if (right.kind == K::disjunction || (is_and && right.kind == K::conjunction)) right.text = "(" + right.text + ")";
    stack.push_back({left.text + (is_and ? " and " : " or ") + right.text, node.kind});
  }
  return stack.empty() ? std::string() : stack.back().text;
}

void cover_clauses(Extent& extent, const std::vector<ast::Clause>& list) {
  for (const auto& c : list) extent.cover(c.term.position);
}

void cover_condition(Extent& extent, const ast::Condition& nodes) {
  for (const auto& n : nodes)
    if (n.kind == ast::ConditionNode::Kind::clause) extent.cover(n.clause.term.position);
}

/// `shape(a, b) [height h]` or `function(formula)`, and the last line it covers.
std::pair<std::string, std::size_t> term_shape(const ast::InputTerm& t) {
  if (t.formula) {
    std::string formula = t.formula->text;
    formula.erase(formula.find_last_not_of(" \t") + 1);
    formula.erase(0, formula.find_first_not_of(" \t"));
    return {"function(" + formula + ")", t.formula->position.line};
  }
  std::string call = t.shape.text + "(";
  std::size_t last_line = t.shape.position.line;
  for (const auto& b : t.breakpoints) {
    call += fmt::format("{}{}", &b == t.breakpoints.data() ? "" : ", ", b.text);
    last_line = b.position.line;
  }
  call += ")";
  if (t.height) {
    call += " height " + t.height->text;
    last_line = t.height->position.line;
  }
  return {call, last_line};
}

std::string operator_text(const ast::OperatorDecl& d) { return d.keyword.text + " " + d.value.text + words(d.arguments); }

class Layout {
 public:
  explicit Layout(const ast::File& file) : file_(file) {}

  std::vector<Line> lines() {
    Extent system(file_.system.position);
    out_.push_back(system.line(Kind::code, 0, "system " + file_.system.text));
    if (file_.semantics) out_.push_back(Extent(file_.semantics->position).line(Kind::code, 0, "semantics " + file_.semantics->text));
    for (const auto& d : file_.declarations) {
      if (block_ != nullptr && block_of(d) == 0) close_block();
      std::visit([this](const auto& decl) { add(decl); }, d);
    }
    if (block_ != nullptr) close_block();
    return std::move(out_);
  }

 private:
  static std::size_t block_of(const ast::Declaration& d) {
    if (const auto* op = std::get_if<ast::OperatorDecl>(&d)) return op->block;
    if (const auto* rule = std::get_if<ast::RuleDecl>(&d)) return rule->block;
    if (const auto* map = std::get_if<ast::MapDecl>(&d)) return map->block;
    return 0;
  }

  /// The indent of a declaration: one more inside a block.
  [[nodiscard]] std::size_t depth() const { return block_ != nullptr ? 1 : 0; }

  void close_block() {
    out_.push_back(Extent(block_->close).line(Kind::closes, 0, "}"));
    block_ = nullptr;
  }

  void add(const ast::BlockDecl& d) {
    if (block_ != nullptr) close_block();
    out_.push_back(Extent(d.name.position).cover(d.open).line(Kind::opens, 0, "block " + d.name.text + words(d.flags) + " {"));
    block_ = &d;
  }

  void add(const ast::InputDecl& d) {
    std::string header = "input " + d.name.text + unit_suffix(d.unit);
    if (d.range_low && d.range_high) header += fmt::format(" range {} .. {}", d.range_low->text, d.range_high->text);
    header += words(d.flags);
    std::vector<Term> terms;
    for (const auto& t : d.terms) {
      const auto [shape, last_line] = term_shape(t);
      terms.push_back({t.name.text, "= " + shape, t.name.position, last_line});
    }
    block(header, d.name.position, d.open, d.close, terms);
  }

  void add(const ast::OutputDecl& d) {
    std::vector<Term> terms;
    for (const auto& t : d.terms) {
      if (t.set) {
        const auto [shape, last_line] = term_shape(*t.set);
        terms.push_back({t.name.text, "= " + shape, t.name.position, last_line});
      } else {
        terms.push_back({t.name.text, "= " + t.value.text, t.name.position, t.value.position.line});
      }
    }
    // The default and the output's own operators can stand anywhere among the terms; each keeps its place.
    const auto insert = [&](Term line) {
      const auto after = std::find_if(terms.begin(), terms.end(), [&](const Term& t) { return t.at.byte > line.at.byte; });
      terms.insert(after, std::move(line));
    };
    if (d.default_value) insert({"default", "= " + d.default_value->text, d.default_value->position, d.default_value->position.line});
    for (const auto& op : d.settings) {
      std::size_t last_line = op.value.position.line;
      if (!op.arguments.empty()) last_line = op.arguments.back().position.line;
      insert({op.keyword.text, op.value.text + words(op.arguments), op.keyword.position, last_line, false});
    }
    std::string header = "output " + d.name.text + unit_suffix(d.unit);
    if (d.range_low && d.range_high) header += fmt::format(" range {} .. {}", d.range_low->text, d.range_high->text);
    block(header + words(d.flags), d.name.position, d.open, d.close, terms);
  }

  void add(const ast::OperatorDecl& d) {
    Extent extent(d.keyword.position);
    extent.cover(d.value.position);
    for (const auto& a : d.arguments) extent.cover(a.position);
    out_.push_back(extent.line(Kind::code, depth(), operator_text(d)));
  }

  void add(const ast::RuleDecl& d) {
    Extent extent(d.position);
    cover_condition(extent, d.conditions);
    cover_clauses(extent, d.conclusions);
    std::string text = fmt::format("if {} then {}", condition(d.conditions), clauses(d.conclusions));
    if (d.weight) {
      extent.cover(d.weight->position);
      text += " with " + d.weight->text;
    }
    out_.push_back(extent.line(Kind::code, depth(), std::move(text)));
  }

  void add(const ast::MapDecl& d) {
    const std::size_t base = depth();
    Extent header(d.position);
    std::string text = "map";
    for (const auto& o : d.outputs) text += fmt::format("{} {}", &o == d.outputs.data() ? "" : ",", o.text);
    if (!d.when.empty()) text += " when " + condition(d.when);
    cover_condition(header, d.when);
    out_.push_back(header.cover(d.open).line(Kind::opens, base, text + " {"));

    std::string corner;
    for (const auto& v : d.row_variables) corner += fmt::format("{}{}", corner.empty() ? "" : ", ", v.text);
    corner += " \\ " + d.column_variable.text;
    std::size_t label_width = corner.size();
    for (const auto& r : d.rows) label_width = std::max(label_width, axis_label(r.hedges, r.label).size());
    const std::size_t cell_width = widest_word(d);

    const auto grid_line = [&](const std::string& label, const std::vector<std::string>& words) {
      std::string line = fmt::format("{:<{}} :", label, label_width);
      for (const auto& w : words) line += fmt::format("  {:<{}}", w, cell_width);
      line.erase(line.find_last_not_of(' ') + 1);
      return line;
    };
    Extent columns(d.row_variables.front().position);
    std::vector<std::string> headers;
    for (std::size_t c = 0; c < d.columns.size(); ++c) {
      columns.cover(d.columns[c].position);
      headers.push_back(axis_label(d.column_hedges[c], d.columns[c]));
    }
    out_.push_back(columns.cover(d.column_variable.position).line(Kind::code, base + 1, grid_line(corner, headers)));
    for (const auto& r : d.rows) {
      Extent row(r.label.position);
      std::vector<std::string> cells;
      for (const auto& c : r.cells) row.cover(c.position), cells.push_back(c.text);
      out_.push_back(row.line(Kind::code, base + 1, grid_line(axis_label(r.hedges, r.label), cells)));
    }
    out_.push_back(Extent(d.close).line(Kind::closes, base, "}"));
  }

  /// The width of a grid's cells: its widest column label or cell, or term of
  /// the map's outputs, so writing another term in a cell keeps the columns.
  [[nodiscard]] std::size_t widest_word(const ast::MapDecl& d) const {
    std::size_t width = 0;
    for (std::size_t c = 0; c < d.columns.size(); ++c) width = std::max(width, axis_label(d.column_hedges[c], d.columns[c]).size());
    for (const auto& r : d.rows)
      for (const auto& c : r.cells) width = std::max(width, c.text.size());
    for (const auto& decl : file_.declarations) {
      const auto* output = std::get_if<ast::OutputDecl>(&decl);
      if (output == nullptr) continue;
      const bool in_map = std::any_of(d.outputs.begin(), d.outputs.end(), [&](const ast::Name& o) { return o.text == output->name.text; });
      for (const auto& t : output->terms)
        if (in_map) width = std::max(width, t.name.text.size());
    }
    return width;
  }

  /// An input or output block: on one line if it was written on one, else one
  /// line per source line of terms.
  void block(const std::string& header, const Position& start, const Position& open, const Position& close, const std::vector<Term>& terms) {
    if (open.line == close.line) {
      std::string text = header + " {";
      for (const auto& t : terms) text += fmt::format("{}{} {}", &t == terms.data() ? " " : "  ", t.name, t.rest);
      out_.push_back(Extent(start).cover(close).line(Kind::code, 0, text + (terms.empty() ? "}" : " }")));
      return;
    }
    out_.push_back(Extent(start).cover(open).line(Kind::opens, 0, header + " {"));
    const bool one_per_line = std::adjacent_find(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
                                return a.at.line == b.at.line;
                              }) == terms.end();
    std::size_t name_width = 0;
    if (one_per_line)
      for (const auto& t : terms)
        if (t.aligned) name_width = std::max(name_width, t.name.size());
    for (auto t = terms.begin(); t != terms.end();) {
      Extent extent(t->at);
      std::string text;
      const std::size_t line = t->at.line;
      for (; t != terms.end() && t->at.line == line; ++t) {
        text += fmt::format("{}{:<{}} {}", text.empty() ? "" : "  ", t->name, t->aligned ? name_width : 0, t->rest);
        extent.cover_line(t->last_line);
      }
      out_.push_back(extent.line(Kind::code, 1, std::move(text)));
    }
    out_.push_back(Extent(close).line(Kind::closes, 0, "}"));
  }

  const ast::File& file_;
  std::vector<Line> out_;
  const ast::BlockDecl* block_ = nullptr;  ///< the block whose members are being laid out
};

/// Whether only blanks (or the byte-order mark) come before `at` on its line.
bool on_own_line(const std::string& text, const Position& at) {
  std::string_view before(text.data() + at.byte - (at.column - 1), at.column - 1);
  if (at.line == 1 && before.starts_with("\xEF\xBB\xBF")) before.remove_prefix(3);
  return before.find_first_not_of(" \t") == std::string_view::npos;
}

/// Puts each comment before the line that follows it, or at the end of the
/// line it trails. A line that gathers several source lines (a rule, a grid
/// header written over lines) keeps the first trailing comment; the others
/// follow it on lines of their own, so every comment stays one comment.
std::vector<Line> with_comments(std::vector<Line> code, const std::vector<ast::Comment>& comments, const std::string& text) {
  std::vector<Line> out;
  Line* last_code = nullptr;
  auto comment = comments.begin();
  const auto take_comments_before = [&](std::size_t byte, std::size_t depth) {
    for (; comment != comments.end() && comment->position.byte < byte; ++comment) {
      if (last_code != nullptr && last_code->trailing.empty() && !on_own_line(text, comment->position)) {
        last_code->trailing = comment->text;
        last_code->last_line = std::max(last_code->last_line, comment->position.line);
      } else {
        out.push_back({Kind::comment, depth, comment->text, comment->position.byte, comment->position.line, comment->position.line, {}});
      }
    }
  };
  out.reserve(code.size() + comments.size());  // keeps last_code valid
  for (auto& line : code) {
    take_comments_before(line.first_byte, line.kind == Kind::closes ? line.depth + 1 : line.depth);
    out.push_back(std::move(line));
    last_code = &out.back();
  }
  take_comments_before(text.size() + 1, 0);
  return out;
}

std::vector<bool> blank_source_lines(const std::string& text) {
  std::vector<bool> blank{false};  // line 0 does not exist
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    blank.push_back(text.find_first_not_of(" \t\r", start) >= end);
    start = end + 1;
  }
  return blank;
}

}  // namespace

std::string formatted(const ast::File& file, const Source& source) {
  const std::vector<Line> lines = with_comments(Layout(file).lines(), file.comments, source.text);
  const std::vector<bool> blank = blank_source_lines(source.text);
  const auto blank_between = [&](const Line& before, const Line& after) {
    if (before.kind == Kind::opens || after.kind == Kind::closes) return false;
    for (std::size_t l = before.last_line + 1; l < after.first_line && l < blank.size(); ++l)
      if (blank[l]) return true;
    return false;
  };

  std::vector<bool> blank_before(lines.size(), false);
  for (std::size_t i = 1; i < lines.size(); ++i) blank_before[i] = blank_between(lines[i - 1], lines[i]);

  std::string out;
  for (std::size_t i = 0; i < lines.size();) {
    // A run of adjacent lines with trailing comments aligns them.
    std::size_t end = i + 1;
    std::size_t width = lines[i].depth * 2 + lines[i].text.size();
    if (!lines[i].trailing.empty())
      for (; end < lines.size() && !lines[end].trailing.empty() && !blank_before[end]; ++end)
        width = std::max(width, lines[end].depth * 2 + lines[end].text.size());
    for (; i < end; ++i) {
      if (blank_before[i]) out += '\n';
      std::string line = std::string(lines[i].depth * 2, ' ') + lines[i].text;
      if (!lines[i].trailing.empty()) line = fmt::format("{:<{}}  {}", line, width, lines[i].trailing);
      out += line + '\n';
    }
  }
  return out;
}

std::string condition_text(const ast::Condition& condition_nodes) { return condition(condition_nodes); }

std::string label_text(const std::vector<ast::Name>& hedges, const ast::Name& term) { return axis_label(hedges, term); }

}  // namespace fuzzy::dsl
