#pragma once
// Comma-separated tables (RFC 4180: quoted fields may hold commas, quotes and
// newlines), for `fuzzc eval` and the simulator's user profiles.

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::csv {

/// A malformed table; `line` is the 1-based line of the offending row (0: the whole file).
class Error : public std::runtime_error {
 public:
  Error(std::size_t line, const std::string& message) : std::runtime_error(message), line_(line) {}
  [[nodiscard]] std::size_t line() const noexcept { return line_; }

 private:
  std::size_t line_;
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  ///< the line each row starts on
};

/// Splits `text` into a header and rows of equally many fields. A byte-order
/// mark, CRLF line ends and a missing final newline are accepted; blank lines
/// are skipped. Throws Error for a ragged row, an unterminated quote or no header.
[[nodiscard]] Table parse(std::string_view text);

/// The named columns as numbers, one vector per row in the order of `names`.
/// Throws Error for a missing column or a cell that is not a number.
[[nodiscard]] std::vector<std::vector<double>> numbers(const Table& table, std::span<const std::string> names);

/// `value` as the shortest text that reads back to the same double; any NaN as "nan".
[[nodiscard]] std::string format_number(double value);

}  // namespace fuzzy::csv
