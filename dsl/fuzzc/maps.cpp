#include "maps.hpp"

#include <fmt/format.h>

#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {
namespace {

std::string heading(const fuzzy::dsl::ast::MapDecl& map, const std::string& title) {
  std::string outputs;
  for (const auto& o : map.outputs) outputs += (outputs.empty() ? "" : ", ") + o.text;
  const std::string when = map.when.empty() ? "" : " when " + fuzzy::dsl::condition_text(map.when);
  return fmt::format("{}{}{} (line {})", title.empty() ? "" : title + ": ", outputs, when, map.position.line);
}

}  // namespace

std::vector<fuzzy::plot::RuleMap> rule_maps(const std::string& path, const std::function<std::size_t(std::string_view)>& output_index) {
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
    for (std::size_t c = 0; c < map->columns.size(); ++c) m.columns.push_back(fuzzy::dsl::label_text(map->column_hedges[c], map->columns[c]));
    for (const auto& row : map->rows) {
      m.rows.push_back(fuzzy::dsl::label_text(row.hedges, row.label));
      for (const auto& cell : row.cells) m.cells.push_back(cell.text);
    }
    m.output = output_index(map->outputs.front().text);
  }
  return maps;
}

std::vector<fuzzy::plot::RuleMap> maps_of(const std::string& path, const fuzzy::System& system) {
  auto maps = path.ends_with(".fuzzy") ? rule_maps(path, [&](std::string_view name) { return system.output_index(name).value_or(0); })
                                       : std::vector<fuzzy::plot::RuleMap>{};
  return maps.empty() ? fuzzy::plot::rule_grids(system) : maps;
}

}  // namespace fuzzc
