// A plant and a control law closed into one right-hand side.
//
// The plant is x' = f(x, u) + d(t, x), the law is u = h(x, c), c' = k(x, c), where c is the
// law's own state (integrators, adaptive estimates, dynamic extensions; it may be empty) and d an
// optional additive disturbance. The loop's state is z = [x; c]. Plant and law are callables in
// the calling convention of lawgen's generated code, with their parameter vectors already bound:
//
//     plant(const double* x, const double* u, double* x_dot)
//     law(const double* x, const double* c, double* u, double* c_dot)
//     disturbance(double t, const double* x, double* d)       // writes all num_states values
//
// so the same loop drives a generated law through its function-pointer table, or a test's lambda.
// Being a template over the three callables, nothing here is virtual or global, and a compiled-in
// law can be inlined.
//
// The loop counts the plant and law evaluations that drive the trajectory. Evaluations made only
// to look at it (observe_input) are not counted, so that the counts do not depend on how finely
// the trajectory is recorded.
#pragma once

#include <cassert>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace lawsim {

struct LoopDims {
  Eigen::Index states = 0;
  Eigen::Index inputs = 0;
  Eigen::Index ctrl_states = 0;
};

struct LoopCounters {
  long plant_evals = 0;  // calls of the plant's right-hand side
  long law_evals = 0;    // calls of the law, except observe_input()
};

// The default disturbance: none, and no cost.
struct NoDisturbance {};

template <class Plant, class Law, class Disturbance = NoDisturbance>
class ClosedLoop {
 public:
  ClosedLoop(const LoopDims& dims, Plant plant, Law law, Disturbance disturbance = {})
      : dims_(dims),
        plant_(std::move(plant)),
        law_(std::move(law)),
        disturbance_(std::move(disturbance)),
        u_(dims.inputs),
        c_dot_(dims.ctrl_states),
        d_(dims.states) {}

  const LoopDims& dims() const { return dims_; }
  const LoopCounters& counters() const { return counters_; }

  // The continuous closed loop, z' = [f(x, h(x, c)) + d(t, x); k(x, c)], in the steppers'
  // right-hand-side signature. One plant and one law evaluation.
  void operator()(double t, const Eigen::VectorXd& z, Eigen::VectorXd& z_dot) {
    assert(z.size() == size() && z_dot.size() == size());
    law_(z.data(), z.data() + dims_.states, u_.data(), z_dot.data() + dims_.states);
    plant_(z.data(), u_.data(), z_dot.data());
    add_disturbance(t, z, z_dot);
    ++counters_.law_evals;
    ++counters_.plant_evals;
  }

  // Evaluates the law at z into u and c_dot, for a sample-and-hold step. One law evaluation.
  void sample(const Eigen::VectorXd& z, Eigen::VectorXd& u, Eigen::VectorXd& c_dot) {
    assert(z.size() == size() && u.size() == dims_.inputs && c_dot.size() == dims_.ctrl_states);
    law_(z.data(), z.data() + dims_.states, u.data(), c_dot.data());
    ++counters_.law_evals;
  }

  // The loop with the law's outputs held: z' = [f(x, u) + d(t, x); c_dot]. One plant evaluation.
  void held(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& u, const Eigen::VectorXd& c_dot,
            Eigen::VectorXd& z_dot) {
    assert(z.size() == size() && z_dot.size() == size());
    plant_(z.data(), u.data(), z_dot.data());
    z_dot.tail(dims_.ctrl_states) = c_dot;
    add_disturbance(t, z, z_dot);
    ++counters_.plant_evals;
  }

  // u = h(x, c) at z, for recording the trajectory; not counted.
  void observe_input(const Eigen::VectorXd& z, Eigen::VectorXd& u) {
    assert(z.size() == size() && u.size() == dims_.inputs);
    law_(z.data(), z.data() + dims_.states, u.data(), c_dot_.data());
  }

 private:
  Eigen::Index size() const { return dims_.states + dims_.ctrl_states; }

  void add_disturbance(double t, const Eigen::VectorXd& z, Eigen::VectorXd& z_dot) {
    if constexpr (!std::is_same_v<Disturbance, NoDisturbance>) {
      disturbance_(t, z.data(), d_.data());
      z_dot.head(dims_.states) += d_;
    } else {
      (void)t, (void)z, (void)z_dot;
    }
  }

  LoopDims dims_;
  Plant plant_;
  Law law_;
  Disturbance disturbance_;
  LoopCounters counters_;
  Eigen::VectorXd u_;      // the input inside operator()
  Eigen::VectorXd c_dot_;  // c' thrown away by observe_input()
  Eigen::VectorXd d_;      // the disturbance's value
};

}  // namespace lawsim
