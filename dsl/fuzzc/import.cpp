// fuzzc import FILE.fll|FILE.fis [-o OUT.fuzzy]: a fuzzylite engine or a MATLAB FIS as a .fuzzy file.

#include <fmt/format.h>

#include <cstdio>

#include "cli.hpp"
#include "fuzzy/dsl/import.hpp"

namespace fuzzc {

const std::string_view import_help = R"(usage: fuzzc import FILE.fll|FILE.fis [-o OUT.fuzzy]

Writes the fuzzylite engine in FILE.fll as a .fuzzy file that declares
'semantics fuzzylite', or the MATLAB fuzzy system in FILE.fis as one that
declares 'semantics matlab': it means exactly what fuzzylite 6 or MATLAB's
evalfis computes for the source, every number kept to the bit, in the layout
'fuzzc fmt' writes. Comments say which line of the source each variable,
block and rule came from. A name .fuzzy cannot hold ('Food-Quality') is
written with '_' for each other character ('Food_Quality'), and the comments
say so. Before writing, fuzzc reads its own output back and checks that it
means the same system.

Without -o (or with -o -) the file goes to standard output. A failed import
writes nothing and leaves an existing OUT.fuzzy as it was.
)";

int run_import(Args args) {
  const CommandLine line("import", args, {"-o"});
  const std::string path = line.file();
  const std::string out = line.value("-o").empty() ? "-" : line.value("-o");
  if (!path.ends_with(".fll") && !path.ends_with(".fis")) throw UsageError(fmt::format("import: '{}' is not an .fll or .fis file", path));
  const fuzzy::System system = load_system(path);
  std::string text;
  try {
    text = fuzzy::dsl::to_fuzzy(system);
  } catch (const fuzzy::dsl::ImportError& e) {
    report_at_origin(e.origin, path, e.what());
    return exit_bad_input;
  }
  return write_or_report(out, text);
}

}  // namespace fuzzc
