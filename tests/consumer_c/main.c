/* Reads phi3,phi3_dot,vel_right,vel_left,curv rows and prints them with the two
 * voltages in the format of `fuzzc eval` (each number the shortest text that
 * reads back to the same double), using only the generated C99 header. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "segway.h"

/* The shortest round-trip text, fixed or scientific whichever is shorter (fixed
 * on a tie), as C++'s std::to_chars writes it. */
static void shortest(double v, char* out, size_t size) {
  char scientific[40], fixed[400];
  int digits, exponent;
  if (v != v || v - v != 0) { /* NaN, ±inf */
    snprintf(out, size, "%g", v);
    return;
  }
  for (digits = 1; digits <= 17; ++digits) {
    snprintf(scientific, sizeof scientific, "%.*e", digits - 1, v);
    if (strtod(scientific, NULL) == v) break;
  }
  exponent = atoi(strchr(scientific, 'e') + 1);
  snprintf(fixed, sizeof fixed, "%.*f", digits - 1 - exponent > 0 ? digits - 1 - exponent : 0, v);
  snprintf(out, size, "%s", strlen(fixed) <= strlen(scientific) ? fixed : scientific);
}

int main(int argc, char** argv) {
  char line[1024], text[400];
  FILE* in;
  if (argc != 2 || !(in = fopen(argv[1], "r"))) return 2;
  if (!fgets(line, sizeof line, in) || strcmp(line, "phi3,phi3_dot,vel_right,vel_left,curv\n") != 0) return 1;
  printf("phi3,phi3_dot,vel_right,vel_left,curv,e_right,e_left\n");
  while (fgets(line, sizeof line, in)) {
    double x[5];
    char* cursor = line;
    int i;
    segway_inputs inputs;
    segway_outputs outputs;
    for (i = 0; i < 5; ++i) {
      x[i] = strtod(cursor, &cursor);
      ++cursor; /* the comma, or the newline */
    }
    inputs.phi3 = x[0];
    inputs.phi3_dot = x[1];
    inputs.vel_right = x[2];
    inputs.vel_left = x[3];
    inputs.curv = x[4];
    outputs = segway_evaluate(&inputs);
    for (i = 0; i < 5; ++i) {
      shortest(x[i], text, sizeof text);
      printf("%s,", text);
    }
    shortest(outputs.e_right, text, sizeof text);
    printf("%s,", text);
    shortest(outputs.e_left, text, sizeof text);
    printf("%s\n", text);
  }
  fclose(in);
  return 0;
}
