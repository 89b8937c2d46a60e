#pragma once
// Source text and the messages about it, printed the way GCC prints them:
//
//   rules/segway.fuzzy:12:5: error: unknown term 'Q' of input 'phi3'
//      12 |   N: Q  Z  P
//         |      ^

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::dsl {

/// 1-based line and column (columns count bytes); line 0 means "no place".
struct Position {
  std::size_t line = 0;
  std::size_t column = 0;
  std::size_t byte = 0;
};

struct Source {
  std::string name;  ///< the path as the user gave it
  std::string text;
};

/// Reads a file; throws std::runtime_error naming it when it cannot be read.
[[nodiscard]] Source read_source(const std::string& path);

/// The line and column of byte `byte` of `text`.
[[nodiscard]] Position position_at(std::string_view text, std::size_t byte);

/// The place at 1-based `line` and `column` of `text`, or with column 0 at the
/// line's first word (how a "file:line" origin points); line 0 or past the end: no place.
[[nodiscard]] Position position_on_line(std::string_view text, std::size_t line, std::size_t column);

/// The text of a '#' comment on the line right above `at` ("Table 9" for
/// "# Table 9"), empty if there is none: what names a map.
[[nodiscard]] std::string comment_above(const Source& source, Position at);

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  Position position;
  std::string message;
};

class Diagnostics {
 public:
  void error(Position at, std::string message) { add(Severity::error, at, std::move(message)); }
  void warning(Position at, std::string message) { add(Severity::warning, at, std::move(message)); }
  void note(Position at, std::string message) { add(Severity::note, at, std::move(message)); }

  [[nodiscard]] bool has_errors() const noexcept { return errors_ > 0; }
  [[nodiscard]] std::size_t error_count() const noexcept { return errors_; }
  [[nodiscard]] const std::vector<Diagnostic>& items() const noexcept { return items_; }

 private:
  void add(Severity severity, Position at, std::string message);
  std::vector<Diagnostic> items_;
  std::size_t errors_ = 0;
};

/// One diagnostic as GCC would print it: location, message, the source line and
/// a caret under the column. `colour` adds GCC's ANSI colours.
[[nodiscard]] std::string format(const Source& source, const Diagnostic& diagnostic, bool colour = false);

/// Every diagnostic, in order.
[[nodiscard]] std::string format(const Source& source, const Diagnostics& diagnostics, bool colour = false);

}  // namespace fuzzy::dsl
