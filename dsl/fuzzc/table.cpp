// fuzzc table FILE.fuzzy [--markdown]: each rule map as the thesis prints its tables.

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"
#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {

const std::string_view table_help = R"(usage: fuzzc table FILE.fuzzy [--markdown]

Prints each rule map of FILE.fuzzy as a grid: its title (the comment above it),
the outputs and the 'when' clause, then the row terms down and the column terms
across, each cell the output term ('-' for none). --markdown writes Markdown
tables instead of aligned text.
)";
namespace {



std::string heading(const fuzzy::dsl::ast::MapDecl& map, const std::string& title) {
  std::string outputs, when;
  for (const auto& o : map.outputs) outputs += (outputs.empty() ? "" : ", ") + o.text;
  for (const auto& c : map.when) when += fmt::format("{}{} is {}", when.empty() ? " when " : " and ", c.variable.text, c.term.text);
  return fmt::format("{}{}{} (line {})", title.empty() ? "" : title + ": ", outputs, when, map.position.line);
}

std::vector<std::vector<std::string>> grid_of(const fuzzy::dsl::ast::MapDecl& map) {
  std::string corner;
  for (const auto& r : map.row_variables) corner += (corner.empty() ? "" : ", ") + r.text;
  std::vector<std::vector<std::string>> grid{{corner + " \\ " + map.column_variable.text}};
  for (const auto& c : map.columns) grid[0].push_back(c.text);
  for (const auto& row : map.rows) {
    auto& line = grid.emplace_back(std::vector<std::string>{row.label.text});
    for (const auto& cell : row.cells) line.push_back(cell.text);
  }
  return grid;
}

}  // namespace

int run_table(Args args) {
  const CommandLine command_line("table", args, {}, {"--markdown"});
  const std::string path = command_line.file();
  const bool markdown = command_line.flag("--markdown");
  (void)load_model(path);  // the maps are printed only from a file that is right
  const auto source = fuzzy::dsl::read_source(path);
  fuzzy::dsl::Diagnostics ignored;
  const auto file = fuzzy::dsl::parse(source, ignored);

  bool first = true;
  for (const auto& declaration : file->declarations) {
    const auto* map = std::get_if<fuzzy::dsl::ast::MapDecl>(&declaration);
    if (!map) continue;
    const auto grid = grid_of(*map);
    const std::string title = heading(*map, fuzzy::dsl::comment_above(source, map->position));
    fmt::print("{}", first ? "" : "\n");
    first = false;
    if (markdown) {
      fmt::print("**{}**\n\n", title);
      for (std::size_t r = 0; r < grid.size(); ++r) {
        fmt::print("|");
        for (const auto& cell : grid[r]) fmt::print(" {} |", cell);
        fmt::print("\n");
        if (r == 0) {
          std::string rule = "|---|";
          for (std::size_t c = 1; c < grid[0].size(); ++c) rule += ":---:|";
          fmt::print("{}\n", rule);
        }
      }
      continue;
    }
    fmt::print("{}\n", title);
    std::vector<std::size_t> width(grid[0].size(), 0);
    for (const auto& line : grid)
      for (std::size_t c = 0; c < line.size() && c < width.size(); ++c) width[c] = std::max(width[c], line[c].size());
    for (const auto& line : grid) {
      std::string text;
      for (std::size_t c = 0; c < line.size(); ++c) text += fmt::format("  {:<{}}", line[c], c < width.size() ? width[c] : 0);
      while (!text.empty() && text.back() == ' ') text.pop_back();
      fmt::print("{}\n", text);
    }
  }
  return exit_ok;
}

}  // namespace fuzzc
