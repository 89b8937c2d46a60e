#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include <algorithm>
#include <cstdlib>


#include "actions.hpp"
#include "errors.hpp"
#include "fuzzy/dsl/fis.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/system_checks.hpp"
#include "grammar.hpp"

namespace fuzzy::dsl {

namespace {

/// Syntax errors reported per file at most; past that, a note says how many more.
constexpr std::size_t syntax_error_limit = 20;

/// The byte where the first line after `byte` that starts a declaration begins
/// (its keyword, past any indentation), or npos.
std::size_t next_declaration(const std::string& text, std::size_t byte) {
  for (std::size_t line = text.find('\n', byte); line != std::string::npos; line = text.find('\n', line + 1)) {
    const std::size_t first = text.find_first_not_of(" \t", line + 1);
    if (first == std::string::npos) return std::string::npos;
    tao::pegtl::memory_input probe(text.data() + first, text.data() + text.size(), "");
    if (tao::pegtl::parse<grammar::declaration_start>(probe)) return first;
  }
  return std::string::npos;
}

/// Where a System's origin ("file:line" or "file:line:column") is in `source`:
/// a line alone points at its first word. No place for an origin elsewhere.
Position position_of(const Source& source, const std::string& origin) {
  if (!origin.starts_with(source.name + ":")) return {};
  char* end = nullptr;
  const std::size_t line = std::strtoul(origin.c_str() + source.name.size() + 1, &end, 10);
  const std::size_t column = *end == ':' ? std::strtoul(end + 1, nullptr, 10) : 0;
  return position_on_line(source.text, line, column);
}

std::optional<System> read(const Source& source, Diagnostics& diagnostics) {
  if (source.name.ends_with(".fll")) return read_fll(source, diagnostics);
  if (source.name.ends_with(".fis")) return read_fis(source, diagnostics);
  auto file = parse(source, diagnostics);
  if (!file) return std::nullopt;
  return lower(*file, source, diagnostics);
}

}  // namespace

// After a syntax error the parser resumes at the next line that starts a
// declaration, so one run reports the errors of independent declarations; the
// file then does not load (a half-read declaration would only add false errors).
std::optional<ast::File> parse(const Source& source, Diagnostics& diagnostics) {
  Builder builder;
  std::size_t errors = 0;
  std::size_t resume = std::string::npos;
  const auto record = [&](const tao::pegtl::parse_error& e) {
    const auto& p = e.positions().front();
    if (++errors <= syntax_error_limit) diagnostics.error({p.line, p.column, p.byte}, std::string(e.message()));
    resume = next_declaration(source.text, p.byte);
    builder.nesting = 0;  // the levels the error left open
  };
  try {
    tao::pegtl::memory_input in(source.text, source.name);
    tao::pegtl::parse<grammar::file, action, control>(in, builder);
    return std::move(builder.file);
  } catch (const tao::pegtl::parse_error& e) {
    record(e);
  }
  while (resume != std::string::npos) {
    const Position at = position_at(source.text, resume);
    tao::pegtl::memory_input in(source.text.data() + resume, source.text.data() + source.text.size(), source.name, at.byte, at.line,
                                at.column);
    try {
      tao::pegtl::parse<grammar::rest_of_file, action, control>(in, builder);
      break;
    } catch (const tao::pegtl::parse_error& e) {
      record(e);
    }
  }
  if (errors > syntax_error_limit) diagnostics.note({}, fmt::format("and {} more syntax errors", errors - syntax_error_limit));
  return std::nullopt;
}

std::optional<System> load_system(const Source& source, Diagnostics& diagnostics) {
  auto system = read(source, diagnostics);
  if (system)
    for (const SystemWarning& w : warnings(*system)) {
      diagnostics.warning(position_of(source, w.origin), w.message);
      for (const std::string& note : w.notes) diagnostics.note({}, note);
    }
  return system;
}

}  // namespace fuzzy::dsl
