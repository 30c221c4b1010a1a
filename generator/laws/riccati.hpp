// The continuous algebraic Riccati equation of an LQR design,
//
//     A^T P + P A - P B R^-1 B^T P + Q = 0,      K = R^-1 B^T P,
//
// solved numerically in double: the stabilizing solution from the matrix sign function of the
// Hamiltonian [A, -B R^-1 B^T; -Q, -A^T] (Newton's iteration with determinant scaling), refined by
// Newton-Kleinman steps. Before solving, (A, B) is tested for stabilizability (Hautus: rank
// [A - lambda I, B] = n at every eigenvalue with Re lambda >= 0); after, the residual, P's symmetry
// and positive definiteness, and that A - B K is Hurwitz (numerically; the law check decides it
// exactly afterwards). Any failure is a std::invalid_argument with the reason.
#pragma once

#include <Eigen/Core>

namespace lawgen {

struct RiccatiSolution {
  Eigen::MatrixXd P, K;
  double relative_residual = 0;  // |Riccati residual| / (|Q| + 2 |A| |P| + |P|^2 |B R^-1 B^T|), Frobenius
  Eigen::VectorXcd closed_loop_poles;  // eig(A - B K)
  double max_closed_loop_real = 0;     // their largest real part
};

// Q symmetric positive semidefinite (n x n), R symmetric positive definite (m x m).
RiccatiSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

}  // namespace lawgen
