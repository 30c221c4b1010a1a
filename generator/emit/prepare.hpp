// What a law computes from its parameters alone, taken out of the per-call path.
//
// A law with run-time gains recomputes c1*c2, c3*(c1*c2 + 1), 1/eps, ... at every call although
// they change only when the parameters do. split_prepared() walks the law's outputs and replaces
// every maximal subexpression free of the per-call inputs (the state and the law's own state) that
// is more than a bare parameter or number by a coefficient: a sum's parameter-only terms become
// one coefficient, a product's parameter-only factors (with its rational coefficient) another,
// and so do parameter-only arguments of functions and powers. The generated `prepare(params,
// coeffs)` computes the coefficients, once per parameter change; `eval_prepared(state, ctrl,
// params, coeffs, ...)` is `eval` with them read from coeffs. The split is exact: substituting
// the coefficients' values back gives the outputs again (checked by the callers' tests).
//
// Coefficients are numbered by the canonical text of their values (emit/expr_graph.hpp), so the
// numbering, like everything printed, is the same in every run.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace lawgen::emit {

struct PreparedSplit {
  std::vector<GiNaC::ex> coefficients;  // symbols _k0, _k1, ...: the inputs of eval_prepared
  std::vector<GiNaC::ex> values;        // values[i]: coefficients[i] in the parameters
  std::vector<GiNaC::ex> outputs;       // the outputs, in the per-call inputs, parameters and coefficients
};

// `per_call`: the symbols that change at every call (state, controller state).
PreparedSplit split_prepared(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::ex>& per_call);

}  // namespace lawgen::emit
