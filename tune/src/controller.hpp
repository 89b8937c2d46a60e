#pragma once
// A candidate's controller: the evaluator of its program, wired to the vehicle.

#include <array>
#include <vector>

#include "fuzzy/engine/evaluator.hpp"
#include "fuzzy/plant/holding.hpp"
#include "fuzzy/tune/tuning.hpp"

namespace fuzzy::tune {

class Controller {
 public:
  Controller(SystemEvaluator evaluator, Wiring wiring)
      : evaluator_(std::move(evaluator)), wiring_(wiring), in_(evaluator_.input_count()), out_(evaluator_.output_count()) {}

  std::array<double, 2> operator()(const plant::WheelInputs& w) {
    const std::array<double, 5> signals{w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv};
    for (std::size_t i = 0; i < signals.size(); ++i) in_[wiring_.inputs[i]] = signals[i];
    evaluator_.evaluate(in_, out_);
    return {out_[wiring_.outputs[0]], out_[wiring_.outputs[1]]};
  }
  void batch(std::size_t n, const std::array<const double*, 5>& in, const std::array<double*, 2>& out) {
    for (std::size_t r = 0; r < n; ++r) {
      const auto e = (*this)({in[0][r], in[1][r], in[2][r], in[3][r], in[4][r]});
      out[0][r] = e[0];
      out[1][r] = e[1];
    }
  }

 private:
  SystemEvaluator evaluator_;
  Wiring wiring_;
  std::vector<double> in_, out_;
};

}  // namespace fuzzy::tune
