/* What c_evaluate.c exposes to the C++ tests. */
#ifndef FUZZC_TESTS_C_EVALUATE_H
#define FUZZC_TESTS_C_EVALUATE_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
void c_segway_evaluate(const double in[5], double out[2]);
void c_segway_float_evaluate(const float in[5], float out[2]);
void c_segway_evaluate_soa(const double* const in[5], double* const out[2], size_t n);
void c_segway_q15_evaluate(const double in[5], double out[2]);
void c_segway_q31_evaluate(const double in[5], double out[2]);
#ifdef __cplusplus
}
#endif
#endif
