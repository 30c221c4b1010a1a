#include "laws/strict_feedback.hpp"

#include <stdexcept>

#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

std::vector<ex> StrictFeedbackChain::field() const {
  std::vector<ex> F;
  for (size_t i = 0; i < order(); ++i) F.push_back(f[i] + g[i] * (i + 1 < order() ? states[i + 1] : input));
  return F;
}

StrictFeedbackChain as_strict_feedback(const std::vector<ex>& states, const std::vector<ex>& rhs, const ex& input) {
  if (states.empty()) throw std::invalid_argument("a strict-feedback chain needs at least one state");
  if (states.size() != rhs.size()) throw std::invalid_argument("states and right-hand sides differ in number");
  StrictFeedbackChain c;
  c.states = states;
  c.input = input;
  const size_t n = states.size();
  for (size_t i = 0; i < n; ++i) {
    const ex next = i + 1 < n ? states[i + 1] : input;
    const GiNaC::symbol& s = GiNaC::ex_to<GiNaC::symbol>(next);
    const ex r = rhs[i].expand();
    const ex gi = r.diff(s).normal();
    const ex fi = (r - gi * next).expand().normal();
    const std::string eq = GiNaC::ex_to<GiNaC::symbol>(states[i]).get_name() + "' = " + emit::to_text(rhs[i]);
    if (contains_symbol(gi, next))
      throw std::invalid_argument("not strict-feedback: " + eq + " is not affine in " + s.get_name());
    for (size_t k = i + 1; k < n; ++k)
      if (contains_symbol(fi, states[k]) || contains_symbol(gi, states[k]))
        throw std::invalid_argument("not strict-feedback: " + eq + " depends on the later state " +
                                    GiNaC::ex_to<GiNaC::symbol>(states[k]).get_name());
    if (i + 1 < n && (contains_symbol(fi, input) || contains_symbol(gi, input)))
      throw std::invalid_argument("not strict-feedback: " + eq + " depends on the input before the last equation");
    if (gi.is_zero())
      throw std::invalid_argument("not strict-feedback: " + eq + " does not depend on " + s.get_name());
    c.f.push_back(fi);
    c.g.push_back(gi);
  }
  return c;
}

}  // namespace lawgen
