#pragma once
// What every fuzzc subcommand shares: exit codes, usage errors, and loading a
// .fuzzy file with its diagnostics printed to stderr.

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/fuzzc_semantics.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzc {

inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 1;  ///< the .fuzzy file or a data file is wrong
inline constexpr int exit_usage = 2;      ///< the command line is wrong
inline constexpr int exit_internal = 3;   ///< a bug of fuzzc's; nothing was written

/// A command line fuzzc cannot act on; main prints it with a pointer to --help.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bad input already reported to stderr.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Args = std::span<const std::string_view>;

/// Whether stderr is a terminal that wants GCC's colours (NO_COLOR respected).
bool colour_stderr();

/// Reads `path`; when it cannot, prints why and returns nothing.
std::optional<fuzzy::dsl::Source> read_or_report(const std::string& path);

/// Prints every diagnostic to stderr.
void report(const fuzzy::dsl::Source& source, const fuzzy::dsl::Diagnostics& diagnostics);

/// Prints `message` as an error at `origin` ("file:line", as a System's parts
/// record where they were read, or "file:line:column"), with that line of the
/// file and a caret under the column or else its first word; just
/// "file: error: ..." when the origin has no line.
void report_at_origin(const std::string& origin, const std::string& fallback_file, const std::string& message);

/// Reads any file as a System (fuzzy::dsl::load_system), printing every diagnostic;
/// throws InputError when there was an error. With `warnings`, also appends
/// there every warning `fuzzc check` gives (without colour).
fuzzy::System load_system(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// fuzzy::write_atomically, printing why it failed: exit_ok, or exit_bad_input after the message.
int write_or_report(const std::string& path, const std::string& text);

/// True for -h / --help.
bool wants_help(Args args);

/// One subcommand's command line, read against the options it takes: those
/// followed by a value (repeatable) and flags. Unknown options and options
/// missing their value throw UsageError naming the command.
class CommandLine {
 public:
  CommandLine(std::string_view command, Args args, std::initializer_list<std::string_view> valued,
              std::initializer_list<std::string_view> flags = {});
  /// The option's last value, "" when it was not given.
  [[nodiscard]] std::string value(std::string_view option) const;
  [[nodiscard]] std::vector<std::string> values(std::string_view option) const;
  [[nodiscard]] bool flag(std::string_view option) const;
  [[nodiscard]] const std::vector<std::string>& positional() const noexcept { return positional_; }
  /// The one .fuzzy file the command works on.
  [[nodiscard]] std::string file() const;

 private:
  std::string command_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

/// The values of `--set INPUT=VALUE` (nan and inf accepted), one per input
/// named `names` of the system `system` in declaration order, NaN where none
/// was given. Throws UsageError naming `command` for a malformed setting or a
/// name that is not an input.
[[nodiscard]] std::vector<double> input_settings(const std::vector<std::string>& names, std::string_view system, const CommandLine& line,
                                                 std::string_view command);
/// input_settings, requiring every input to be set.
[[nodiscard]] std::vector<double> every_input(const std::vector<std::string>& names, std::string_view system, const CommandLine& line,
                                              std::string_view command);

/// The value an input is held at in a surface when none is given: 0, or the
/// middle of where its terms matter (fuzzy::plot::input_span) when 0 lies outside.
[[nodiscard]] double held_value(const fuzzy::System& system, const fuzzy::SystemInput& input);

/// --resolution N (samples along each axis of a surface, 2 .. 4001), `fallback` when not given.
[[nodiscard]] std::size_t resolution_option(const CommandLine& line, std::string_view command, std::size_t fallback);

// Each subcommand: its entry point and its --help text (main prints it).
extern const std::string_view check_help, compile_help, eval_help, explain_help, export_help, fmt_help, import_help, ir_help, plot_help,
    report_help, table_help, tune_help;
int run_check(Args args);
int run_eval(Args args);
int run_export(Args args);
int run_explain(Args args);
int run_fmt(Args args);
int run_import(Args args);
int run_table(Args args);
int run_compile(Args args);
int run_ir(Args args);
int run_plot(Args args);
int run_report(Args args);
int run_tune(Args args);

}  // namespace fuzzc
