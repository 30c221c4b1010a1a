// Input–output structure of the working system: relative degrees, the decoupling matrix, and the
// change to normal form that makes each output the head of an integrator chain.
//
// For x' = f(x) + G(x) u and outputs y_i = h_i(x), the relative degree r_i is the first k with
// L_G L_f^(k-1) h_i != 0; then y_i^(r_i) = L_f^(r_i) h_i + (L_G L_f^(r_i - 1) h_i) u, rows of the
// decoupling matrix A(x) and the drift b(x). If A is nonsingular (on an open set; its determinant
// is reported) the outputs can be linearized: u = A^-1 (v - b) gives y_i^(r_i) = v_i. When
// sum r_i equals the state dimension there are no zero dynamics (the PVTOL's flat outputs after
// a two-fold dynamic extension of the thrust); otherwise what is left is reported.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "transforms/working_system.hpp"

namespace lawgen {

struct OutputStructure {
  std::vector<GiNaC::ex> outputs;             // h_i, in the working states
  std::vector<int> relative_degree;           // r_i; -1 if none up to the state dimension
  std::vector<std::vector<GiNaC::ex>> lie;    // lie[i][k] = L_f^k h_i, k = 0..r_i (k = r_i: the drift b_i)
  GiNaC::matrix decoupling;                   // A(x), one row per output
  GiNaC::ex determinant;                      // det A when square
  bool nonsingular = false;                   // det A is not identically zero
};

// The system must be affine in its free inputs. Throws std::invalid_argument otherwise.
OutputStructure output_structure(const WorkingSystem& w, const std::vector<GiNaC::ex>& outputs);

}  // namespace lawgen
