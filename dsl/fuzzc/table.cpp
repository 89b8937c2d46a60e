// fuzzc table FILE [--markdown]: each rule map as the thesis prints its tables, or the rules of a file without maps.

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"
#include "maps.hpp"

namespace fuzzc {

const std::string_view table_help = R"(usage: fuzzc table FILE.fuzzy|FILE.fll|FILE.fis [--markdown]

Prints each rule map of FILE.fuzzy as a grid: its title (the comment above it),
the outputs and the 'when' clause, then the row terms down and the column terms
across (with their hedges, '(very hot)', under semantics fuzzylite), each cell
the output term ('-' for none). --markdown writes Markdown tables instead of
aligned text. A file without maps (every FLL and FIS file) has its rules
listed instead, block by block, each with where it was written, then the
grids they form: per output, 4 or more rules on the same two inputs (and no
other), filling at least half of the grid of their terms.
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

/// A system without maps: its rules, block by block, each with where it was written.
void print_rules(const fuzzy::System& system, bool markdown) {
  for (std::size_t b = 0; b < system.blocks.size(); ++b) {
    const auto& block = system.blocks[b];
    const std::string name = block.name.empty() ? fmt::format("block {}", b + 1) : "block " + block.name;
    fmt::print("{}{}: {} rules{}\n", b == 0 ? "" : "\n", markdown ? "**" + name + "**" : name, block.rules.size(),
               block.enabled ? "" : " (disabled)");
    if (markdown) fmt::print("\n| # | rule | written at |\n|---:|---|---|\n");
    for (std::size_t r = 0; r < block.rules.size(); ++r) {
      const auto& rule = block.rules[r];
      const std::string text = fuzzy::rule_text(system, rule, fuzzy::Grouping::needed);
      if (markdown)
        fmt::print("| {} | {} | {} |\n", r + 1, text, rule.origin);
      else
        fmt::print("  {:>3}  {}  ({})\n", r + 1, text, rule.origin);
    }
  }
}

/// Each map as a grid (or a Markdown table), its title above it.
void print_maps(const std::vector<fuzzy::plot::RuleMap>& maps, bool markdown) {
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
}

}  // namespace

int run_table(Args args) {
  const CommandLine command_line("table", args, {}, {"--markdown"});
  const std::string path = command_line.file();
  const bool markdown = command_line.flag("--markdown");
  // The maps are printed only from a file that is right.
  const fuzzy::System system = load_system(path);
  const auto declared = path.ends_with(".fuzzy")
                            ? rule_maps(path, [&](std::string_view name) { return system.output_index(name).value_or(0); })
                            : std::vector<fuzzy::plot::RuleMap>{};
  if (!declared.empty()) {
    print_maps(declared, markdown);
    return exit_ok;
  }
  print_rules(system, markdown);
  if (const auto grids = fuzzy::plot::rule_grids(system); !grids.empty()) {
    fmt::print("\n");
    print_maps(grids, markdown);
  }
  return exit_ok;
}

}  // namespace fuzzc
