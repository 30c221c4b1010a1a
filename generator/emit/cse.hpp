// Common-subexpression elimination over an ExprGraph (GiNaC has none).
//
// The graph already stores each distinct subexpression once; this pass decides which shared
// nodes are computed once into a temporary (`_tmpN`) and in which order. A node becomes a
// temporary when it is used more than once and is not trivial (a leaf, or a constant times a
// leaf), or when the printer needs it as a single token: the base of a small integer power
// (printed as b*b*b) and the argument of sign (printed as (b > 0) - (b < 0)).
// The order is a deterministic depth-first post-order from the outputs, children in canonical
// order, so the emitted code is identical in every run.
#pragma once

#include <unordered_map>
#include <vector>

#include "emit/expr_graph.hpp"

namespace lawgen::emit {

struct Schedule {
  std::vector<int> temporaries;              // node ids, in evaluation order
  std::unordered_map<int, int> temp_number;  // node id -> N of _tmpN
};

Schedule schedule_temporaries(const ExprGraph& g, const std::vector<int>& roots);

}  // namespace lawgen::emit
