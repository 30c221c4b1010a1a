// The Dormand–Prince 5(4) pair (Dormand & Prince 1980), the method of MATLAB's ode45 and of
// Hairer's DOPRI5, with adaptive step size.
//
// Each step computes a fifth-order solution, which is kept (local extrapolation), and an embedded
// fourth-order one; their difference estimates the local error. Per component i the tolerance is
// the mixed sc_i = atol + rtol max(|y_i|, |y_new_i|), and the step is accepted when the RMS norm
// err = sqrt(mean_i (e_i / sc_i)^2) is at most 1. The next step size is h (safety err^(-1/5)),
// limited to [min_factor h, max_factor h], and not larger than h right after a rejection (Hairer,
// Nørsett & Wanner, Solving ODEs I, II.4). The seventh stage is f at the new point, which is
// kept for the next step (first-same-as-last), so an accepted step costs six evaluations.
//
// Steps are shortened to land exactly on t_stop; when t_stop is within 1.01 h the step is
// stretched to reach it rather than leaving a sliver. Such a shortened step does not shrink the
// proposal for the next one. The continuous extension is the fourth-order dense output of
// Shampine (1986) as in DOPRI5, built from the stages already computed, so output times do not
// need to be step ends.
//
// Only forward integration (t_stop > t) is supported.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "integrators/stepper.hpp"

namespace lawsim {

struct Dopri5Options {
  double rtol = 1e-8;        // > 0
  double atol = 1e-10;       // > 0
  double safety = 0.9;       // the controller aims at err = safety^5 rather than err = 1
  double min_factor = 0.2;   // a step never shrinks by more than this factor at once
  double max_factor = 10.0;  // nor grows by more than this one
};

template <class Vec = Eigen::VectorXd>
class Dopri5 {
 public:
  explicit Dopri5(const Dopri5Options& options = {}) : opt_(options) {
    assert(opt_.rtol > 0.0 && opt_.atol > 0.0);
  }

  // Begins, or restarts, at (t0, y0): evaluates f(t0, y0). The first step tries h0 if h0 > 0;
  // otherwise h0 is estimated from f (Hairer's starting-step heuristic, one more evaluation of f).
  // Restarting with h0 = proposed_step() carries the step size over a jump in f.
  template <class Rhs>
  void start(Rhs&& f, double t0, const Vec& y0, double h0 = 0.0) {
    const auto n = y0.size();
    assert(n > 0);
    y_ = y0;
    y_prev_ = y0;
    y_new_.resize(n);
    stage_.resize(n);
    for (Vec* k : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_}) k->resize(n);
    t_ = t_prev_ = t0;
    f(t0, y_, k7_);  // k7_ always holds f(t(), y()) between steps
    ++stats_.rhs_evals;
    h_ = h0 > 0.0 ? h0 : initial_step(f);
    h_start_ = h_;
  }

  // Takes one accepted step towards t_stop > t(), retrying with smaller steps as the error control
  // demands. Returns kStepSizeTooSmall, leaving t() and y() unchanged, if the step size is 0 or
  // falls below 16 machine epsilons of max(|t()|, h_start), h_start being the step the last
  // start() began with (the solution is not smooth there, or not finite: a non-finite error
  // estimate counts as a rejection). 16 eps |t()| is where a step can no longer change t; the
  // step scale keeps the floor from vanishing near t = 0. Neither depends on t_stop: a far end
  // time (t_stop = 1e9) must not forbid the small steps the solution needs near its start.
  template <class Rhs>
  StepStatus step(Rhs&& f, double t_stop) {
    assert(t_stop > t_);
    std::swap(k1_, k7_);  // this step's first stage is the derivative kept at its start
    const double h_min = 16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t_), h_start_);
    bool after_rejection = false;
    double h = h_;
    for (;;) {
      const double h_unclipped = h;
      const bool lands = t_ + 1.01 * h >= t_stop;
      if (lands) h = t_stop - t_;
      // Also catches a NaN step size from a non-finite f, and a zero one from an overflowing f.
      if (!(h >= h_min && h > 0.0)) {
        std::swap(k1_, k7_);  // keep f(t(), y()) where the next start of a step expects it
        return StepStatus::kStepSizeTooSmall;
      }
      const double err = attempt(f, h);
      if (err <= 1.0) {
        double factor = err > 0.0 ? opt_.safety * std::pow(err, -0.2) : opt_.max_factor;
        factor = std::clamp(factor, opt_.min_factor, after_rejection ? 1.0 : opt_.max_factor);
        h_ = h * factor;
        // A step cut short by t_stop says little about the step the solution allows.
        if (lands && !after_rejection) h_ = std::max(h_, h_unclipped);
        std::swap(y_prev_, y_);
        std::swap(y_, y_new_);
        t_prev_ = t_;
        t_ = lands ? t_stop : t_ + h;
        ++stats_.accepted_steps;
        return StepStatus::kAccepted;
      }
      const double factor =
          std::isfinite(err) ? std::max(opt_.min_factor, opt_.safety * std::pow(err, -0.2)) : opt_.min_factor;
      h *= factor;
      after_rejection = true;
      ++stats_.rejected_steps;
    }
  }

  // Writes the dense-output y(s) for s in [t_prev(), t()] into `out`: fourth order, exact at
  // both ends. Requires an accepted step since the last start() and no failed step since.
  void interpolate(double s, Vec& out) const {
    assert(t_ > t_prev_ && s >= t_prev_ && s <= t_);
    const double h = t_ - t_prev_;
    const double th = (s - t_prev_) / h;
    const double th1 = 1.0 - th;
    // Shampine's coefficients, as in Hairer's DOPRI5 (CONTD5).
    constexpr double d1 = -12715105075.0 / 11282082432.0;
    constexpr double d3 = 87487479700.0 / 32700410799.0;
    constexpr double d4 = -10690763975.0 / 1880347072.0;
    constexpr double d5 = 701980252875.0 / 199316789632.0;
    constexpr double d6 = -1453857185.0 / 822651844.0;
    constexpr double d7 = 69997945.0 / 29380423.0;
    // With r2 = y - y_prev, r3 = h k1 - r2, r4 = r2 - h k7 - r3 and
    // r5 = h (d1 k1 + ... + d7 k7):  y(s) = y_prev + th (r2 + th1 (r3 + th (r4 + th1 r5))).
    const auto r2 = y_ - y_prev_;
    const auto r3 = h * k1_ - r2;
    const auto r4 = r2 - h * k7_ - r3;
    const auto r5 = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    out = y_prev_ + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5)));
  }

  double t() const { return t_; }
  const Vec& y() const { return y_; }
  double t_prev() const { return t_prev_; }
  // The step size the controller will try next.
  double proposed_step() const { return h_; }
  const StepperStats& stats() const { return stats_; }
  const Dopri5Options& options() const { return opt_; }

 private:
  // One trial step of size h from (t_, y_) with k1_ = f(t_, y_): fills k2_..k7_ and y_new_ and
  // returns the scaled error norm.
  template <class Rhs>
  double attempt(Rhs& f, double h) {
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    // The fifth-order weights; the seventh stage is taken at the new point (a7j = bj, b7 = 0).
    constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                     b6 = 11.0 / 84;
    // Fifth- minus fourth-order weights.
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                     e6 = 22.0 / 525, e7 = -1.0 / 40;

    stage_ = y_ + (h * a21) * k1_;
    f(t_ + c2 * h, stage_, k2_);
    stage_ = y_ + h * (a31 * k1_ + a32 * k2_);
    f(t_ + c3 * h, stage_, k3_);
    stage_ = y_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    f(t_ + c4 * h, stage_, k4_);
    stage_ = y_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    f(t_ + c5 * h, stage_, k5_);
    stage_ = y_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    f(t_ + h, stage_, k6_);
    y_new_ = y_ + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
    f(t_ + h, y_new_, k7_);
    stats_.rhs_evals += 6;

    const auto scale = opt_.atol + opt_.rtol * y_.array().abs().max(y_new_.array().abs());
    const auto e = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_).array();
    return std::sqrt((e / scale).square().mean());
  }

  // Hairer's starting step: a step whose explicit-Euler error estimate is about 0.01 in the
  // tolerance scale, from |y0|, |f0| and a finite-difference second derivative. Uses k2_ and
  // stage_ as scratch; one evaluation of f.
  template <class Rhs>
  double initial_step(Rhs& f) {
    const auto scale = opt_.atol + opt_.rtol * y_.array().abs();
    const auto rms = [&](const auto& v) { return std::sqrt((v / scale).square().mean()); };
    const double d0 = rms(y_.array());
    const double d1 = rms(k7_.array());
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    stage_ = y_ + h0 * k7_;
    f(t_ + h0, stage_, k2_);
    ++stats_.rhs_evals;
    const double d2 = rms((k2_ - k7_).array()) / h0;
    const double dmax = std::max(d1, d2);
    const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 0.2);
    return std::min(100.0 * h0, h1);
  }

  Dopri5Options opt_;
  double t_ = 0.0;
  double t_prev_ = 0.0;
  double h_ = 0.0;
  double h_start_ = 0.0;  // the first step size of the last start(), the scale of the step floor
  Vec y_, y_prev_, y_new_, stage_;
  Vec k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  StepperStats stats_;
};

}  // namespace lawsim
