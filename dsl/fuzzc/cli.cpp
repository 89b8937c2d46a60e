#include "cli.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/output_file.hpp"
#include "fuzzy/plot/plots.hpp"

namespace fuzzc {

bool colour_stderr() {
  const char* term = std::getenv("TERM");
  return std::getenv("NO_COLOR") == nullptr && isatty(STDERR_FILENO) && term != nullptr && std::string_view(term) != "dumb";
}

std::optional<fuzzy::dsl::Source> read_or_report(const std::string& path) {
  try {
    return fuzzy::dsl::read_source(path);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return std::nullopt;
  }
}

void report(const fuzzy::dsl::Source& source, const fuzzy::dsl::Diagnostics& diagnostics) {
  fmt::print(stderr, "{}", fuzzy::dsl::format(source, diagnostics, colour_stderr()));
}

std::vector<double> input_settings(const std::vector<std::string>& names, std::string_view system, const CommandLine& line,
                                   std::string_view command) {
  std::vector<double> x(names.size(), std::nan(""));
  for (const auto& setting : line.values("--set")) {
    const auto eq = setting.find('=');
    const std::string value = eq == std::string::npos ? "" : setting.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size())
      throw UsageError(fmt::format("{}: --set takes INPUT=NUMBER, not '{}'", command, setting));
    const auto index = std::find(names.begin(), names.end(), setting.substr(0, eq));
    if (index == names.end()) throw UsageError(fmt::format("{}: '{}' is not an input of {}", command, setting.substr(0, eq), system));
    x[static_cast<std::size_t>(index - names.begin())] = v;
  }
  return x;
}

std::vector<double> every_input(const std::vector<std::string>& names, std::string_view system, const CommandLine& line,
                                std::string_view command) {
  std::vector<double> x = input_settings(names, system, line, command);
  std::vector<bool> given(x.size(), false);
  for (const auto& setting : line.values("--set")) {
    const auto index = std::find(names.begin(), names.end(), setting.substr(0, setting.find('=')));
    if (index != names.end()) given[static_cast<std::size_t>(index - names.begin())] = true;
  }
  std::string missing;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!given[i]) missing += fmt::format(" --set {}=...", names[i]);
  if (!missing.empty()) throw UsageError(fmt::format("{}: give every input; missing{}", command, missing));
  return x;
}

double held_value(const fuzzy::System& system, const fuzzy::SystemInput& input) {
  const fuzzy::plot::Interval e = fuzzy::plot::input_span(system, input);
  return e.low <= 0 && 0 <= e.high ? 0.0 : (e.low + e.high) / 2;
}

std::size_t resolution_option(const CommandLine& line, std::string_view command, std::size_t fallback) {
  const std::string text = line.value("--resolution");
  if (text.empty()) return fallback;
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || n < 2 || n > 4001)
    throw UsageError(fmt::format("{}: --resolution is 2 .. 4001, not '{}'", command, text));
  return static_cast<std::size_t>(n);
}

fuzzy::System load_system(const std::string& path, std::vector<std::string>* warnings) {
  const auto source = read_or_report(path);
  if (!source) throw InputError(path);
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::load_system(*source, diagnostics);
  report(*source, diagnostics);
  if (!system) throw InputError(path);
  if (warnings) {
    for (const auto& d : diagnostics.items())
      if (d.severity == fuzzy::dsl::Severity::warning) warnings->push_back(fuzzy::dsl::format(*source, d));
  }
  return std::move(*system);
}

void report_at_origin(const std::string& origin, const std::string& fallback_file, const std::string& message) {
  // origin is FILE:LINE:COLUMN, FILE:LINE, FILE or empty: up to two numbers at its end
  std::string file = origin.empty() ? fallback_file : origin;
  std::vector<std::size_t> numbers;
  while (numbers.size() < 2) {
    const auto colon = file.rfind(':');
    if (colon == std::string::npos) break;
    const std::string n = file.substr(colon + 1);
    if (n.empty() || !std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); })) break;
    numbers.insert(numbers.begin(), std::stoul(n));
    file.resize(colon);
  }
  std::size_t line = numbers.empty() ? 0 : numbers[0];
  const std::size_t column = numbers.size() == 2 ? numbers[1] : 0;
  fuzzy::dsl::Source source;
  try {
    source = fuzzy::dsl::read_source(file);
  } catch (const std::exception&) {
    line = 0;  // the file is gone: say where without quoting it
  }
  if (line == 0) {
    fmt::print(stderr, "{}: error: {}\n", file, message);
    return;
  }
  source.name = file;
  const fuzzy::dsl::Diagnostic error{fuzzy::dsl::Severity::error, fuzzy::dsl::position_on_line(source.text, line, column), message};
  fmt::print(stderr, "{}", fuzzy::dsl::format(source, error, colour_stderr()));
}

int write_or_report(const std::string& path, const std::string& text) {
  try {
    fuzzy::write_atomically(path, text);
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}\n", e.what());
    return exit_bad_input;
  }
  return exit_ok;
}

bool wants_help(Args args) {
  return std::any_of(args.begin(), args.end(), [](std::string_view a) { return a == "-h" || a == "--help"; });
}

CommandLine::CommandLine(std::string_view command, Args args, std::initializer_list<std::string_view> valued,
                         std::initializer_list<std::string_view> flags)
    : command_(command) {
  const auto among = [](std::initializer_list<std::string_view> list, std::string_view a) {
    return std::find(list.begin(), list.end(), a) != list.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (among(valued, a)) {
      if (i + 1 == args.size()) throw UsageError(fmt::format("{}: {} needs a value", command_, a));
      values_.emplace_back(a, args[++i]);
    } else if (among(flags, a)) {
      flags_.emplace_back(a);
    } else if (a.starts_with("-") && a != "-") {
      throw UsageError(fmt::format("{}: unknown option '{}'", command_, a));
    } else {
      positional_.emplace_back(a);
    }
  }
}

std::string CommandLine::value(std::string_view option) const {
  const auto all = values(option);
  return all.empty() ? std::string() : all.back();
}

std::vector<std::string> CommandLine::values(std::string_view option) const {
  std::vector<std::string> out;
  for (const auto& [name, value] : values_)
    if (name == option) out.push_back(value);
  return out;
}

bool CommandLine::flag(std::string_view option) const { return std::find(flags_.begin(), flags_.end(), option) != flags_.end(); }

std::string CommandLine::file() const {
  if (positional_.empty()) throw UsageError(fmt::format("{}: which .fuzzy file?", command_));
  if (positional_.size() > 1) throw UsageError(fmt::format("{}: unexpected argument '{}'", command_, positional_[1]));
  return positional_.front();
}

}  // namespace fuzzc
