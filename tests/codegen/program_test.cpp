// The one IR and its passes: what lowering writes, what each pass changes, and
// where a pass's condition keeps it from changing anything.

#include "fuzzy/engine/fuzzc_form.hpp"
#include "fuzzy/engine/system_program.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <random>
#include <string>

#include "../support.hpp"

namespace {

using Op = fuzzy::SystemProgram::Op;

std::size_t count(const fuzzy::SystemProgram& p, Op op) {
  std::size_t n = 0;
  for (const auto& k : p.code) n += k.op == op;
  return n;
}

const fuzzy::Pass& pass_named(std::string_view name) {
  for (const fuzzy::Pass& pass : fuzzy::passes())
    if (pass.name == name) return pass;
  FAIL("no pass " << name);
  return fuzzy::passes().front();
}

/// Every slot an instruction reads was computed before it.
void check_order(const fuzzy::SystemProgram& p) {
  for (std::size_t s = 0; s < p.code.size(); ++s) {
    const auto& k = p.code[s];
    if (k.op == Op::tnorm || k.op == Op::snorm || k.op == Op::add || k.op == Op::multiply || k.op == Op::divide) {
      CHECK(k.a < s);
      CHECK(k.b < s);
    }
  }
}

}  // namespace

TEST_CASE("lowering the thesis's controller folds each rule in input order and each activation in file order", "[program]") {
  const fuzzy::SystemProgram lowered = fuzzy::lower(test::segway_system());
  CHECK(lowered.rule_count == 162);
  CHECK(count(lowered, Op::membership) == 15);
  // 162 rules of 4 to 5 tests, folded (with repeated prefixes shared), and 144 maxima joining
  // the 18 output terms' rules: some hundreds of steps before factoring.
  CHECK(count(lowered, Op::tnorm) + count(lowered, Op::snorm) > 300);
  check_order(lowered);
}

TEST_CASE("factor_lattice: the thesis's activations in few shared steps, the same bits", "[program]") {
  const fuzzy::System system = test::segway_system();
  const fuzzy::SystemProgram lowered = fuzzy::lower(system);
  const fuzzy::SystemProgram factored = pass_named("factor_lattice").run(lowered);
  CHECK(count(factored, Op::tnorm) + count(factored, Op::snorm) == 174);  // tests/golden/segway.ir
  CHECK(count(factored, Op::membership) == 15);
  check_order(factored);
  const fuzzy::FuzzcForm form = fuzzy::fuzzc_form(factored);
  CHECK(form.steps.size() == 174);
  std::size_t rules = 0;
  for (const auto& output : form.outputs)
    for (const auto& term : output.terms) {
      rules += term.rules.size();
      CHECK(term.activation >= fuzzy::FuzzcForm::first_membership);
    }
  CHECK(rules == 162);

  fuzzy::ProgramState a = fuzzy::initial_state(lowered), b = fuzzy::initial_state(factored);
  std::vector<double> slots;
  std::mt19937_64 rng(3);
  for (int n = 0; n < 20'000; ++n) {
    std::vector<double> x;
    for (const auto& in : system.inputs) x.push_back(std::uniform_real_distribution<double>(1.5 * in.terms.front().parameters.front(), 1.5 * in.terms.back().parameters.back())(rng));
    fuzzy::evaluate(lowered, x, a, slots);
    fuzzy::evaluate(factored, x, b, slots);
    for (std::size_t o = 0; o < a.values.size(); ++o) REQUIRE(std::bit_cast<std::uint64_t>(a.values[o]) == std::bit_cast<std::uint64_t>(b.values[o]));
  }
}

TEST_CASE("factor_lattice changes nothing where its condition does not hold", "[program]") {
  const auto [file, why] = GENERATE(table<std::string, std::string>({
      // A membership of fuzzylite may be NaN, and min(NaN, x) depends on the order.
      {"/usr/share/doc/fuzzylite/examples/mamdani/SimpleDimmer.fll", "fuzzylite's Minimum and Maximum"},
      {"/usr/share/doc/fuzzylite/examples/takagi-sugeno/octave/linear_tip_calculator.fll", "fuzzylite's rules"},
      // A product rounds: factoring would change the bits.
      {"prod", "fuzzc's prod conjunction"},
  }));
  INFO(why);
  const fuzzy::System system =
      file == "prod" ? test::system_from("system s\ninput a { L = shoulder_left(0, 1)  H = shoulder_right(0, 1) }\n"
                                         "input b { L = shoulder_left(0, 1)  H = shoulder_right(0, 1) }\noutput y { N = -1  P = 1 }\n"
                                         "conjunction prod\nif a is L and b is L then y is N\nif a is L and b is H then y is N\n"
                                         "if a is H then y is P\n")
                     : test::system_from(fuzzy::dsl::read_source(file).text, file);
  const fuzzy::SystemProgram lowered = fuzzy::lower(system);
  CHECK(fuzzy::dump(pass_named("factor_lattice").run(lowered)) == fuzzy::dump(lowered));
}
