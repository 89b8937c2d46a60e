#pragma once
// Helpers the tests share: load a model from text or from the repository.

#include <catch2/catch.hpp>

#include <string>

#include "fuzzy/dsl/parse.hpp"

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

}  // namespace test
