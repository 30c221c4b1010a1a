/* A C99 host of the C++ generation: it declares the extern "C" entry points it calls (the
   signatures of the C99 generation's double functions) and knows nothing of C++. */
#include "extern_c_host.h"

void lawgen_generated_pvtol_rhs(const double* state, const double* input, const double* params, double* state_dot);
void lawgen_generated_pvtol_flat_bs_eval(const double* state, const double* ctrl, const double* params, double* input,
                                         double* ctrl_dot);
void lawgen_generated_pvtol_flat_bs_ctrl_init(const double* params, double* ctrl);
void lawgen_generated_pvtol_flat_bs_param_defaults(double* params);

void host_flat_bs(const double* state, double* input, double* ctrl, double* ctrl_dot) {
  double params[13];
  lawgen_generated_pvtol_flat_bs_param_defaults(params);
  lawgen_generated_pvtol_flat_bs_ctrl_init(params, ctrl);
  lawgen_generated_pvtol_flat_bs_eval(state, ctrl, params, input, ctrl_dot);
}

void host_pvtol_rhs(const double* state, const double* input, double* state_dot) {
  double params[13];
  lawgen_generated_pvtol_flat_bs_param_defaults(params); /* the plant's come first */
  lawgen_generated_pvtol_rhs(state, input, params, state_dot);
}
