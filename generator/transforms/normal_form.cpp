#include "transforms/normal_form.hpp"

#include <stdexcept>

#include "check/identity.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

OutputStructure output_structure(const WorkingSystem& w, const std::vector<ex>& outputs) {
  // Split the field into drift and input directions: x' = f0(x) + sum_j G_j(x) u_j.
  GiNaC::exmap zero_inputs;
  for (const auto& u : w.inputs) zero_inputs[u] = 0;
  std::vector<ex> f0;
  std::vector<std::vector<ex>> G(w.inputs.size());
  for (size_t i = 0; i < w.states.size(); ++i) {
    f0.push_back(substitute(w.rhs[i], zero_inputs));
    for (size_t j = 0; j < w.inputs.size(); ++j) {
      const ex g = w.rhs[i].diff(GiNaC::ex_to<GiNaC::symbol>(w.inputs[j]));
      for (const auto& u : w.inputs)
        if (contains_symbol(g, u)) throw std::invalid_argument("the system is not affine in its inputs");
      G[j].push_back(g);
    }
  }
  LieDerivative along_f(w.states, f0);
  std::vector<LieDerivative> along_g;
  for (const auto& g : G) along_g.emplace_back(w.states, g);

  OutputStructure s;
  s.outputs = outputs;
  const size_t n = w.states.size(), m = outputs.size(), k = w.inputs.size();
  s.decoupling = GiNaC::matrix(static_cast<unsigned>(m), static_cast<unsigned>(k));
  for (size_t i = 0; i < m; ++i) {
    std::vector<ex> lie{outputs[i]};
    int r = -1;
    for (size_t order = 1; order <= n && r < 0; ++order) {
      bool acts = false;
      std::vector<ex> row;
      for (size_t j = 0; j < k; ++j) {
        row.push_back(canonical_simplify(along_g[j](lie.back())));
        acts = acts || !row.back().is_zero();
      }
      if (acts) {
        r = static_cast<int>(order);
        for (size_t j = 0; j < k; ++j) s.decoupling(static_cast<unsigned>(i), static_cast<unsigned>(j)) = row[j];
      }
      lie.push_back(canonical_simplify(along_f(lie.back())));
    }
    s.relative_degree.push_back(r);
    s.lie.push_back(lie);
  }
  if (m == k && m > 0) {
    s.determinant = canonical_simplify(s.decoupling.determinant());
    s.nonsingular = !s.determinant.is_zero();
  }
  return s;
}

}  // namespace lawgen
