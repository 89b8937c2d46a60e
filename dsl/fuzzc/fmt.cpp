// fuzzc fmt FILE.fuzzy [-i | --check]: the canonical layout.

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "cli.hpp"
#include "fuzzy/dsl/formatter.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/output_file.hpp"

namespace fuzzc {

const std::string_view fmt_help = R"(usage: fuzzc fmt FILE.fuzzy|-
       fuzzc fmt -i|--check FILE.fuzzy...

Prints the file ('-': standard input, for editors) in the canonical layout: one declaration, term, rule or grid
row per line, grid columns aligned, comments kept, runs of blank lines made
one, numbers and units as written, LF line ends. Only the syntax has to be
right (names and meaning are 'fuzzc check's business). Formatting a formatted
file changes nothing.
  -i, --in-place  rewrite each file in place (through a temporary file and
                  a rename); files already formatted are not touched
  --check         write nothing; for each file not formatted, point at the
                  first line that differs; exit status 1 if there is one
Exit status 1 when a file does not parse (it is left as it was).
)";

namespace {

/// Why `source` is not `canonical`, at the first byte where they part.
fuzzy::dsl::Diagnostic difference(const fuzzy::dsl::Source& source, const std::string& canonical) {
  const std::string& text = source.text;
  const auto [at, _] = std::mismatch(text.begin(), text.end(), canonical.begin(), canonical.end());
  const fuzzy::dsl::Position where = fuzzy::dsl::position_at(text, static_cast<std::size_t>(at - text.begin()));
  std::string why = "not in the canonical layout from here on";
  if (text.starts_with("\xEF\xBB\xBF"))
    why = "starts with a byte-order mark, which the canonical layout leaves out";
  else if (at != text.end() && *at == '\r')
    why = "CRLF line ends; the canonical layout uses LF";
  else if (at == text.end())
    why = "ends without the newline the canonical layout ends with";
  return {fuzzy::dsl::Severity::error, where, fmt::format("{} ('fuzzc fmt -i {}' rewrites it)", why, source.name)};
}

}  // namespace

int run_fmt(Args args) {
  const CommandLine line("fmt", args, {}, {"-i", "--in-place", "--check"});
  const bool in_place = line.flag("-i") || line.flag("--in-place");
  const bool check = line.flag("--check");
  if (in_place && check) throw UsageError("fmt: -i rewrites files and --check only reports; give one of them");
  const std::vector<std::string> files = in_place || check ? line.positional() : std::vector{line.file()};
  if (files.empty()) throw UsageError("fmt: which .fuzzy file?");
  if (in_place && std::find(files.begin(), files.end(), "-") != files.end())
    throw UsageError("fmt: -i rewrites files; standard input has none to rewrite");

  int status = exit_ok;
  for (const auto& path : files) {
    auto source = read_or_report(path == "-" ? "/dev/stdin" : path);
    if (source && path == "-") source->name = "<stdin>";
    fuzzy::dsl::Diagnostics diagnostics;
    const auto file = source ? fuzzy::dsl::parse(*source, diagnostics) : std::nullopt;
    if (source) report(*source, diagnostics);
    if (!file) {
      status = exit_bad_input;
      continue;
    }
    const std::string canonical = fuzzy::dsl::formatted(*file, *source);
    if (check) {
      if (canonical != source->text) {
        fmt::print(stderr, "{}", fuzzy::dsl::format(*source, difference(*source, canonical), colour_stderr()));
        status = exit_bad_input;
      }
    } else if (!in_place) {
      fuzzy::write_atomically("-", canonical);
    } else if (canonical != source->text) {
      try {
        fuzzy::write_atomically(path, canonical);
      } catch (const std::runtime_error& e) {
        fmt::print(stderr, "{}\n", e.what());
        status = exit_bad_input;
      }
    }
  }
  return status;
}

}  // namespace fuzzc
