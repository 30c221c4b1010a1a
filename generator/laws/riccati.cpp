#include "laws/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace lawgen {

using Eigen::MatrixXd;

namespace {

// An eigenvalue counts as on the axis or to its right above this fraction of |A|: the Hamiltonian's
// sign iteration cannot separate eigenvalues closer to the axis than that anyway.
constexpr double kAxisTolerance = 1e-9;
constexpr double kResidualBound = 1e-9;

std::string complex_text(std::complex<double> z) {
  std::string s = std::to_string(z.real());
  if (z.imag() != 0) s += (z.imag() > 0 ? " + " : " - ") + std::to_string(std::abs(z.imag())) + "i";
  return s;
}

// Hautus: every mode with Re lambda >= 0 must be reachable from the inputs, i.e. the smallest
// singular value of M = [A - lambda I, B] must not vanish. It is read off a real symmetric
// eigenproblem of the same accuracy as an SVD (and no further Eigen decomposition to compile):
// the real form [Re M, -Im M; Im M, Re M] has M's singular values twice each, and the symmetric
// [0, W; W^T, 0] of a 2n x 2(n+m) matrix W has eigenvalues +-sigma_i(W) and 2m zeros.
void require_stabilizable(const MatrixXd& A, const MatrixXd& B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  const double scale = std::max(1.0, A.norm());
  const Eigen::EigenSolver<MatrixXd> eig(A, false);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> lambda = eig.eigenvalues()[k];
    if (lambda.real() < -kAxisTolerance * scale) continue;
    MatrixXd re(n, n + m), im = MatrixXd::Zero(n, n + m);
    re << A - lambda.real() * MatrixXd::Identity(n, n), B;
    im.leftCols(n).diagonal().setConstant(-lambda.imag());
    MatrixXd W(2 * n, 2 * (n + m));
    W << re, -im, im, re;
    const Eigen::Index N = W.rows() + W.cols();
    MatrixXd J = MatrixXd::Zero(N, N);
    J.topRightCorner(W.rows(), W.cols()) = W;
    J.bottomLeftCorner(W.cols(), W.rows()) = W.transpose();
    // Ascending: the 2n largest are W's singular values, the last of them M's smallest.
    const double smallest = Eigen::SelfAdjointEigenSolver<MatrixXd>(J, Eigen::EigenvaluesOnly).eigenvalues()[N - 2 * n];
    if (smallest <= 1e-10 * std::max(scale, B.norm()))
      throw std::invalid_argument("(A, B) is not stabilizable: the mode at eigenvalue " + complex_text(lambda) +
                                  " (real part >= 0) cannot be reached by the inputs (rank [A - lambda I, B] < " +
                                  std::to_string(n) + ")");
  }
}

MatrixXd riccati_residual(const MatrixXd& A, const MatrixXd& S, const MatrixXd& Q, const MatrixXd& P) {
  return A.transpose() * P + P * A - P * S * P + Q;
}

// The X with Ac^T X + X Ac + C = 0 (Kronecker form: the plants here have at most a dozen states).
MatrixXd lyapunov(const MatrixXd& Ac, const MatrixXd& C) {
  const Eigen::Index n = Ac.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      // vec(Ac^T X + X Ac) = (I kron Ac^T + Ac^T kron I) vec(X), column-major vec.
      L.block(j * n, i * n, n, n) += Ac(i, j) * I;  // (Ac^T kron I): block (j, i) = Ac^T(j, i) I = Ac(i, j) I
      if (i == j) L.block(i * n, i * n, n, n) += Ac.transpose();
    }
  const Eigen::VectorXd x = L.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(C.data(), n * n));
  return Eigen::Map<const MatrixXd>(x.data(), n, n);
}

}  // namespace

RiccatiSolution solve_care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m)
    throw std::invalid_argument("the weights' sizes do not match the linearization (q: " + std::to_string(n) + " x " +
                                std::to_string(n) + ", r: " + std::to_string(m) + " x " + std::to_string(m) + ")");
  if (!Q.isApprox(Q.transpose()) || !R.isApprox(R.transpose())) throw std::invalid_argument("q and r must be symmetric");
  const Eigen::SelfAdjointEigenSolver<MatrixXd> q_eig(Q), r_eig(R);
  if (q_eig.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, Q.norm()))
    throw std::invalid_argument("q must be positive semidefinite");
  if (r_eig.eigenvalues().minCoeff() <= 0) throw std::invalid_argument("r must be positive definite");
  require_stabilizable(A, B);

  const MatrixXd R_inv = R.llt().solve(MatrixXd::Identity(m, m));
  const MatrixXd S = B * R_inv * B.transpose();
  MatrixXd Z(2 * n, 2 * n);
  Z << A, -S, -Q, -A.transpose();
  // sign(H) by Z <- (c Z + (c Z)^-1) / 2, c = |det Z|^(-1/2n): quadratic convergence once scaled.
  const MatrixXd I2 = MatrixXd::Identity(2 * n, 2 * n);
  bool converged = false;
  for (int k = 0; k < 100 && !converged; ++k) {
    const Eigen::PartialPivLU<MatrixXd> lu(Z);
    const double log_det = lu.matrixLU().diagonal().array().abs().log().sum();
    if (!std::isfinite(log_det))
      throw std::invalid_argument("the Hamiltonian has an eigenvalue on the imaginary axis: no stabilizing solution "
                                  "(a mode on the axis that q does not observe, or one the inputs cannot reach)");
    const double c = std::exp(-log_det / static_cast<double>(2 * n));
    const MatrixXd next = 0.5 * (c * Z + lu.inverse() / c);
    converged = (next - Z).norm() <= 1e-13 * next.norm();
    Z = next;
  }
  if (!converged || !(Z * Z).isApprox(I2, 1e-6))
    throw std::invalid_argument("the sign iteration of the Hamiltonian does not converge: it has eigenvalues on or near "
                                "the imaginary axis (no stabilizing solution)");
  // The stable invariant subspace: [W12; W22 + I] P = -[W11 + I; W21].
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  MatrixXd P = lhs.colPivHouseholderQr().solve(-rhs);
  P = 0.5 * (P + P.transpose());
  // Newton-Kleinman refinement from the sign function's P, while it improves the residual.
  for (int k = 0; k < 4; ++k) {
    const MatrixXd K = R_inv * B.transpose() * P;
    MatrixXd next = lyapunov(A - B * K, Q + K.transpose() * R * K);
    next = 0.5 * (next + next.transpose());
    if (!(riccati_residual(A, S, Q, next).norm() < riccati_residual(A, S, Q, P).norm())) break;
    P = next;
  }

  RiccatiSolution s;
  s.P = P;
  s.K = R_inv * B.transpose() * P;
  s.relative_residual = riccati_residual(A, S, Q, P).norm() /
                        (Q.norm() + 2 * A.norm() * P.norm() + P.norm() * P.norm() * S.norm());
  s.closed_loop_poles = Eigen::EigenSolver<MatrixXd>(A - B * s.K, false).eigenvalues();
  s.max_closed_loop_real = s.closed_loop_poles.real().maxCoeff();
  if (!(s.relative_residual < kResidualBound))
    throw std::invalid_argument("the Riccati solution's relative residual " + std::to_string(s.relative_residual) +
                                " is above " + std::to_string(kResidualBound));
  if (Eigen::LLT<MatrixXd>(P).info() != Eigen::Success)
    throw std::invalid_argument("the Riccati solution P is not positive definite (q does not observe every unstable "
                                "or oscillating mode: weight those states)");
  if (!(s.max_closed_loop_real < 0))
    throw std::invalid_argument("A - B K is not Hurwitz (largest real part " + std::to_string(s.max_closed_loop_real) + ")");
  return s;
}

}  // namespace lawgen
