// Can the available inputs impose the dynamics a design asks for? Decided by rank.
//
// A design step asks for equations  lhs_i(x, w) = target_i(x)  where w are the free inputs and
// every lhs is affine in w: A(x) w = b(x). Over the field of functions of x:
//   rank A = rank [A | b] = #w   -> realizable, unique solution;
//   rank A = rank [A | b] < #w   -> realizable, inputs left over;
//   rank A < rank [A | b]        -> not realizable: more independent equations than the inputs
//                                   can satisfy. The least-squares choice w = (A^T A)^-1 A^T b
//                                   (when A has full column rank) is reported with its residual
//                                   A w - b, i.e. the part of the requested dynamics that will not
//                                   happen.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct RequestedEquation {
  GiNaC::ex lhs;     // e.g. a state derivative, in states and inputs
  GiNaC::ex target;  // what the design wants it to be
  std::string label; // e.g. "x2' = y1"
};

struct Realization {
  GiNaC::matrix A, b;
  unsigned rank_A = 0, rank_Ab = 0;
  bool realizable = false;
  bool unique = false;
  std::vector<GiNaC::ex> solution;  // exact when realizable and unique; least squares otherwise
  std::vector<GiNaC::ex> residual;  // A w - b at `solution`, per equation
  std::string explanation;          // one sentence with the ranks
};

// Throws std::invalid_argument when an equation is not affine in the unknowns.
Realization realize(const std::vector<RequestedEquation>& equations, const std::vector<GiNaC::ex>& unknowns);

}  // namespace lawgen
