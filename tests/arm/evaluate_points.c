/* Evaluates the golden points with a generated C header (HEADER, prefix NS)
 * and prints each output's bits in hex, one point per line. The same source
 * runs on the emulated board (startup.c provides put) and on the host
 * (host_put.c), so the two outputs can be compared byte for byte. With
 * ONE_POINT only the first point is evaluated (for counting instructions);
 * with FIXED the header is a fixed-point one and the points go through its
 * NS_inputs_from_real. */
#include HEADER
#include "points.h"

#define JOIN_(a, b) a##b
#define JOIN(a, b) JOIN_(a, b)
#define NAME(suffix) JOIN(NS, suffix)

void put(const char* text);

/* The evaluation alone, not inlined, so its code can be found and counted. */
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out);
__attribute__((noinline)) void evaluate_one(const NAME(_inputs) * in, NAME(_outputs) * out) { *out = NAME(_evaluate)(in); }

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

int main(void) {
  size_t k, count = sizeof points / sizeof points[0];
#if defined(ONE_POINT)
  count = 1;
#endif
  for (k = 0; k < count; ++k) {
    NAME(_inputs) in;
    NAME(_outputs) out;
#if defined(FIXED)
    const NAME(_real_inputs) real = {points[k][0], points[k][1], points[k][2], points[k][3], points[k][4]};
    in = NAME(_inputs_from_real)(&real);
#else
    in.phi3 = (NAME(_scalar))points[k][0];
    in.phi3_dot = (NAME(_scalar))points[k][1];
    in.vel_right = (NAME(_scalar))points[k][2];
    in.vel_left = (NAME(_scalar))points[k][3];
    in.curv = (NAME(_scalar))points[k][4];
#endif
    evaluate_one(&in, &out);
    put_bits((const unsigned char*)&out.e_right, (int)sizeof out.e_right);
    put(",");
    put_bits((const unsigned char*)&out.e_left, (int)sizeof out.e_left);
    put("\n");
  }
  return 0;
}
