// fuzzc import FILE.fll [-o OUT.fuzzy]: a fuzzylite engine as a .fuzzy file.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/dsl/import.hpp"

namespace fuzzc {

const std::string_view import_help = R"(usage: fuzzc import FILE.fll [-o OUT.fuzzy]

Writes the fuzzylite engine in FILE.fll as a .fuzzy file that declares
'semantics fuzzylite': it means exactly what fuzzylite 6 computes for
FILE.fll, every number kept to the bit, in the layout 'fuzzc fmt' writes.
Comments say which line of FILE.fll each variable, block and rule came from.
Before writing, fuzzc reads its own output back and checks that it means the
same system.

Without -o (or with -o -) the file goes to standard output. A failed import
writes nothing and leaves an existing OUT.fuzzy as it was.
)";

int run_import(Args args) {
  const CommandLine line("import", args, {"-o"});
  const std::string path = line.file();
  const std::string out = line.value("-o").empty() ? "-" : line.value("-o");
  if (!path.ends_with(".fll")) throw UsageError(fmt::format("import: '{}' is not an .fll file", path));
  const fuzzy::System system = load_system(path);
  std::string text;
  try {
    text = fuzzy::dsl::to_fuzzy(system);
  } catch (const fuzzy::dsl::ImportError& e) {
    fmt::print(stderr, "{}: error: {}\n", e.origin.empty() ? path : e.origin, e.what());
    return exit_bad_input;
  }
  return write_or_report(out, text);
}

}  // namespace fuzzc
