#include "cli.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "fuzzy/dsl/parse.hpp"

namespace fuzzc {

bool colour_stderr() {
  const char* term = std::getenv("TERM");
  return std::getenv("NO_COLOR") == nullptr && isatty(STDERR_FILENO) && term != nullptr && std::string_view(term) != "dumb";
}

fuzzy::Model load_model(const std::string& path) {
  fuzzy::dsl::Source source;
  try {
    source = fuzzy::dsl::read_source(path);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    throw InputError(e.what());
  }
  fuzzy::dsl::Diagnostics diagnostics;
  auto model = fuzzy::dsl::load(source, diagnostics);
  fmt::print(stderr, "{}", fuzzy::dsl::format(source, diagnostics, colour_stderr()));
  if (!model) throw InputError(path);
  return std::move(*model);
}

bool wants_help(Args args) {
  return std::any_of(args.begin(), args.end(), [](std::string_view a) { return a == "-h" || a == "--help"; });
}

}  // namespace fuzzc
