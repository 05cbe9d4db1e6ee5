// SPDX-License-Identifier: MIT
// LAMBDA steps 1 and 2: the LtDL factorisation and the decorrelating reduction (lambda.hpp).
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "attcal/gnss/lambda.hpp"

namespace attcal::gnss {
namespace {

// A permutation is applied only when it lowers d_{j+1} by more than this fraction: rounding
// noise alone never swaps a pair back and forth.
constexpr double kPermutationMargin = 1e-6;

void check_covariance(const Eigen::MatrixXd& q) {
  if (q.size() == 0) throw std::invalid_argument("ambiguity covariance: empty matrix");
  if (q.rows() != q.cols())
    throw std::invalid_argument("ambiguity covariance: not square (" + std::to_string(q.rows()) + " x " +
                                std::to_string(q.cols()) + ")");
  if (!q.allFinite()) throw std::invalid_argument("ambiguity covariance: an element is not finite");
  const double scale = q.cwiseAbs().maxCoeff();
  const double asymmetry = (q - q.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale)
    throw std::invalid_argument("ambiguity covariance: not symmetric (max |Q_ij - Q_ji| = " + std::to_string(asymmetry) +
                                " against max |Q_ij| = " + std::to_string(scale) + ")");
}

// The reduction's state: the factors, and Z and Z^-T with their columns in the order `column`
// (logical column j of Z is z.col(column[j])): a permutation swaps two indices, not two columns
// of n elements each (the reduction makes O(n^2) permutations and few Gauss transformations).
struct Reduction {
  LtdlFactors factors;
  Eigen::MatrixXd z, z_inverse_transpose;
  std::vector<Eigen::Index> column;
};

// Integer Gauss transformation Z_ij = I - mu e_i e_j^T (i > j), mu = round(l_ij): column j of
// L loses mu times column i (so |l_ij| <= 1/2 afterwards), Z likewise, and Z^-T gains mu times
// column j in column i (Z_ij^-T = I + mu e_j e_i^T).
void gauss_transformation(Reduction& r, Eigen::Index i, Eigen::Index j) {
  const double l = r.factors.lower(i, j);
  if (std::abs(l) < 0.5) return;  // mu = 0, without the library call
  const double mu = std::round(l);
  const Eigen::Index n = r.z.rows();
  const auto ci = r.column[static_cast<std::size_t>(i)], cj = r.column[static_cast<std::size_t>(j)];
  r.factors.lower.col(j).tail(n - i) -= mu * r.factors.lower.col(i).tail(n - i);
  r.z.col(cj) -= mu * r.z.col(ci);
  r.z_inverse_transpose.col(ci) += mu * r.z_inverse_transpose.col(cj);
}

// Interchange of ambiguities j and j+1 with the new conditional variances
//   d'_{j+1} = delta = d_j + l^2 d_{j+1},  d'_j = d_j d_{j+1} / delta,  l' = l d_{j+1} / delta
// (l = l_{j+1,j}); rows j, j+1 of the earlier columns k < j become
//   l'_{j,k} = -l l_{j,k} + l_{j+1,k},  l'_{j+1,k} = (d_j / delta) l_{j,k} + l' l_{j+1,k};
// the later rows' entries of columns j and j+1 and the columns of Z and Z^-T swap.
void permutation(Reduction& r, Eigen::Index j, double delta) {
  Eigen::MatrixXd& l = r.factors.lower;
  Eigen::VectorXd& d = r.factors.conditional_variances;
  const Eigen::Index n = l.rows();
  const double l_pair = l(j + 1, j);
  const double eta = d(j) / delta;
  const double lambda = d(j + 1) * l_pair / delta;
  d(j) = eta * d(j + 1);
  d(j + 1) = delta;
  for (Eigen::Index k = 0; k < j; ++k) {
    const double upper = l(j, k), lower = l(j + 1, k);
    l(j, k) = -l_pair * upper + lower;
    l(j + 1, k) = eta * upper + lambda * lower;
  }
  l(j + 1, j) = lambda;
  for (Eigen::Index k = j + 2; k < n; ++k) std::swap(l(k, j), l(k, j + 1));
  std::swap(r.column[static_cast<std::size_t>(j)], r.column[static_cast<std::size_t>(j + 1)]);
}

}  // namespace

LtdlFactors ltdl_factorisation(const Eigen::MatrixXd& covariance_cycles2) {
  check_covariance(covariance_cycles2);
  const Eigen::Index n = covariance_cycles2.rows();
  // Symmetric part, lower triangle used: A holds the covariance of a_0..a_i conditioned on
  // a_{i+1..n-1} (a Schur complement) when ambiguity i is reached.
  Eigen::MatrixXd a = 0.5 * (covariance_cycles2 + covariance_cycles2.transpose());
  LtdlFactors f{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)};
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const double di = a(i, i);
    if (!(di > 1e-13 * covariance_cycles2(i, i)) || !(di > 0.0))
      throw std::invalid_argument("ambiguity covariance: not positive definite (conditional variance of ambiguity " +
                                  std::to_string(i) + " is " + std::to_string(di) + " cycles^2 against Q_ii = " +
                                  std::to_string(covariance_cycles2(i, i)) + ")");
    f.conditional_variances(i) = di;
    // Row i of L: Q_ik = d_i l_ik for the last remaining i (Q = L^T D L read from the bottom).
    f.lower.row(i).head(i + 1) = a.row(i).head(i + 1) / di;
    // Conditioning on a_i: A_{0..i-1} -= d_i l l^T.
    a.topLeftCorner(i, i).noalias() -= di * f.lower.row(i).head(i).transpose() * f.lower.row(i).head(i);
  }
  return f;
}

Decorrelation decorrelate(const Eigen::MatrixXd& covariance_cycles2) {
  const Eigen::Index n = covariance_cycles2.rows();
  Reduction r{ltdl_factorisation(covariance_cycles2), Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Identity(n, n),
              std::vector<Eigen::Index>(static_cast<std::size_t>(n))};
  for (Eigen::Index j = 0; j < n; ++j) r.column[static_cast<std::size_t>(j)] = j;
  // de Jonge & Tiberius's reduction: from the second-last column upwards, size-reduce column j
  // (columns above the last permutation are reduced already), then permute j, j+1 if that
  // lowers d_{j+1}, and restart from the bottom after every permutation.
  Eigen::Index j = n - 2, last_permuted = n - 2;
  while (j >= 0) {
    if (j <= last_permuted)
      for (Eigen::Index i = j + 1; i < n; ++i) gauss_transformation(r, i, j);
    const double l_pair = r.factors.lower(j + 1, j);
    const double delta = r.factors.conditional_variances(j) + l_pair * l_pair * r.factors.conditional_variances(j + 1);
    if (delta < (1.0 - kPermutationMargin) * r.factors.conditional_variances(j + 1)) {
      permutation(r, j, delta);
      last_permuted = j;
      j = n - 2;
    } else {
      --j;
    }
  }
  Decorrelation out{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), std::move(r.factors)};
  for (Eigen::Index k = 0; k < n; ++k) {
    out.z.col(k) = r.z.col(r.column[static_cast<std::size_t>(k)]);
    out.z_inverse_transpose.col(k) = r.z_inverse_transpose.col(r.column[static_cast<std::size_t>(k)]);
  }
  return out;
}

}  // namespace attcal::gnss
