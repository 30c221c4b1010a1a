#include "laws/backstepping.hpp"

#include <optional>
#include <stdexcept>

#include "laws/linear_form.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

// The recursion of the header, written once for any representation of the virtual controls:
// GiNaC expressions differentiated by a memoized Lie derivative (any strict-feedback chain), or
// affine forms differentiated by shifting coefficients (linear chains). `state(i)` is xi_i,
// `lift(e)` turns a state expression (f_i) into the representation, `derivative(a)` is a' along
// the chain. Returns the virtual controls; the errors e_i go to `errors`.
template <typename Form, typename State, typename Lift, typename Derivative>
std::vector<Form> recursion(const StrictFeedbackChain& chain, const std::vector<ex>& gains, State state, Lift lift,
                            Derivative derivative, std::vector<Form>& errors) {
  const size_t n = chain.order();
  std::vector<Form> alpha;
  for (size_t i = 0; i < n; ++i) {
    const Form e = i == 0 ? state(0) : state(i) - alpha[i - 1];
    errors.push_back(e);
    Form a = (-gains[i]) * e - lift(chain.f[i]);
    if (i > 0) a = a + (-chain.g[i - 1]) * errors[i - 1] + derivative(alpha[i - 1]);
    alpha.push_back(chain.g[i].is_equal(1) ? a : a / chain.g[i]);
  }
  return alpha;
}

// The chain's field as affine forms, or nullopt if some xi_j' (j < n) is not affine with
// state-free coefficients. The last equation holds the input and is never differentiated into.
std::optional<std::vector<std::optional<LinearForm>>> affine_field(const StrictFeedbackChain& chain) {
  const size_t n = chain.order();
  std::vector<std::optional<LinearForm>> field(n);
  const std::vector<ex> F = chain.field();
  for (size_t j = 0; j + 1 < n; ++j) {
    field[j] = LinearForm::from(F[j], chain.states);
    if (!field[j]) return std::nullopt;
  }
  for (size_t j = 0; j < n; ++j)
    if (!LinearForm::from(chain.f[j], chain.states)) return std::nullopt;
  return field;
}

}  // namespace

BacksteppingDesign backstep(const StrictFeedbackChain& chain, const std::vector<ex>& gains,
                            std::vector<ex> error_symbols) {
  const size_t n = chain.order();
  if (gains.size() != n)
    throw std::invalid_argument("backstepping on a chain of order " + std::to_string(n) + " needs " +
                                std::to_string(n) + " gains, got " + std::to_string(gains.size()));
  if (error_symbols.empty())
    for (size_t i = 0; i < n; ++i) error_symbols.push_back(GiNaC::realsymbol("e" + std::to_string(i + 1)));

  BacksteppingDesign d;
  d.chain = chain;
  d.gains = gains;
  d.error_symbols = error_symbols;

  if (auto field = affine_field(chain)) {
    std::vector<LinearForm> errors;
    const auto alpha = recursion<LinearForm>(
        chain, gains, [&](size_t i) { return LinearForm::unit(n, i); },
        [&](const ex& e) { return *LinearForm::from(e, chain.states); },
        [&](const LinearForm& a) { return a.derivative(*field); }, errors);
    for (const auto& e : errors) d.error.push_back(e.to_ex(chain.states));
    for (const auto& a : alpha) d.virtual_control.push_back(a.to_ex(chain.states));
  } else {
    LieDerivative along(chain.states, chain.field());
    d.virtual_control = recursion<ex>(
        chain, gains, [&](size_t i) { return chain.states[i]; }, [](const ex& e) { return e; },
        [&](const ex& a) { return along(a); }, d.error);
  }

  // Target error dynamics and V.
  const auto& g = chain.g;
  const auto& es = error_symbols;
  for (size_t i = 0; i < n; ++i) {
    ex t = -gains[i] * es[i];
    if (i > 0) t += -g[i - 1] * es[i - 1];
    if (i + 1 < n) t += g[i] * es[i + 1];
    d.error_dynamics.push_back(t);
  }
  d.lyapunov = 0;
  d.lyapunov_rate = 0;
  for (size_t i = 0; i < n; ++i) {
    d.lyapunov += GiNaC::pow(d.error[i], 2) / 2;
    d.lyapunov_rate += -gains[i] * GiNaC::pow(d.error[i], 2);
  }
  return d;
}

BacksteppingCheck verify_backstepping(const BacksteppingDesign& d, const IdentityOptions& options) {
  const size_t n = d.chain.order();
  // The closed loop: the chain with u = alpha_n, differentiated independently of the recursion.
  std::vector<ex> closed = d.chain.field();
  closed.back() = substitute(closed.back(), {{d.chain.input, d.control()}});
  LieDerivative along(d.chain.states, closed);

  GiNaC::exmap to_xi;  // e-symbols -> e_i(xi)
  for (size_t i = 0; i < n; ++i) to_xi[d.error_symbols[i]] = d.error[i];

  BacksteppingCheck c;
  ex vdot = 0;
  for (size_t i = 0; i < n; ++i) {
    const ex de = along(d.error[i]);
    c.error_dynamics = check_identity(de, substitute(d.error_dynamics[i], to_xi), options);
    if (!c.error_dynamics.holds) {
      c.error_dynamics.witness = "e" + std::to_string(i + 1) + "': " + c.error_dynamics.witness;
      c.lyapunov_rate.witness = "not checked: the error dynamics do not hold";
      return c;
    }
    vdot += d.error[i] * de;
  }
  c.lyapunov_rate = check_identity(vdot, d.lyapunov_rate, options);
  return c;
}

}  // namespace lawgen
