/* The C99 headers compiled as C, behind plain functions the C++ tests call. */
#include "c_evaluate.h"

#include "segway.h"
#include "segway_float.h"

void c_segway_evaluate(const double in[5], double out[2]) {
  const segway_inputs x = {in[0], in[1], in[2], in[3], in[4]};
  const segway_outputs y = segway_evaluate(&x);
  out[0] = y.e_right;
  out[1] = y.e_left;
}

void c_segway_float_evaluate(const float in[5], float out[2]) {
  const segway_float_inputs x = {in[0], in[1], in[2], in[3], in[4]};
  const segway_float_outputs y = segway_float_evaluate(&x);
  out[0] = y.e_right;
  out[1] = y.e_left;
}

void c_segway_evaluate_soa(const double* const in[5], double* const out[2], size_t n) {
  const segway_input_arrays x = {in[0], in[1], in[2], in[3], in[4]};
  const segway_output_arrays y = {out[0], out[1]};
  segway_evaluate_soa(&x, &y, n);
}
