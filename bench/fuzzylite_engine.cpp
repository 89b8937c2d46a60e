#include "fuzzylite_engine.hpp"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

namespace bench {
namespace {

fl::Term* term_of(const fuzzy::InputTerm& t) {
  const auto& p = t.breakpoints;
  const std::string_view shape = fuzzy::shape_specs[t.shape].keyword;
  if (shape == "triangle") return new fl::Triangle(t.name, p[0], p[1], p[2]);
  if (shape == "trapezoid") return new fl::Trapezoid(t.name, p[0], p[1], p[2], p[3]);
  if (shape == "shoulder_left") return new fl::Ramp(t.name, p[1], p[0]);  // a decreasing ramp: 0 at start, 1 at end
  if (shape == "shoulder_right") return new fl::Ramp(t.name, p[0], p[1]);
  throw std::invalid_argument(fmt::format("no fuzzylite term for shape '{}'", shape));
}

}  // namespace

FuzzyliteEngine::FuzzyliteEngine(const fuzzy::Model& model) : engine_(std::make_unique<fl::Engine>()) {
  // fuzzylite compares with a tolerance, 1e-6 by default: a vertex is hit when
  // |x - b| < 1e-6, which on phi3 (L = 0.011) shifts a membership by up to 1e-4
  // and the voltage by millivolts. A tolerance far below the data's scale
  // makes it compute the thesis's arithmetic; it does not change its speed.
  fl::fuzzylite::setMachEps(1e-14);
  const auto& ops = model.operators;
  if (fuzzy::conjunction_specs[ops.conjunction].keyword != "min" || fuzzy::aggregation_specs[ops.aggregation].keyword != "max" ||
      fuzzy::defuzzifier_specs[ops.defuzzifier].keyword != "weighted_average")
    throw std::invalid_argument("the fuzzylite bridge takes min, max and weighted_average only");
  engine_->setName(model.system);
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const auto& v : model.inputs) {
    auto* in = new fl::InputVariable(v.name, -inf, inf);
    in->setLockValueInRange(false);
    for (const auto& t : v.terms) in->addTerm(term_of(t));
    engine_->addInputVariable(in);
    inputs_.push_back(in);
  }
  auto* rules = new fl::RuleBlock("rules");
  rules->setConjunction(new fl::Minimum);
  rules->setDisjunction(new fl::Maximum);
  rules->setImplication(new fl::Minimum);  // unused by Takagi–Sugeno; fuzzylite wants one set
  rules->setActivation(new fl::General);
  for (std::size_t o = 0; o < model.outputs.size(); ++o) {
    const auto& v = model.outputs[o];
    auto* out = new fl::OutputVariable(v.name, -inf, inf);
    out->setLockValueInRange(false);
    out->setDefaultValue(v.default_value);
    out->setAggregation(fl::null);
    out->setDefuzzifier(new fl::WeightedAverage("TakagiSugeno"));
    for (const auto& t : v.terms) out->addTerm(new fl::Constant(t.name, t.value));
    engine_->addOutputVariable(out);
    outputs_.push_back(out);
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      std::string antecedent;
      for (const auto& rule : model.rules) {
        if (rule.output != o || rule.term != t) continue;
        std::string conjunction;
        for (std::size_t i = 0; i < rule.conditions.size(); ++i)
          if (rule.conditions[i] != fuzzy::any_term)
            conjunction += fmt::format("{}{} is {}", conjunction.empty() ? "" : " and ", model.inputs[i].name,
                                       model.inputs[i].terms[rule.conditions[i]].name);
        antecedent += fmt::format("{}({})", antecedent.empty() ? "" : " or ", conjunction);
      }
      if (!antecedent.empty()) rules->addRule(fl::Rule::parse(fmt::format("if {} then {} is {}", antecedent, v.name, v.terms[t].name), engine_.get()));
    }
  }
  engine_->addRuleBlock(rules);
  std::string status;
  if (!engine_->isReady(&status)) throw std::runtime_error("fuzzylite engine not ready: " + status);
}

void FuzzyliteEngine::process(std::span<const double> inputs, std::span<double> outputs) {
  for (std::size_t i = 0; i < inputs_.size(); ++i) inputs_[i]->setValue(inputs[i]);
  engine_->process();
  for (std::size_t o = 0; o < outputs_.size(); ++o) outputs[o] = outputs_[o]->getValue();
}

}  // namespace bench
