#include "fprm/mechanics/moment_hessian.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fprm {

namespace {

// The three kinds of node-variable pairs: (first, first), (first, second), (second, second)
// derivative, of summed Bernstein degree 2n-2, 2n-3, 2n-4. Their first column in the node
// Hessian, and the number of moments an entry combines.
enum Kind { kFirstFirst = 0, kFirstSecond = 1, kSecondSecond = 2 };
constexpr std::array<int, 3> kFirstColumn = {0, 3, 7};
constexpr std::array<int, 3> kWidth = {3, 4, 5};  // stencil lengths 2+2-1, 2+3-1, 3+3-1

double binomial(int n, int k) {
  double out = 1.0;
  for (int i = 1; i <= k; ++i) out = out * (n - k + i) / i;
  return out;
}

// The derivative of B_n^P (P = I + 2, a free point) as coefficients of u^p (1-u)^(d-p) of the
// lower degree d: `first` the first derivative (d = n-1; p = P-1, P), else the second (d = n-2;
// p = P-2, P-1, P). The first p is I + 1 or I: the stencils' parts of kMomentOffset.
std::vector<double> derivative_stencil(int n, int free_index, bool first) {
  const int point = free_index + 2;
  if (first) return {n * binomial(n - 1, point - 1), -n * binomial(n - 1, point)};
  const double scale = n * (n - 1.0);
  return {scale * binomial(n - 2, point - 2), -2.0 * scale * binomial(n - 2, point - 1),
          scale * binomial(n - 2, point)};
}

// The coefficient tables of MomentHessian, by the pairs of derivative orders they combine.
enum Table { kTT = 0, kTD = 1, kDT = 2, kTDSymmetric = 3, kDD = 4 };
constexpr std::array<int, 5> kTableKind = {kFirstFirst, kFirstSecond, kFirstSecond, kFirstSecond,
                                           kSecondSecond};
// Index of an entry's first moment beyond row + column: the two stencils' offsets.
constexpr std::array<int, 3> kMomentOffset = {2, 1, 0};

// out[i] += sum_s c[s stride + i] moments[i + s] for i < count: one column of a block, its
// coefficient rows `stride` apart; a fixed width, so the sums over s unroll and the loop over i
// vectorizes.
template <int Width>
void add_terms(const double* __restrict c, const double* __restrict moments, double* __restrict out,
               int count, int stride) {
  for (int i = 0; i < count; ++i) {
    double sum = out[i];
    for (int s = 0; s < Width; ++s) sum += c[s * stride + i] * moments[i + s];
    out[i] = sum;
  }
}

}  // namespace

MomentHessian::MomentHessian(int degree, const std::vector<double>& nodes,
                             const Eigen::VectorXd& weights)
    : free_points_(degree - 3) {
  if (degree < 4 || nodes.empty() || static_cast<Eigen::Index>(nodes.size()) != weights.size())
    throw std::invalid_argument("MomentHessian: need degree >= 4 and one weight per node");
  const int n = degree;
  const int m = free_points_;
  const int count = static_cast<int>(nodes.size());
  const int d = 2 * n - 2;
  moments_.resize(d + 1, count);
  for (int j = 0; j < count; ++j) {
    const double u = nodes[j];
    const bool at_an_end = u == 0.0 || u == 1.0;
    double up = 1.0;
    for (int l = 0; l <= d; ++l) {
      moments_(l, j) = weights[j] * up * std::pow(1.0 - u, d - l);
      // Away from the ends every moment weight is positive; one that underflows would make the
      // moments inexact (and subnormal numbers slow).
      if (!at_an_end && !std::isnormal(moments_(l, j))) representable_ = false;
      up *= u;
    }
  }
  // tables_[t][(column * width + s) * m + row]: entry (row, column)'s coefficient of moment
  // row + column + offset + s, rows contiguous so that a column of the Hessian is a few
  // vectorized passes over its moments.
  const auto stencils = [&](bool first) {
    std::vector<std::vector<double>> out;
    for (int i = 0; i < m; ++i) out.push_back(derivative_stencil(n, i, first));
    return out;
  };
  const auto first = stencils(true), second = stencils(false);
  const auto product = [&](const std::vector<double>& a, const std::vector<double>& b,
                           double* out) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t k = 0; k < b.size(); ++k) out[static_cast<int>(i + k) * m] += a[i] * b[k];
  };
  for (int t = 0; t < 5; ++t) {
    const int width = kWidth[kTableKind[t]];
    std::vector<double>& table = tables_[t];
    table.assign(static_cast<std::size_t>(m * m * width), 0.0);
    for (int column = 0; column < m; ++column)
      for (int row = 0; row < m; ++row) {
        double* out = table.data() + (column * width) * m + row;
        switch (t) {
          case kTT:
            product(first[row], first[column], out);
            break;
          case kTD:
            product(first[row], second[column], out);
            break;
          case kDT:
            product(first[column], second[row], out);
            break;
          case kTDSymmetric:
            product(first[row], second[column], out);
            product(first[column], second[row], out);
            break;
          default:
            product(second[row], second[column], out);
            break;
        }
      }
  }
}

double MomentHessian::operations() const {
  if (!representable_) return std::numeric_limits<double>::infinity();
  const double moments = static_cast<double>(moments_.size()) * kNodeHessianColumns;
  const double m = free_points_;
  // The two triangles, 12 terms an entry, and the off-diagonal block, 16.
  return moments + 12.0 * m * (m + 1.0) + 16.0 * m * m;
}

void MomentHessian::assemble(Eigen::Ref<const Eigen::MatrixXd> node_hessian,
                             Eigen::MatrixXd& hessian) const {
  const int m = free_points_;
  // All ten functions against u^l (1-u)^(2n-2-l); the lower degrees follow from
  // u^l (1-u)^(d-1-l) = u^(l+1) (1-u)^(d-1-l) + u^l (1-u)^(d-l), one pass per degree.
  Eigen::MatrixXd mom = moments_ * node_hessian;
  const Eigen::Index top = mom.rows() - 1;
  for (int kind = 1; kind < 3; ++kind)
    for (int c = kFirstColumn[kind]; c < kNodeHessianColumns; ++c) {
      double* column = mom.col(c).data();
      for (Eigen::Index l = 0; l < top - (kind - 1); ++l) column[l] += column[l + 1];
    }
  hessian.setZero(2 * m, 2 * m);
  // Adds table t's combinations of the moments of `function` to rows first..m-1 of column
  // `column` of the block whose rows start at `out`.
  const auto add = [&](int t, int function, int column, int first, double* out) {
    const int kind = kTableKind[t];
    const double* moments =
        mom.col(kFirstColumn[kind] + function).data() + column + kMomentOffset[kind] + first;
    const double* c = tables_[t].data() + column * kWidth[kind] * m + first;
    switch (kWidth[kind]) {
      case 3:
        add_terms<3>(c, moments, out + first, m - first, m);
        break;
      case 4:
        add_terms<4>(c, moments, out + first, m - first, m);
        break;
      default:
        add_terms<5>(c, moments, out + first, m - first, m);
        break;
    }
  };
  // The x1 x1 and x3 x3 blocks (function 0, then 1, of each kind): their lower triangles,
  // mirrored so that they are exactly symmetric.
  for (const int block : {0, 1}) {
    for (int column = 0; column < m; ++column) {
      double* out = &hessian(block * m, block * m + column);
      add(kTT, block, column, column, out);
      add(kTDSymmetric, block, column, column, out);
      add(kDD, block, column, column, out);
    }
    auto square = hessian.block(block * m, block * m, m, m);
    square.triangularView<Eigen::StrictlyUpper>() = square.transpose();
  }
  // The x3 x1 block (rows z, columns x: t_z t_x, t_z t'_x, t'_z t_x, t'_z t'_x); its transpose
  // is the x1 x3 block.
  for (int column = 0; column < m; ++column) {
    double* out = &hessian(m, column);
    add(kTT, 2, column, 0, out);
    add(kTD, 2, column, 0, out);
    add(kDT, 3, column, 0, out);
    add(kDD, 2, column, 0, out);
  }
  hessian.topRightCorner(m, m) = hessian.bottomLeftCorner(m, m).transpose();
}

}  // namespace fprm
