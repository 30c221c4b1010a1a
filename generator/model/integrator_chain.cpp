#include "model/integrator_chain.hpp"

namespace lawgen {

Plant make_integrator_chain(const std::string& name, int order, const std::string& prefix,
                            const std::string& input, Scope& scope) {
  Plant p;
  p.name = name;
  p.title = std::to_string(order) + "th-order integrator chain " + prefix + "1' = " + prefix + "2, ..., " +
            prefix + std::to_string(order) + "' = " + input;
  for (int i = 1; i <= order; ++i) {
    const std::string n = prefix + std::to_string(i);
    p.state.push_back(scope.declare(n));
    p.state_latex.push_back(scope.latex_of(n));
  }
  p.input.push_back(scope.declare(input));
  p.input_latex.push_back(scope.latex_of(input));
  for (int i = 0; i + 1 < order; ++i) p.rhs.push_back(p.state[static_cast<size_t>(i) + 1]);
  p.rhs.push_back(p.input[0]);
  return p;
}

}  // namespace lawgen
