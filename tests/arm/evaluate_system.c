/* Evaluates POINTS (points_<id>.h: a system's points, written by example_points.cpp)
 * with the C99 header of one of fuzzylite's or Octave's examples (HEADER,
 * prefix NS, STATE its NS_HAS_STATE macro) in one stream, and prints each
 * output's bits in hex, one point per line, as evaluate_points.c does for the
 * thesis's; a fixed-point header's (FIXED 1) inputs through its own conversion
 * from real values. The same source runs on the board and on the host. */
#include <string.h>

#include HEADER
#include POINTS

#define JOIN_(a, b) a##b
#define JOIN(a, b) JOIN_(a, b)
#define NAME(suffix) JOIN(NS, suffix)

enum { inputs = sizeof(NAME(_inputs)) / sizeof(NAME(_scalar)), outputs = sizeof(NAME(_outputs)) / sizeof(NAME(_scalar)) };

void put(const char* text);

static void put_bits(const unsigned char* bytes, int size) {
  char text[17];
  int i;
  for (i = 0; i < size; ++i) { /* most significant byte first (little-endian targets and hosts) */
    const unsigned high = bytes[size - 1 - i] >> 4, low = bytes[size - 1 - i] & 15u;
    text[2 * i] = (char)(high < 10 ? '0' + high : 'a' + high - 10);
    text[2 * i + 1] = (char)(low < 10 ? '0' + low : 'a' + low - 10);
  }
  text[2 * size] = 0;
  put(text);
}

/* The evaluation alone, not inlined, so that its code can be measured. */
#if STATE
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out, NAME(_state) * state);
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out, NAME(_state) * state) { *out = NAME(_evaluate)(in, state); }
#else
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out);
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out) { *out = NAME(_evaluate)(in); }
#endif

int main(void) {
  size_t k, i;
#if STATE
  NAME(_state) state = NAME(_initial_state)();
#endif
  for (k = 0; k < sizeof points / sizeof points[0]; ++k) {
    NAME(_scalar) values[inputs], results[outputs];
    NAME(_inputs) in;
    NAME(_outputs) out;
#if FIXED
    NAME(_real_inputs) real;
    memcpy(&real, points[k], sizeof real);
    in = NAME(_inputs_from_real)(&real);
    (void)values;
#else
    for (i = 0; i < inputs; ++i) values[i] = (NAME(_scalar))points[k][i];
    memcpy(&in, values, sizeof in);
#endif
#if STATE
    evaluate_one(&in, &out, &state);
#else
    evaluate_one(&in, &out);
#endif
    memcpy(results, &out, sizeof out);
    for (i = 0; i < outputs; ++i) {
      put_bits((const unsigned char*)&results[i], (int)sizeof results[i]);
      put(i + 1 < outputs ? "," : "\n");
    }
  }
  return 0;
}
