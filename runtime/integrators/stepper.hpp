// What every one-step integrator in lawsim provides, so that the simulation loop can drive either
// of them (Rk4, Dopri5) the same way.
//
// A stepper integrates y' = f(t, y) one accepted step at a time. `f` is any callable
//
//     void f(double t, const Vec& y, Vec& dydt);   // dydt arrives sized like y; f overwrites it
//
// and `Vec` is a dense Eigen column vector type (Eigen::VectorXd by default, or a fixed-size one).
// A stepper offers
//
//     void start(f, t0, y0)         begin (or restart) at (t0, y0); evaluates f(t0, y0) once
//     StepStatus step(f, t_stop)    take one accepted step that does not pass t_stop, landing on
//                                   t_stop exactly when it is within reach
//     t(), y()                      the current point
//     t_prev(), interpolate(s, out) the previous point, and a continuous extension on
//                                   [t_prev(), t()] exact at both ends
//     stats()                       counts since construction, across restarts
//
// Both steppers keep f(t(), y()) from the end of each step (first-same-as-last), so the next step
// does not evaluate it again and the interpolant can use it. The price is that a restart, needed
// when f jumps (e.g. at a sample instant of a sampled-data controller), must go through start(),
// which evaluates f afresh: the stored derivative belongs to the old right-hand side.
//
// Nothing allocates after start() for a given size; the steppers hold no global state.
#pragma once

namespace lawsim {

enum class StepStatus {
  kAccepted,          // the step was taken; t() and y() advanced
  kStepSizeTooSmall,  // the error control asked for a step below roundoff in t; nothing changed
};

struct StepperStats {
  long accepted_steps = 0;
  long rejected_steps = 0;  // attempts thrown away by the error control (always 0 for Rk4)
  long rhs_evals = 0;       // calls of f
};

}  // namespace lawsim
