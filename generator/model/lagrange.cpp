#include "model/lagrange.hpp"

namespace lawgen {

using GiNaC::ex;

LagrangeDerivation derive_euler_lagrange(const LagrangeInput& in) {
  const size_t n = in.q.size();
  LagrangeDerivation d;
  d.q = in.q;
  d.v = in.v;
  d.kinetic = in.kinetic;
  d.potential = in.potential;
  d.lagrangian = in.kinetic - in.potential;
  d.forces = in.forces;

  for (const auto& vi : in.v)
    if (in.potential.has(vi))
      throw SpecError(in.kinetic_where, "the potential energy depends on the velocity '" + vi.get_name() + "'");

  d.mass = GiNaC::matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const ex mij = in.kinetic.diff(in.v[i]).diff(in.v[j]).normal();
      for (const auto& vk : in.v)
        if (!mij.diff(vk).normal().is_zero())
          throw SpecError(in.kinetic_where, "the kinetic energy is not quadratic in the velocities "
                                            "(its Hessian in the velocities depends on '" +
                                                vk.get_name() + "')");
      d.mass(static_cast<unsigned>(i), static_cast<unsigned>(j)) = mij;
    }

  const ex det = d.mass.determinant().normal();
  if (det.is_zero())
    throw SpecError(in.kinetic_where, "the mass matrix d^2T/dv^2 is singular (its determinant is 0)");
  const ex det_default = det.subs(in.defaults).normal();
  if (GiNaC::is_a<GiNaC::numeric>(det_default) && det_default.is_zero())
    throw SpecError(in.kinetic_where, "the mass matrix is singular at the parameters' values "
                                      "(its determinant vanishes there)");

  for (size_t i = 0; i < n; ++i) {
    const ex p = d.lagrangian.diff(in.v[i]);
    d.dL_dv.push_back(p);
    d.dL_dq.push_back(d.lagrangian.diff(in.q[i]));
    ex h = -d.dL_dq.back();
    for (size_t j = 0; j < n; ++j) h += p.diff(in.q[j]) * in.v[j];
    d.bias.push_back(h.expand());
  }

  const GiNaC::matrix inv = d.mass.inverse();
  for (size_t i = 0; i < n; ++i) {
    ex a = 0;
    for (size_t j = 0; j < n; ++j) a += inv(static_cast<unsigned>(i), static_cast<unsigned>(j)) * (in.forces[j] - d.bias[j]);
    d.acceleration.push_back(a.normal().expand());
  }
  return d;
}

}  // namespace lawgen
