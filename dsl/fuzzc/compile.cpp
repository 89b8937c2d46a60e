// fuzzc compile FILE.fuzzy -o OUT.hpp: the standalone header; fuzzc ir FILE.fuzzy: the flat IR.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/engine/codegen.hpp"
#include "fuzzy/engine/program.hpp"

namespace fuzzc {
namespace {

constexpr std::string_view compile_help = R"(usage: fuzzc compile FILE.fuzzy -o OUT.hpp [--namespace NS] [--scalar double|float]

Writes a standalone C++17 header with the rules of FILE.fuzzy compiled into a
branch-free evaluator:

  namespace NS {                          (default: the file's system name)
    struct Inputs  { scalar <input>; ... };   declaration order
    struct Outputs { scalar <output>; ... };
    constexpr Outputs evaluate(const Inputs&) noexcept;
    void evaluate(const Inputs*, Outputs*, std::size_t n) noexcept;           array of structures
    void evaluate(const InputArrays&, const OutputArrays&, std::size_t n) noexcept;  structure of arrays
  }

The output is the same bytes on every run. OUT is replaced only once the whole
header is written: on any error fuzzc exits 1 and leaves an existing OUT as it was.
'-o -' writes to standard output.
)";

constexpr std::string_view ir_help = R"(usage: fuzzc ir FILE.fuzzy

Prints the flat IR that evaluators and the header generator read: one line per
slot (memberships, then shared conjunction and aggregation steps), then each
output term's activation slot.
)";

}  // namespace

int run_compile(Args args) {
  if (wants_help(args)) {
    fmt::print("{}", compile_help);
    return exit_ok;
  }
  std::string rules, out_path;
  fuzzy::CodegenOptions options;
  options.version = FUZZC_VERSION;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto value = [&](std::string_view option) {
      if (i + 1 == args.size()) throw UsageError(fmt::format("compile: {} needs a value", option));
      return std::string(args[++i]);
    };
    if (args[i] == "-o")
      out_path = value("-o");
    else if (args[i] == "--namespace")
      options.name_space = value("--namespace");
    else if (args[i] == "--scalar")
      options.scalar = value("--scalar");
    else if (args[i].starts_with("-"))
      throw UsageError(fmt::format("compile: unknown option '{}'", args[i]));
    else if (rules.empty())
      rules = args[i];
    else
      throw UsageError(fmt::format("compile: unexpected argument '{}'", args[i]));
  }
  if (rules.empty()) throw UsageError("compile: which .fuzzy file?");
  if (out_path.empty()) throw UsageError("compile: name the header with -o OUT.hpp");
  if (options.scalar != "double" && options.scalar != "float")
    throw UsageError(fmt::format("compile: --scalar is double or float, not '{}'", options.scalar));

  const fuzzy::Model model = load_model(rules);
  std::string header;
  try {
    header = fuzzy::generate_header(fuzzy::compile(model), options);
  } catch (const fuzzy::CodegenError& e) {
    fmt::print(stderr, "{}: error: {}\n", rules, e.what());
    return exit_bad_input;
  }
  try {
    write_output(out_path, header);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  }
  return exit_ok;
}

int run_ir(Args args) {
  if (wants_help(args)) {
    fmt::print("{}", ir_help);
    return exit_ok;
  }
  if (args.size() != 1 || args[0].starts_with("-")) throw UsageError("ir: give one .fuzzy file");
  const std::string text = fuzzy::dump(fuzzy::compile(load_model(std::string(args[0]))));
  std::fwrite(text.data(), 1, text.size(), stdout);
  return exit_ok;
}

}  // namespace fuzzc
