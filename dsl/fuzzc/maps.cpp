#include "maps.hpp"

#include <fmt/format.h>

#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {
namespace {

std::string heading(const fuzzy::dsl::ast::MapDecl& map, const std::string& title) {
  std::string outputs, when;
  for (const auto& o : map.outputs) outputs += (outputs.empty() ? "" : ", ") + o.text;
  for (const auto& node : map.when)  // a loaded thesis file: clauses joined by `and` only
    if (node.kind == fuzzy::dsl::ast::ConditionNode::Kind::clause)
      when += fmt::format("{}{} is {}", when.empty() ? " when " : " and ", node.clause.variable.text, node.clause.term.text);
  return fmt::format("{}{}{} (line {})", title.empty() ? "" : title + ": ", outputs, when, map.position.line);
}

}  // namespace

std::vector<fuzzy::plot::RuleMap> rule_maps(const std::string& path, const fuzzy::Model& model) {
  const auto source = fuzzy::dsl::read_source(path);
  fuzzy::dsl::Diagnostics ignored;  // the file loaded: it has no error
  const auto file = fuzzy::dsl::parse(source, ignored);
  std::vector<fuzzy::plot::RuleMap> maps;
  for (const auto& declaration : file->declarations) {
    const auto* map = std::get_if<fuzzy::dsl::ast::MapDecl>(&declaration);
    if (!map) continue;
    auto& m = maps.emplace_back();
    m.title = heading(*map, fuzzy::dsl::comment_above(source, map->position));
    for (const auto& r : map->row_variables) m.row_axis += (m.row_axis.empty() ? "" : ", ") + r.text;
    m.column_axis = map->column_variable.text;
    for (const auto& c : map->columns) m.columns.push_back(c.text);
    for (const auto& row : map->rows) {
      m.rows.push_back(row.label.text);
      for (const auto& cell : row.cells) m.cells.push_back(cell.text);
    }
    m.output = model.output_index(map->outputs.front().text).value_or(0);
  }
  return maps;
}

}  // namespace fuzzc
