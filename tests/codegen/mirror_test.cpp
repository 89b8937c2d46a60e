// Mirrored outputs: when one output computes another's function of other
// memberships, a header may run both in the lanes of one vector.

#include "fuzzy/engine/mirror.hpp"
#include "fuzzy/engine/fuzzc_form.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "../support.hpp"

namespace {

std::optional<fuzzy::MirroredOutputs> mirror_of(const std::string& text) { return fuzzy::find_mirrored_outputs(fuzzy::fuzzc_form(fuzzy::compile(test::system_from(text)))); }

/// The membership slot of `input`'s term `term`.
fuzzy::FuzzcForm::Slot slot_of(const fuzzy::FuzzcForm& p, const std::string& input, const std::string& term) {
  for (std::size_t m = 0; m < p.memberships.size(); ++m)
    if (p.inputs[p.memberships[m].input].name == input && p.memberships[m].term == term) return fuzzy::FuzzcForm::membership_slot(m);
  FAIL("no membership " << input << " is " << term);
  return 0;
}

// Two wheels: each reads the shared tilt and its own speed, and the turn with
// its sets in the other order.
std::string wheels(const std::string& conjunction, const std::string& left_values, const std::string& rules) {
  return R"(system wheels
input tilt { N = shoulder_left(-1, 0)  Z = triangle(-1, 0, 1)  P = shoulder_right(0, 1) }
input right { N = shoulder_left(-1, 0)  Z = triangle(-1, 0, 1)  P = shoulder_right(0, 1) }
input left { N = shoulder_left(-2, 0)  Z = triangle(-2, 0, 2)  P = shoulder_right(0, 2) }
input turn { N = shoulder_left(-1, 0)  Z = triangle(-1, 0, 1)  P = shoulder_right(0, 1) }
output u_right { NS = -1  Z = 0  PS = 1 }
output u_left { )" + left_values + R"( }
conjunction )" + conjunction + "\n" + rules;
}

// The left wheel's rules are the right's with right -> left and turn N <-> P,
// written in another order and grouped otherwise (so factored otherwise).
const std::string mirrored_rules = R"(
if tilt is N and right is N then u_right is NS
if tilt is N and turn is N then u_right is NS
if tilt is Z and right is Z and turn is Z then u_right is Z
if tilt is P then u_right is PS
if right is P then u_right is PS
if turn is P and tilt is Z then u_right is PS
if turn is P and tilt is N then u_left is NS
if left is N and tilt is N then u_left is NS
if tilt is Z and turn is Z and left is Z then u_left is Z
if left is P then u_left is PS
if tilt is P then u_left is PS
if tilt is Z and turn is N then u_left is PS
)";

}  // namespace

TEST_CASE("the thesis's wheels are mirrored: vel_right for vel_left, the curvature's N and P swapped", "[mirror]") {
  const auto program = fuzzy::fuzzc_form(fuzzy::compile(test::segway_system()));
  const auto mirror = fuzzy::find_mirrored_outputs(program);
  REQUIRE(mirror);
  CHECK(program.outputs[mirror->first].name == "e_right");
  CHECK(program.outputs[mirror->second].name == "e_left");
  const auto partner = [&](const std::string& input, const std::string& term) { return mirror->partner[slot_of(program, input, term)]; };
  for (const std::string term : {"N", "Z", "P"}) {
    CHECK(partner("phi3", term) == slot_of(program, "phi3", term));
    CHECK(partner("phi3_dot", term) == slot_of(program, "phi3_dot", term));
    CHECK(partner("vel_right", term) == slot_of(program, "vel_left", term));
  }
  CHECK(partner("curv", "N") == slot_of(program, "curv", "P"));
  CHECK(partner("curv", "Z") == slot_of(program, "curv", "Z"));
  CHECK(partner("curv", "P") == slot_of(program, "curv", "N"));
}

TEST_CASE("a mirror is found whatever each output's rules' order and factoring", "[mirror]") {
  const auto mirror = mirror_of(wheels("min", "NS = -1  Z = 0  PS = 1", mirrored_rules));
  REQUIRE(mirror);
  CHECK(mirror->first == 0);
  CHECK(mirror->second == 1);
}

TEST_CASE("no mirror where the outputs differ in one rule, a value, or rounding depends on order", "[mirror]") {
  const std::string one_rule_more = mirrored_rules + "if tilt is P and left is N then u_left is Z\n";
  const auto [why, text] = GENERATE_REF(table<std::string, std::string>({
      {"one rule more for the left wheel", wheels("min", "NS = -1  Z = 0  PS = 1", one_rule_more)},
      {"another value for a term", wheels("min", "NS = -1  Z = 0  PS = 2", mirrored_rules)},
      {"the terms in another order", wheels("min", "NS = -1  PS = 1  Z = 0", mirrored_rules)},
      {"a product for 'and'", wheels("prod", "NS = -1  Z = 0  PS = 1", mirrored_rules)},
  }));
  INFO(why);
  CHECK_FALSE(mirror_of(text));
}
