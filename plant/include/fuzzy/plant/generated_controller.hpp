#pragma once
// A header that fuzzc generates from a vehicle controller (reading phi3,
// phi3_dot, vel_right, vel_left, curv; setting e_right, e_left) as the
// loops' controllers. Templates on the header's types, found by ADL, so this
// file needs no generated header itself:
//   generated_voltages<segway::Inputs>           WheelInputs -> voltages
//   generated_batch<segway::InputArrays, segway::OutputArrays>()   BatchFuzzyController

#include <array>
#include <cstddef>

#include "fuzzy/plant/closed_loop.hpp"

namespace fuzzy::plant {

template <class Inputs>
std::array<double, 2> generated_voltages(const WheelInputs& w) {
  const auto out = evaluate(Inputs{w.phi3, w.phi3_dot, w.vel_right, w.vel_left, w.curv});
  return {out.e_right, out.e_left};
}

/// The header's structure-of-arrays form over n states at once.
template <class InputArrays, class OutputArrays>
BatchFuzzyController generated_batch() {
  return [](std::size_t n, const std::array<const double*, 5>& in, const std::array<double*, 2>& out) {
    evaluate(InputArrays{in[0], in[1], in[2], in[3], in[4]}, OutputArrays{out[0], out[1]}, n);
  };
}

}  // namespace fuzzy::plant
