// The classic fourth-order Runge–Kutta method with a fixed step h.
//
// Steps lie on the grid t0 + k h counted from start(), so that roundoff does not accumulate in t
// over long runs. A step that would pass t_stop is shortened to end on t_stop exactly; a grid
// point within 1e-6 h of t_stop is taken to be t_stop, so that `t_stop = t0 + n h` computed in
// floating point never leaves a sliver step. The global error is O(h^4).
//
// Each step costs four evaluations of f: the derivative at the step's start is the one kept from
// the end of the previous step (see stepper.hpp). The continuous extension is the cubic Hermite
// interpolant through (y, f) at both ends of the last step, O(h^4) like the method, so output at
// arbitrary times neither needs extra evaluations nor changes the steps.
#pragma once

#include <cassert>
#include <utility>

#include <Eigen/Core>

#include "integrators/stepper.hpp"

namespace lawsim {

template <class Vec = Eigen::VectorXd>
class Rk4 {
 public:
  // `h` > 0 is the grid spacing.
  explicit Rk4(double h) : h_(h) { assert(h > 0.0); }

  // Begins at (t0, y0): one evaluation of f. Sizes the work vectors after y0.
  template <class Rhs>
  void start(Rhs&& f, double t0, const Vec& y0) {
    const auto n = y0.size();
    y_ = y0;
    f_.resize(n);
    y_prev_ = y0;
    f_prev_.resize(n);
    k2_.resize(n);
    k3_.resize(n);
    k4_.resize(n);
    stage_.resize(n);
    t0_ = t0;
    grid_index_ = 0;
    t_ = t_prev_ = t0;
    f(t0, y_, f_);
    ++stats_.rhs_evals;
  }

  // Advances to the next grid point, or to t_stop if that comes first. Requires t_stop > t().
  // Always returns kAccepted: a fixed-step method has no error control to refuse a step.
  template <class Rhs>
  StepStatus step(Rhs&& f, double t_stop) {
    assert(t_stop > t_);
    const double target = t0_ + static_cast<double>(grid_index_ + 1) * h_;
    const double snap = 1e-6 * h_;
    double t_new = target;
    if (target >= t_stop - snap) {
      t_new = t_stop;
      if (target <= t_stop + snap) ++grid_index_;
    } else {
      ++grid_index_;
    }
    const double h = t_new - t_;

    // The previous end point becomes this step's start; k1 is its kept derivative.
    std::swap(y_prev_, y_);
    std::swap(f_prev_, f_);
    const Vec& y0 = y_prev_;
    const Vec& k1 = f_prev_;
    stage_ = y0 + (0.5 * h) * k1;
    f(t_ + 0.5 * h, stage_, k2_);
    stage_ = y0 + (0.5 * h) * k2_;
    f(t_ + 0.5 * h, stage_, k3_);
    stage_ = y0 + h * k3_;
    f(t_new, stage_, k4_);
    y_ = y0 + (h / 6.0) * (k1 + 2.0 * k2_ + 2.0 * k3_ + k4_);
    f(t_new, y_, f_);

    stats_.rhs_evals += 4;
    ++stats_.accepted_steps;
    t_prev_ = t_;
    t_ = t_new;
    return StepStatus::kAccepted;
  }

  // Writes the interpolated y(s) for s in [t_prev(), t()] into `out`. At the ends the basis
  // weights are exactly 0 and 1, so the end points come back bitwise (for finite f). Requires at
  // least one step since start().
  void interpolate(double s, Vec& out) const {
    assert(t_ > t_prev_ && s >= t_prev_ && s <= t_);
    const double h = t_ - t_prev_;
    const double th = (s - t_prev_) / h;
    const double th2 = th * th;
    const double th3 = th2 * th;
    // Cubic Hermite basis.
    const double h00 = 2.0 * th3 - 3.0 * th2 + 1.0;
    const double h10 = th3 - 2.0 * th2 + th;
    const double h01 = 3.0 * th2 - 2.0 * th3;
    const double h11 = th3 - th2;
    out = h00 * y_prev_ + (h10 * h) * f_prev_ + h01 * y_ + (h11 * h) * f_;
  }

  double t() const { return t_; }
  const Vec& y() const { return y_; }
  double t_prev() const { return t_prev_; }
  double step_size() const { return h_; }
  const StepperStats& stats() const { return stats_; }

 private:
  double h_;
  double t0_ = 0.0;
  long grid_index_ = 0;  // the last grid point reached, counted from t0_
  double t_ = 0.0;
  double t_prev_ = 0.0;
  Vec y_, f_;            // current point and f there
  Vec y_prev_, f_prev_;  // start of the last step and f there
  Vec k2_, k3_, k4_, stage_;
  StepperStats stats_;
};

}  // namespace lawsim
