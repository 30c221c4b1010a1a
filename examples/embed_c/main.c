/* SPDX-License-Identifier: MIT
 *
 * The PVTOL flat_bs law (backstepping on the flat outputs) in a fixed-rate loop, as firmware
 * runs it: every 1 ms the law is sampled once and its outputs are held (zero-order hold) while
 * the plant is integrated to the next sample. Plain C99 on the generated headers of
 * generated/c99 (lawgen generate --lang c99); nothing else but <math.h> and <stdio.h>.
 *
 *   embed_c [T_END] [--csv]     T_END in seconds (default 5); --csv prints a row every 10 ms
 *
 * Prints the final time, state, input and controller state as one CSV row under a header.
 * `lawsim --law pvtol.flat_bs --method sampled:1000 --ic 1,0,1,0,0,0 --t-end 5` simulates the
 * same loop (README.md).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pvtol/laws/flat_bs.h"
#include "pvtol/plant.h"

enum {
  NX = LAWGEN_GENERATED_PVTOL_NUM_STATES,
  NU = LAWGEN_GENERATED_PVTOL_NUM_INPUTS,
  NP_PLANT = LAWGEN_GENERATED_PVTOL_NUM_PARAMS,
  NC = LAWGEN_GENERATED_PVTOL_FLAT_BS_NUM_CTRL_STATES,
  NP_LAW = LAWGEN_GENERATED_PVTOL_FLAT_BS_NUM_PARAMS,
  RATE_HZ = 1000,
  SUBSTEPS = 4 /* RK4 steps of the plant per sample */
};

/* One classic RK4 step of the plant with the input held. */
static void rk4_step(double* x, const double* u, const double* p, double h) {
  double k1[NX], k2[NX], k3[NX], k4[NX], tmp[NX];
  int i;
  lawgen_generated_pvtol_rhs(x, u, p, k1);
  for (i = 0; i < NX; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  lawgen_generated_pvtol_rhs(tmp, u, p, k2);
  for (i = 0; i < NX; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  lawgen_generated_pvtol_rhs(tmp, u, p, k3);
  for (i = 0; i < NX; ++i) tmp[i] = x[i] + h * k3[i];
  lawgen_generated_pvtol_rhs(tmp, u, p, k4);
  for (i = 0; i < NX; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static void print_header(void) {
  static const char* const states[] = LAWGEN_GENERATED_PVTOL_STATE_NAMES;
  static const char* const inputs[] = LAWGEN_GENERATED_PVTOL_INPUT_NAMES;
  static const char* const ctrls[] = LAWGEN_GENERATED_PVTOL_FLAT_BS_CTRL_NAMES;
  int i;
  printf("t");
  for (i = 0; i < NX; ++i) printf(",%s", states[i]);
  for (i = 0; i < NU; ++i) printf(",%s", inputs[i]);
  for (i = 0; i < NC; ++i) printf(",%s", ctrls[i]);
  printf("\n");
}

static void print_row(double t, const double* x, const double* u, const double* c) {
  int i;
  printf("%.17g", t);
  for (i = 0; i < NX; ++i) printf(",%.17g", x[i]);
  for (i = 0; i < NU; ++i) printf(",%.17g", u[i]);
  for (i = 0; i < NC; ++i) printf(",%.17g", c[i]);
  printf("\n");
}

int main(int argc, char** argv) {
  const double ts = 1.0 / RATE_HZ;
  double t_end = 5.0;
  int csv = 0, i;
  long k, samples;
  double law_params[NP_LAW], plant_params[NP_PLANT];
  double x[NX] = {0}, u[NU] = {0}, c[NC], c_dot[NC];

  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--csv") == 0) {
      csv = 1;
    } else {
      char* end = NULL;
      t_end = strtod(argv[i], &end);
      if (*end != '\0' || !(t_end > 0.0)) {
        fprintf(stderr, "usage: %s [T_END > 0] [--csv]\n", argv[0]);
        return 2;
      }
    }
  }

  /* The law's parameters are the plant's (in the plant's order) followed by its own gains; the
     plant here is the one the law was designed for, with the same values. */
  lawgen_generated_pvtol_flat_bs_param_defaults(law_params);
  for (i = 0; i < NP_PLANT; ++i) plant_params[i] = law_params[i];

  /* Start 1 m off the hover point in x and in y, at rest, level. */
  x[LAWGEN_GENERATED_PVTOL_STATE_X] = 1.0;
  x[LAWGEN_GENERATED_PVTOL_STATE_Y] = 1.0;
  lawgen_generated_pvtol_flat_bs_ctrl_init(law_params, c);

  if (csv) print_header();
  samples = (long)(t_end * RATE_HZ + 0.5);
  for (k = 0; k < samples; ++k) {
    /* Sample: the law once; then hold u and ctrl_dot for one period. */
    lawgen_generated_pvtol_flat_bs_eval(x, c, law_params, u, c_dot);
    if (csv && k % 10 == 0) print_row((double)k * ts, x, u, c);
    for (i = 0; i < SUBSTEPS; ++i) rk4_step(x, u, plant_params, ts / SUBSTEPS);
    /* The law's own state is the caller's to integrate: ctrl_dot is held, so this is exact. */
    for (i = 0; i < NC; ++i) c[i] += ts * c_dot[i];
  }
  if (!csv) print_header();
  print_row((double)samples * ts, x, u, c);
  return 0;
}
