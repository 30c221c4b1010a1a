#include "transforms/partial_linearization.hpp"

#include <stdexcept>

#include "check/identity.hpp"
#include "check/structure.hpp"
#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"
#include "transforms/input_transform.hpp"

namespace lawgen {

using GiNaC::ex;

PartialLinearizationResult partially_linearize(WorkingSystem& w, const PartialLinearization& p) {
  if (p.coordinates.empty()) throw std::invalid_argument("partial linearization: no coordinate chosen");
  if (p.coordinates.size() != w.inputs.size() || p.new_inputs.size() != p.coordinates.size())
    throw std::invalid_argument("partial linearization: " + std::to_string(p.coordinates.size()) + " coordinate(s) and " +
                                std::to_string(p.new_inputs.size()) + " new input(s) for " + std::to_string(w.inputs.size()) +
                                " free input(s): give one coordinate and one new input per free input");
  PartialLinearizationResult r;
  const auto k = static_cast<unsigned>(p.coordinates.size());
  r.decoupling = GiNaC::matrix(k, k);
  std::vector<ex> accel;
  for (unsigned i = 0; i < k; ++i) {
    const ex& q = p.coordinates[i];
    const int iq = w.index_of(q);
    if (iq < 0) throw std::invalid_argument("partial linearization: '" + symbol_name(q) + "' is not a state");
    const ex vq = w.rhs[static_cast<size_t>(iq)];
    const int iv = GiNaC::is_a<GiNaC::symbol>(vq) ? w.index_of(vq) : -1;
    if (iv < 0)
      throw std::invalid_argument("partial linearization: " + symbol_name(q) + "' = " + emit::to_text(printable(vq)) +
                                  " is not a state (a coordinate whose derivative is its velocity)");
    r.velocities.push_back(vq);
    accel.push_back(w.rhs[static_cast<size_t>(iv)]);
    ex drift = accel.back();
    for (unsigned j = 0; j < k; ++j) {
      const auto& u = GiNaC::ex_to<GiNaC::symbol>(w.inputs[j]);
      const ex b = canonical_simplify(accel.back().diff(u));
      if (contains_symbol(b, w.inputs[j]) || !b.diff(u).is_zero())
        throw std::invalid_argument("partial linearization: " + symbol_name(q) + "'' is not affine in " + symbol_name(u));
      r.decoupling(i, j) = b;
      drift = substitute(drift, {{u, ex(0)}});
    }
    r.drift.push_back(tidy(drift));
  }
  r.determinant = canonical_simplify(r.decoupling.determinant()).normal();
  if (r.determinant.is_zero())
    throw std::invalid_argument("partial linearization: the decoupling matrix d(q'')/du is singular everywhere: the inputs "
                                "cannot set these accelerations");
  const GiNaC::matrix inverse = r.decoupling.inverse();
  InputChange change;
  change.new_inputs = p.new_inputs;
  for (unsigned j = 0; j < k; ++j) {
    ex u = 0;
    for (unsigned i = 0; i < k; ++i) u += inverse(j, i) * (p.new_inputs[i] - r.drift[i]);
    change.definition[w.inputs[j]] = tidy(u.normal());
  }
  r.inputs = change.definition;
  change_inputs(w, change);
  // What the change achieved, re-derived: each chosen acceleration is its new input.
  for (unsigned i = 0; i < k; ++i) {
    const ex achieved = w.rhs[static_cast<size_t>(w.index_of(r.velocities[i]))];
    const IdentityResult id = check_identity(achieved, p.new_inputs[i]);
    if (!id.holds)
      throw std::invalid_argument("partial linearization: " + symbol_name(p.coordinates[i]) + "'' is not " +
                                  symbol_name(p.new_inputs[i]) + " after the change: " + id.witness);
    r.how = id.how();
  }
  return r;
}

}  // namespace lawgen
