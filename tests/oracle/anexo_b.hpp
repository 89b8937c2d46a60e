#pragma once
// Test-only oracle: the inference of the thesis's Anexo B (Scilab), transcribed
// statement by statement. It uses neither the DSL nor the engine, so a test that
// compares them with it checks rules/segway.fuzzy against the thesis itself.

namespace oracle {

struct AnexoBInputs {
  double phi3;       // x(3,j)
  double phi3_dot;   // x(4,j)
  double vel_right;  // calfa(1,j) = x(5,j) - f(j) - h(j)
  double vel_left;   // calfa(2,j) = x(6,j) - f(j) + h(j)
  double curv;       // calfa(3,j) = x(5,j) - x(6,j) - 2*h(j)
};

struct AnexoBOutputs {
  double outputd;  // e_right
  double outpute;  // e_left
};

AnexoBOutputs anexo_b(const AnexoBInputs& in);

}  // namespace oracle
