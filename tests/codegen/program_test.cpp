// The flat IR of the thesis's controller: what it shares.

#include "fuzzy/engine/program.hpp"

#include <catch2/catch.hpp>

#include "../support.hpp"

TEST_CASE("the IR computes each membership once and shares the rule minima", "[program]") {
  const auto program = fuzzy::compile_fuzzc(test::segway_system());
  CHECK(program.memberships.size() == 15);
  CHECK(program.rule_count == 162);
  // Rule by rule, 162 rules of 4 conditions take 3 minima each, and the 18
  // activations 162 - 18 maxima: 630 steps. Factoring and sharing must do far better.
  CHECK(program.steps.size() < 200);
  std::size_t rules = 0;
  for (const auto& output : program.outputs)
    for (const auto& term : output.terms) {
      rules += term.rules.size();
      CHECK(term.activation >= fuzzy::Program::first_membership);
    }
  CHECK(rules == 162);
}

TEST_CASE("steps only read slots computed before them", "[program]") {
  const auto program = fuzzy::compile_fuzzc(test::segway_system());
  for (std::size_t s = 0; s < program.steps.size(); ++s) {
    CHECK(program.steps[s].a < program.step_slot(s));
    CHECK(program.steps[s].b < program.step_slot(s));
  }
}
