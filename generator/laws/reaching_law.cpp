#include "laws/reaching_law.hpp"

#include <stdexcept>

#include "check/hurwitz.hpp"
#include "check/identity.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

std::string reaching_kind_name(ReachingKind kind) {
  switch (kind) {
    case ReachingKind::SignLinear: return "sign";
    case ReachingKind::BoundaryLayer: return "boundary layer";
    case ReachingKind::SuperTwisting: return "super-twisting";
  }
  return "";
}

std::vector<std::string> reaching_gain_names(ReachingKind kind) {
  switch (kind) {
    case ReachingKind::SignLinear: return {"k", "q"};
    case ReachingKind::BoundaryLayer: return {"k", "q", "phi"};
    case ReachingKind::SuperTwisting: return {"k1", "k2"};
  }
  return {};
}

std::string reaching_gain_list(ReachingKind kind) {
  std::string list;
  for (const auto& n : reaching_gain_names(kind)) list += (list.empty() ? "" : ", ") + n;
  return list;
}

namespace {

bool positive(const ex& g, const GiNaC::exmap& values) {
  const ex v = substitute(g, values).evalf();
  return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_positive();
}
bool nonnegative(const ex& g, const GiNaC::exmap& values) {
  const ex v = substitute(g, values).evalf();
  return GiNaC::is_a<GiNaC::numeric>(v) && !GiNaC::ex_to<GiNaC::numeric>(v).is_negative();
}

}  // namespace

ReachingLaw make_reaching_law(ReachingKind kind, const ex& s, const std::vector<ex>& gains, const GiNaC::exmap& values,
                              const ex& twisting_state) {
  ReachingLaw r;
  r.kind = kind;
  r.s = s;
  const size_t n = reaching_gain_names(kind).size();
  if (gains.size() != n)
    throw std::invalid_argument("the " + reaching_kind_name(kind) + " reaching law needs " + std::to_string(n) + " gains (" +
                                reaching_gain_list(kind) + "), got " + std::to_string(gains.size()));
  switch (kind) {
    case ReachingKind::SignLinear: {
      const ex k = gains[0], q = gains[1];
      r.target = -k * sign(s) - q * s;
      // s s' must reduce to -k|s| - q s^2.
      const bool form = check_identity(simplify_sign_products((s * r.target).expand()),
                                       -k * GiNaC::abs(s) - q * GiNaC::pow(s, 2))
                            .holds;
      r.condition_holds = form && positive(k, values) && nonnegative(q, values);
      r.condition = "s s' = -k|s| - q s^2 <= -k|s| (eta-reachability with eta = k): needs k > 0, q >= 0";
      break;
    }
    case ReachingKind::BoundaryLayer: {
      const ex k = gains[0], q = gains[1], phi = gains[2];
      r.target = -k * sat(s / phi) - q * s;
      r.condition_holds = positive(k, values) && nonnegative(q, values) && positive(phi, values);
      r.condition = "outside |s| <= phi: s s' = -k|s| - q s^2; inside: s' = -(k/phi + q) s; needs k, phi > 0, q >= 0";
      break;
    }
    case ReachingKind::SuperTwisting: {
      if (twisting_state.is_zero() || !GiNaC::is_a<GiNaC::symbol>(twisting_state))
        throw std::invalid_argument("super-twisting needs a symbol for its integral state");
      const ex k1 = gains[0], k2 = gains[1];
      r.target = -k1 * GiNaC::sqrt(GiNaC::abs(s)) * sign(s) + twisting_state;
      r.ctrl_states = {twisting_state};
      r.ctrl_rhs = {-k2 * sign(s)};
      GiNaC::matrix M(2, 2);
      M(0, 0) = substitute(-k1 / 2, values);
      M(0, 1) = GiNaC::numeric(1, 2);
      M(1, 0) = substitute(-k2, values);
      M(1, 1) = 0;
      bool rational = true;
      for (unsigned i = 0; i < 2; ++i)
        for (unsigned j = 0; j < 2; ++j)
          rational = rational && GiNaC::is_a<GiNaC::numeric>(M(i, j)) && GiNaC::ex_to<GiNaC::numeric>(M(i, j)).is_rational();
      r.condition_holds = rational && routh_hurwitz(M).hurwitz;
      r.condition = "M = [[-k1/2, 1/2], [-k2, 0]] Hurwitz (k1, k2 > 0): finite-time convergence of s, s'";
      break;
    }
  }
  return r;
}

}  // namespace lawgen
