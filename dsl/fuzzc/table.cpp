// fuzzc table FILE.fuzzy [--markdown]: each rule map as the thesis prints its tables.

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view table_help = R"(usage: fuzzc table FILE.fuzzy [--markdown]

Prints each rule map of FILE.fuzzy as a grid: its title (the comment above it),
the outputs and the 'when' clause, then the row terms down and the column terms
across, each cell the output term ('-' for none). --markdown writes Markdown
tables instead of aligned text.
)";
namespace {

std::vector<std::vector<std::string>> grid_of(const fuzzy::plot::RuleMap& map) {
  std::vector<std::vector<std::string>> grid{{map.row_axis + " \\ " + map.column_axis}};
  for (const auto& c : map.columns) grid[0].push_back(c);
  for (std::size_t r = 0; r < map.rows.size(); ++r) {
    auto& line = grid.emplace_back(std::vector<std::string>{map.rows[r]});
    for (std::size_t c = 0; c < map.columns.size(); ++c) line.push_back(map.cells[r * map.columns.size() + c]);
  }
  return grid;
}

}  // namespace

int run_table(Args args) {
  const CommandLine command_line("table", args, {}, {"--markdown"});
  const std::string path = command_line.file();
  const bool markdown = command_line.flag("--markdown");
  const fuzzy::Model model = load_model(path);  // the maps are printed only from a file that is right

  bool first = true;
  for (const auto& map : rule_maps(path, model)) {
    const auto grid = grid_of(map);
    const std::string& title = map.title;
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
