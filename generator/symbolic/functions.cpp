#include "symbolic/functions.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// Pulls a negative numeric factor out of an odd function's argument: f(-2x) -> -f(2x).
bool has_negative_coefficient(const ex& x) {
  if (GiNaC::is_exactly_a<GiNaC::mul>(x)) {
    const ex c = x.op(x.nops() - 1);
    return GiNaC::is_exactly_a<numeric>(c) && GiNaC::ex_to<numeric>(c).is_negative();
  }
  return false;
}

ex sign_eval(const ex& x) {
  if (GiNaC::is_exactly_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_real()) {
    const numeric& n = GiNaC::ex_to<numeric>(x);
    return n.is_zero() ? 0 : (n.is_positive() ? 1 : -1);
  }
  if (has_negative_coefficient(x)) return -sign(-x);
  // sign(c*x) = sign(x) for a positive numeric c.
  if (GiNaC::is_exactly_a<GiNaC::mul>(x)) {
    const ex c = x.op(x.nops() - 1);
    if (GiNaC::is_exactly_a<numeric>(c) && GiNaC::ex_to<numeric>(c).is_positive()) return sign(x / c);
  }
  return sign(x).hold();
}

ex sign_evalf(const ex& x) {
  if (GiNaC::is_exactly_a<numeric>(x)) return sign_eval(x);
  return sign(x).hold();
}

ex sign_deriv(const ex&, unsigned) { return 0; }

ex sat_eval(const ex& x) {
  if (GiNaC::is_exactly_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_real()) {
    const numeric& n = GiNaC::ex_to<numeric>(x);
    if (n > 1) return 1;
    if (n < -1) return -1;
    return n;
  }
  if (has_negative_coefficient(x)) return -sat(-x);
  return sat(x).hold();
}

ex sat_evalf(const ex& x) {
  if (GiNaC::is_exactly_a<numeric>(x)) return sat_eval(x);
  return sat(x).hold();
}

}  // namespace

REGISTER_FUNCTION(sign, eval_func(sign_eval).evalf_func(sign_evalf).derivative_func(sign_deriv)
                            .latex_name("\\operatorname{sign}"))
REGISTER_FUNCTION(sat, eval_func(sat_eval).evalf_func(sat_evalf).latex_name("\\operatorname{sat}"))

namespace {
ex sign_nz_eval(const ex& x) {
  if (GiNaC::is_exactly_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_real())
    return GiNaC::ex_to<numeric>(x).is_negative() ? -1 : 1;
  return sign_nz(x).hold();
}
ex sign_nz_evalf(const ex& x) { return GiNaC::is_exactly_a<numeric>(x) ? sign_nz_eval(x) : sign_nz(x).hold(); }
}  // namespace

REGISTER_FUNCTION(sign_nz, eval_func(sign_nz_eval).evalf_func(sign_nz_evalf).derivative_func(sign_deriv)
                               .latex_name("\\operatorname{sign}_{\\neq 0}"))

void ensure_functions_registered() {}

ex simplify_sign_products(const ex& e) {
  const GiNaC::ex w = GiNaC::wild(0);
  return e.subs(GiNaC::lst{sign(w) * w == GiNaC::abs(w), GiNaC::abs(w) * sign(w) == w},
                GiNaC::subs_options::algebraic);
}

}  // namespace lawgen
