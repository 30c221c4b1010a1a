#include "transforms/input_transform.hpp"

#include <algorithm>
#include <stdexcept>

#include "check/identity.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

InputChangeResult change_inputs(WorkingSystem& w, const InputChange& c) {
  // Rows in the order of the working system's inputs: an exmap iterates in GiNaC's run-dependent
  // order, which would flip the determinant's sign from run to run.
  for (const auto& [u, value] : c.definition) {
    bool free = false;
    for (const auto& i : w.inputs) free = free || i.is_equal(u);
    if (!free) throw std::invalid_argument("input change: '" + symbol_name(u) + "' is not a free input");
  }
  std::vector<ex> replaced;
  for (const auto& i : w.inputs)
    if (c.definition.count(i)) replaced.push_back(i);
  InputChangeResult r;
  r.jacobian = GiNaC::matrix(static_cast<unsigned>(replaced.size()), static_cast<unsigned>(c.new_inputs.size()));
  for (size_t i = 0; i < replaced.size(); ++i)
    for (size_t j = 0; j < c.new_inputs.size(); ++j)
      r.jacobian(static_cast<unsigned>(i), static_cast<unsigned>(j)) =
          canonical_simplify(c.definition.at(replaced[i]).diff(GiNaC::ex_to<GiNaC::symbol>(c.new_inputs[j])));
  r.rank = r.jacobian.rank();
  if (replaced.size() == c.new_inputs.size() && !replaced.empty()) {
    r.determinant = canonical_simplify(r.jacobian.determinant());
    if (r.determinant.is_zero()) throw std::invalid_argument("input change: the Jacobian du/dw is singular");
  }
  w.substitute_inputs(c.definition);
  for (auto& e : w.rhs) e = tidy(e);
  for (const auto& n : c.new_inputs) w.inputs.push_back(n);
  return r;
}

void extend_dynamically(WorkingSystem& w, const DynamicExtension& e) {
  bool free = false;
  for (const auto& i : w.inputs) free = free || i.is_equal(e.input);
  if (!free) throw std::invalid_argument("dynamic extension: '" + symbol_name(e.input) + "' is not a free input");
  w.inputs.erase(std::remove_if(w.inputs.begin(), w.inputs.end(), [&](const ex& i) { return i.is_equal(e.input); }),
                 w.inputs.end());
  std::vector<ex> chain{e.input};
  chain.insert(chain.end(), e.derivatives.begin(), e.derivatives.end());
  for (size_t k = 0; k < chain.size(); ++k) {
    w.states.push_back(chain[k]);
    w.rhs.push_back(k + 1 < chain.size() ? chain[k + 1] : e.new_input);
    w.to_plant[chain[k]] = chain[k];  // controller states are their own plant-side terms
    w.ctrl_states.push_back(chain[k]);
  }
  w.inputs.push_back(e.new_input);
}

}  // namespace lawgen
