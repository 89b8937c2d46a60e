#pragma once
// Helpers the tests share: load a model from text or from the repository.

#include <catch2/catch.hpp>

#include <span>
#include <string>
#include <vector>

#include "fuzzy/dsl/parse.hpp"
#include "fuzzy/engine/inference.hpp"

namespace test {

/// Loads .fuzzy text that must be valid; fails the test with the diagnostics otherwise.
inline fuzzy::Model model_from(const std::string& text, const std::string& name = "test.fuzzy") {
  const fuzzy::dsl::Source source{name, text};
  fuzzy::dsl::Diagnostics diagnostics;
  auto model = fuzzy::dsl::load(source, diagnostics);
  INFO(fuzzy::dsl::format(source, diagnostics));
  REQUIRE(model.has_value());
  return std::move(*model);
}

inline std::string repository_path(const std::string& relative) { return std::string(FUZZC_SOURCE_DIR) + "/" + relative; }

inline fuzzy::Model segway_model() {
  const auto source = fuzzy::dsl::read_source(repository_path("rules/segway.fuzzy"));
  return model_from(source.text, source.name);
}

/// The reference interpreter on a .fuzzy model: its System in fuzzc's
/// semantics (fuzzy::to_system), converted once and evaluated per point.
class Reference {
 public:
  explicit Reference(const fuzzy::Model& model) : system_(fuzzy::to_system(model)), state_(fuzzy::initial_state(system_)) {}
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
