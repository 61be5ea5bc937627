#pragma once
// Approximate comparison of Eigen matrices with a readable failure message (after FCL's
// test/eigen_matrix_compare.h): EXPECT_TRUE(near(a, b, 1e-9)).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>

namespace fprm::test {

/// Passes when every |a_ij - b_ij| <= tolerance; on failure prints both matrices and the
/// largest deviation with its index.
template <typename A, typename B>
::testing::AssertionResult near(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "shapes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  Eigen::Index row = 0, col = 0;
  const double worst = (a - b).cwiseAbs().maxCoeff(&row, &col);
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out << "largest deviation " << worst << " > " << tolerance << " at (" << row << ", " << col
      << ")\nfirst:\n"
      << a << "\nsecond:\n"
      << b;
  return ::testing::AssertionFailure() << out.str();
}

/// Relative version: |a - b|_max <= tolerance * max(|b|_max, floor).
template <typename A, typename B>
::testing::AssertionResult relatively_near(const Eigen::MatrixBase<A>& a,
                                           const Eigen::MatrixBase<B>& b, double tolerance,
                                           double floor = 1e-300) {
  const double scale = std::max(b.cwiseAbs().maxCoeff(), floor);
  return near(a, b, tolerance * scale);
}

}  // namespace fprm::test
