#pragma once
// The headers `fuzzc compile` wrote at build time for fuzzylite's shipped
// examples (tests/conformance/CMakeLists.txt), each behind the same small
// interface so that one test can run all of them.

#include <cstddef>
#include <map>
#include <memory>
#include <string>

namespace conformance {

/// One generated header, its namespace's entry points over arrays of doubles.
class HeaderRunner {
 public:
  [[nodiscard]] virtual std::size_t inputs() const = 0;
  [[nodiscard]] virtual std::size_t outputs() const = 0;
  /// evaluate(const Inputs&, State&) on one stream, whose State the runner keeps.
  virtual void evaluate(const double* x, double* y) = 0;
  /// The structure-of-arrays batch on n independent streams, each from a new State.
  virtual void batch(const double* const* x, double* const* y, std::size_t n) = 0;
  virtual ~HeaderRunner() = default;
};

using RunnerFactory = std::unique_ptr<HeaderRunner> (*)();

/// Keyed by the example's path under fuzzylite's examples folder ("mamdani/Laundry.fll").
std::map<std::string, RunnerFactory>& header_runners();

struct RegisterHeader {
  RegisterHeader(const char* example, RunnerFactory factory) { header_runners()[example] = factory; }
};

}  // namespace conformance
