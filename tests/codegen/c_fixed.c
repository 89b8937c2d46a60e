/* The fixed-point C headers behind plain functions the C++ tests call: real
 * inputs in, through the Q formats, real outputs out. */
#include "c_evaluate.h"

#include "segway_q15.h"
#include "segway_q31.h"

void c_segway_q15_evaluate(const double in[5], double out[2]) {
  const segway_q15_real_inputs real = {in[0], in[1], in[2], in[3], in[4]};
  const segway_q15_inputs q = segway_q15_inputs_from_real(&real);
  const segway_q15_outputs y = segway_q15_evaluate(&q);
  const segway_q15_real_outputs r = segway_q15_outputs_to_real(&y);
  out[0] = r.e_right;
  out[1] = r.e_left;
}

void c_segway_q31_evaluate(const double in[5], double out[2]) {
  const segway_q31_real_inputs real = {in[0], in[1], in[2], in[3], in[4]};
  const segway_q31_inputs q = segway_q31_inputs_from_real(&real);
  const segway_q31_outputs y = segway_q31_evaluate(&q);
  const segway_q31_real_outputs r = segway_q31_outputs_to_real(&y);
  out[0] = r.e_right;
  out[1] = r.e_left;
}
