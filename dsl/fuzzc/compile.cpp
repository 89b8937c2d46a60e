// fuzzc compile FILE.fuzzy -o OUT.hpp: the standalone header; fuzzc ir FILE.fuzzy: the flat IR.

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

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

/// Writes `text` to `path` through a temporary file in the same folder and a
/// rename, so readers see the old file or the new one, never a part.
void write_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string temp = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) throw std::runtime_error(fmt::format("{}: error: cannot write: {}", path, std::strerror(errno)));
  FILE* f = fdopen(fd, "wb");
  const bool written = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                       fsync(fd) == 0;
  const bool closed = f != nullptr ? std::fclose(f) == 0 : ::close(fd) == 0;
  std::error_code ec;
  if (!written || !closed) {
    fs::remove(temp, ec);
    throw std::runtime_error(fmt::format("{}: error: cannot write", path));
  }
  // mkstemp makes the file 0600; a header should be readable like any other.
  fs::permissions(temp, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read, ec);
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error(fmt::format("{}: error: cannot replace: {}", path, ec.message()));
  }
}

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
  if (out_path == "-") {
    std::fwrite(header.data(), 1, header.size(), stdout);
    return exit_ok;
  }
  try {
    write_atomically(out_path, header);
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
