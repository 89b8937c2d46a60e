// fuzzc table FILE.fuzzy [--markdown]: each rule map as the thesis prints its tables.

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view table_help = R"(usage: fuzzc table FILE.fuzzy [--markdown]

Prints each rule map of FILE.fuzzy as a grid: its title (the comment above it),
the outputs and the 'when' clause, then the row terms down and the column terms
across (with their hedges, '(very hot)', under semantics fuzzylite), each cell
the output term ('-' for none). --markdown writes Markdown tables instead of
aligned text. FLL and FIS files hold rules, not maps: 'fuzzc explain' shows them.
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
  // The maps are printed only from a file that is right.
  std::vector<fuzzy::plot::RuleMap> maps;
  if (path.ends_with(".fll") || path.ends_with(".fis")) {
    (void)load_system(path);
    fmt::print(stderr, "{}: no rule maps: {} file holds rules only (fuzzc explain shows them)\n", path, path.ends_with(".fll") ? "an FLL" : "a FIS");
    return exit_ok;
  }
  if (is_system_file(path)) {
    const fuzzy::System system = load_system(path);
    maps = rule_maps(path, [&](std::string_view name) { return system.output_index(name).value_or(0); });
  } else {
    const fuzzy::Model model = load_model(path);
    maps = rule_maps(path, [&](std::string_view name) { return model.output_index(name).value_or(0); });
  }

  bool first = true;
  for (const auto& map : maps) {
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
