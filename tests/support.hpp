#pragma once
// Helpers the tests share: load a system from text or from the repository.

#include <catch2/catch.hpp>

#include <span>
#include <string>
#include <vector>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/inference.hpp"

namespace test {

/// Loads .fuzzy text that must be valid; fails the test with the diagnostics otherwise.
inline fuzzy::System system_from(const std::string& text, const std::string& name = "test.fuzzy") {
  const fuzzy::dsl::Source source{name, text};
  fuzzy::dsl::Diagnostics diagnostics;
  auto system = fuzzy::dsl::load_system(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(system.has_value());
  return std::move(*system);
}

inline std::string repository_path(const std::string& relative) { return std::string(FUZZC_SOURCE_DIR) + "/" + relative; }

inline fuzzy::System segway_system() {
  const auto source = fuzzy::dsl::read_source(repository_path("rules/segway.fuzzy"));
  return system_from(source.text, source.name);
}

/// The reference interpreter on a system, evaluated point by point on one state.
class Reference {
 public:
  explicit Reference(fuzzy::System system) : system_(std::move(system)), state_(fuzzy::initial_state(system_)) {}
  /// The outputs at `x`; `trace()` holds every intermediate value until the next call.
  const std::vector<double>& operator()(std::span<const double> x) {
    fuzzy::evaluate(system_, x, state_, trace_);
    return trace_.outputs;
  }
  [[nodiscard]] const fuzzy::SystemTrace& trace() const noexcept { return trace_; }
  [[nodiscard]] const fuzzy::System& system() const noexcept { return system_; }

 private:
  fuzzy::System system_;
  fuzzy::SystemState state_;
  fuzzy::SystemTrace trace_;
};

}  // namespace test
