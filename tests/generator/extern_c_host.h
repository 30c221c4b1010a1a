/* What extern_c_host.c offers the test: the PVTOL flat_bs law and plant at their defaults,
   called from C through the C++ generation's extern "C" entry points. */
#ifndef EXTERN_C_HOST_H
#define EXTERN_C_HOST_H
#ifdef __cplusplus
extern "C" {
#endif
void host_flat_bs(const double* state, double* input, double* ctrl, double* ctrl_dot);
void host_pvtol_rhs(const double* state, const double* input, double* state_dot);
#ifdef __cplusplus
}
#endif
#endif
