// fuzzc: the .fuzzy rule compiler's command line.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <exception>
#include <filesystem>
#include <cstdio>
#include <vector>

#include "cli.hpp"

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(fuzzc::Args);
  const std::string_view& help;  ///< what `fuzzc NAME --help` prints
};

constexpr std::array commands{
    Command{"check", "report every error and warning in .fuzzy files", fuzzc::run_check, fuzzc::check_help},
    Command{"compile", "write a standalone C++ header with a branch-free evaluator", fuzzc::run_compile, fuzzc::compile_help},
    Command{"eval", "evaluate the rules at the rows of a CSV (reference interpreter)", fuzzc::run_eval, fuzzc::eval_help},
    Command{"export", "write the rules in another tool's format (fuzzylite FLL, MATLAB FIS)", fuzzc::run_export, fuzzc::export_help},
    Command{"explain", "one evaluation step by step: memberships, rules fired, activations", fuzzc::run_explain, fuzzc::explain_help},
    Command{"fmt", "print or rewrite .fuzzy files in the canonical layout", fuzzc::run_fmt, fuzzc::fmt_help},
    Command{"import", "write a fuzzylite engine (.fll) or a MATLAB FIS (.fis) as a .fuzzy file with its meaning", fuzzc::run_import, fuzzc::import_help},
    Command{"plot", "draw memberships, control surfaces, rule maps or one evaluation as SVG", fuzzc::run_plot, fuzzc::plot_help},
    Command{"report", "write one offline HTML page with every picture and warning", fuzzc::run_report, fuzzc::report_help},
    Command{"table", "print each rule map as the thesis prints its tables", fuzzc::run_table, fuzzc::table_help},
    Command{"tune", "search a vehicle controller's numbers on the nonlinear plant (NLopt)", fuzzc::run_tune, fuzzc::tune_help},
    Command{"ir", "print the flat IR the evaluators and generators read", fuzzc::run_ir, fuzzc::ir_help},
};

void print_help() {
  fmt::print("usage: fuzzc COMMAND [ARGS...]\n\nfuzzc {}: fuzzy rule maps (.fuzzy files) to flat evaluators.\n\ncommands:\n",
             FUZZC_VERSION);
  for (const auto& c : commands) fmt::print("  {:<10} {}\n", c.name, c.summary);
  fmt::print(
      "\n'fuzzc COMMAND --help' tells more; 'fuzzc --version' prints the version and how\n"
      "this fuzzc was built. Exit status: 0 success, 1 bad input (the .fuzzy file or a\n"
      "data file), 2 bad usage, 3 an internal error (a bug: please report it).\n");
}

/// A bug of fuzzc's, not the user's: one line that names the files to send with the
/// report. Outputs are written whole or not at all (write_atomically), so none is touched.
int report_internal_error(std::string_view what, fuzzc::Args args) {
  constexpr std::array outputs{std::string_view("-o"), std::string_view("--history"), std::string_view("--report")};
  std::string files;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool written = i > 0 && std::find(outputs.begin(), outputs.end(), args[i - 1]) != outputs.end();
    std::error_code ec;
    if (!written && !args[i].starts_with('-') && std::filesystem::is_regular_file(args[i], ec))
      files += fmt::format("{}{}", files.empty() ? "" : ", ", args[i]);
  }
  fmt::print(stderr, "fuzzc: internal error: {} (please report, with {})\n", what.substr(0, what.find('\n')),
             files.empty() ? "the command line" : fmt::format("the command line and {}", files));
  return fuzzc::exit_internal;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    print_help();
    return args.empty() ? fuzzc::exit_usage : fuzzc::exit_ok;
  }
  if (args[0] == "--version") {
    fmt::print("fuzzc {}\nbuilt with {} ({}): {}\n", FUZZC_VERSION, FUZZC_COMPILER, FUZZC_BUILD_TYPE, FUZZC_FLAGS);
    return fuzzc::exit_ok;
  }
  for (const auto& c : commands) {
    if (c.name != args[0]) continue;
    const auto rest = fuzzc::Args(args).subspan(1);
    if (fuzzc::wants_help(rest)) {
      fmt::print("{}", c.help);
      return fuzzc::exit_ok;
    }
    try {
      return c.run(rest);
    } catch (const fuzzc::UsageError& e) {
      fmt::print(stderr, "fuzzc: {}\n(see 'fuzzc {} --help')\n", e.what(), c.name);
      return fuzzc::exit_usage;
    } catch (const fuzzc::InputError&) {
      return fuzzc::exit_bad_input;
    } catch (const std::exception& e) {
      return report_internal_error(e.what(), rest);
    } catch (...) {
      return report_internal_error("an exception of unknown type", rest);
    }
  }
  fmt::print(stderr, "fuzzc: unknown command '{}' (see 'fuzzc --help')\n", args[0]);
  return fuzzc::exit_usage;
}
