#include "fuzzy/engine/csv.hpp"

#include "fuzzy/engine/shortest.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdlib>

namespace fuzzy::csv {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

Table parse(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  Table table;
  std::vector<std::string> record;
  std::string field;
  std::size_t line = 1;
  std::size_t record_line = 1;
  bool quoted = false;       // inside a quoted field
  bool any = false;          // the record has content
  const auto end_record = [&] {
    if (any) {
      record.push_back(std::string(trim(field)));
      if (table.header.empty()) {
        table.header = std::move(record);
      } else {
        if (record.size() != table.header.size())
          throw Error(record_line, "row has " + std::to_string(record.size()) + " fields but the header has " +
                                       std::to_string(table.header.size()));
        table.rows.push_back(std::move(record));
        table.lines.push_back(record_line);
      }
    }
    record.clear();
    field.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && trim(field).empty()) {
      field.clear();
      quoted = any = true;
    } else if (c == ',') {
      record.push_back(std::string(trim(field)));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      record_line = ++line;
    } else {
      field += c;
      any = any || (c != ' ' && c != '\t');
    }
  }
  if (quoted) throw Error(record_line, "a quoted field is not closed");
  end_record();
  if (table.header.empty()) throw Error(0, "the file is empty; expected a header line naming the columns");
  return table;
}

std::vector<std::vector<double>> numbers(const Table& table, std::span<const std::string> names) {
  std::vector<std::size_t> columns;
  for (const auto& name : names) {
    const auto it = std::find(table.header.begin(), table.header.end(), name);
    if (it == table.header.end()) throw Error(1, "no column '" + name + "' in the header");
    columns.push_back(static_cast<std::size_t>(it - table.header.begin()));
  }
  std::vector<std::vector<double>> out;
  out.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    auto& values = out.emplace_back();
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const std::string& cell = table.rows[r][columns[k]];
      // strtod, unlike from_chars, takes a leading '+', "inf" and "nan" as well.
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size() || cell.find_first_of(" \t") != std::string::npos)
        throw Error(table.lines[r], "column '" + names[k] + "': '" + cell + "' is not a number");
      values.push_back(value);
    }
  }
  return out;
}

std::string format_number(double value) { return number_text(value); }

}  // namespace fuzzy::csv
