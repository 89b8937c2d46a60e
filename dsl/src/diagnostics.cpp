#include "fuzzy/dsl/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fuzzy::dsl {

Source read_source(const std::string& path) {
  // A folder opens and reads as nothing, which would be called an empty file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(fmt::format("{}: error: is a folder, not a file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: error: cannot open file", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(fmt::format("{}: error: cannot read file", path));
  return {path, std::move(text).str()};
}

Position position_at(std::string_view text, std::size_t byte) {
  const std::size_t line_start = byte == 0 ? 0 : text.rfind('\n', byte - 1) + 1;
  return {static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n')) + 1,
          byte - line_start + 1, byte};
}

Position position_on_line(std::string_view text, std::size_t line, std::size_t column) {
  if (line == 0) return {};
  std::size_t begin = 0;
  for (std::size_t l = 1; l < line; ++l) {
    begin = text.find('\n', begin);
    if (begin == std::string_view::npos) return {};
    ++begin;
  }
  const std::size_t at = column > 0 ? begin + column - 1 : text.find_first_not_of(" \t", begin);
  return position_at(text, std::min(at, text.size()));
}

std::string comment_above(const Source& source, Position at) {
  const std::string_view text = source.text;
  const std::size_t line_start = text.rfind('\n', at.byte == 0 ? 0 : at.byte - 1);
  if (line_start == std::string_view::npos || line_start == 0) return {};
  const std::size_t above = text.rfind('\n', line_start - 1);
  const std::size_t first = above == std::string_view::npos ? 0 : above + 1;
  std::string_view line = text.substr(first, line_start - first);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
  if (!line.starts_with('#')) return {};
  line.remove_prefix(1);
  while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  return std::string(line);
}

void Diagnostics::add(Severity severity, Position at, std::string message) {
  if (severity == Severity::error) ++errors_;
  items_.push_back({severity, at, std::move(message)});
}

namespace {

std::string_view line_containing(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  const auto start = text.rfind('\n', byte == 0 ? std::string_view::npos : byte - 1);
  const std::size_t first = (start == std::string_view::npos || byte == 0) ? 0 : start + 1;
  auto end = text.find('\n', first);
  if (end == std::string_view::npos) end = text.size();
  auto line = text.substr(first, end - first);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

// Bytes a terminal would not show as one column each become '?', so the caret
// stays under the right column and no control byte reaches the terminal.
std::string printable(std::string_view line) {
  std::string out;
  out.reserve(line.size());
  for (const char c : line) {
    const auto u = static_cast<unsigned char>(c);
    out += (c == '\t' || (u >= 0x20 && u < 0x7f)) ? c : '?';
  }
  return out;
}

}  // namespace

std::string format(const Source& source, const Diagnostic& d, bool colour) {
  static constexpr std::string_view names[] = {"error", "warning", "note"};
  static constexpr std::string_view colours[] = {"\033[01;31m", "\033[01;35m", "\033[01;36m"};
  const auto severity = static_cast<std::size_t>(d.severity);
  const std::string_view bold = colour ? "\033[01m" : "";
  const std::string_view reset = colour ? "\033[m" : "";
  const std::string_view tint = colour ? colours[severity] : "";

  std::string out;
  if (d.position.line == 0) {
    out = fmt::format("{}{}:{} {}{}:{} {}\n", bold, source.name, reset, tint, names[severity], reset, d.message);
    return out;
  }
  out = fmt::format("{}{}:{}:{}:{} {}{}:{} {}\n", bold, source.name, d.position.line, d.position.column, reset, tint,
                    names[severity], reset, d.message);
  const std::string line = printable(line_containing(source.text, d.position.byte));
  const std::string gutter = fmt::format("{:>5}", d.position.line);
  std::string pad;
  for (std::size_t i = 0; i + 1 < d.position.column && i < line.size(); ++i) pad += line[i] == '\t' ? '\t' : ' ';
  out += fmt::format("{} | {}\n{:>5} | {}{}^{}\n", gutter, line, "", pad, tint, reset);
  return out;
}

std::string format(const Source& source, const Diagnostics& diagnostics, bool colour) {
  std::string out;
  for (const auto& d : diagnostics.items()) out += format(source, d, colour);
  return out;
}

}  // namespace fuzzy::dsl
