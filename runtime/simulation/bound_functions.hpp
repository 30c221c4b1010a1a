// Generated functions with their parameter vectors bound, in ClosedLoop's calling convention
// (simulation/closed_loop.hpp). The function pointer types are those of the generated law table
// (law_table.hpp), spelled out here so that the runtime needs no generated header.
#pragma once

namespace lawsim {

using PlantRhsPtr = void (*)(const double* state, const double* input, const double* params, double* state_dot);
using LawEvalPtr = void (*)(const double* state, const double* ctrl, const double* params, double* input,
                            double* ctrl_dot);

struct BoundPlant {
  PlantRhsPtr rhs;
  const double* params;  // must outlive the loop
  void operator()(const double* x, const double* u, double* x_dot) const { rhs(x, u, params, x_dot); }
};

struct BoundLaw {
  LawEvalPtr eval;
  const double* params;  // must outlive the loop
  void operator()(const double* x, const double* c, double* u, double* c_dot) const { eval(x, c, params, u, c_dot); }
};

}  // namespace lawsim
