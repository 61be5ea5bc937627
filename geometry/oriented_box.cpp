#include "fprm/geometry/oriented_box.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace fprm {

double oriented_box_gap(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Matrix3d c = a.axes.transpose() * b.axes;
  const Eigen::Matrix3d abs_c = c.cwiseAbs();
  const Eigen::Vector3d offset_a = a.axes.transpose() * (b.centre - a.centre);
  const Eigen::Vector3d offset_b = c.transpose() * offset_a;
  const Eigen::Vector3d gap_a = offset_a.cwiseAbs() - a.half - abs_c * b.half;
  const Eigen::Vector3d gap_b = offset_b.cwiseAbs() - b.half - abs_c.transpose() * a.half;
  return std::max({0.0, gap_a.maxCoeff(), gap_b.maxCoeff()});
}

std::vector<OrientedBox> principal_node_boxes(
    const std::vector<TreeNode>& tree,
    const std::vector<std::array<Eigen::Vector3d, 3>>& triangles) {
  // Sums of the vertices and their outer products per node, bottom-up, give every node's
  // covariance in O(nodes); its extents along the covariance's eigenvectors take its vertices.
  const std::vector<std::pair<int, int>> ranges = node_ranges(tree);
  std::vector<Eigen::Vector3d> sum(tree.size());
  std::vector<Eigen::Matrix3d> outer(tree.size());
  std::vector<OrientedBox> boxes(tree.size());
  for (int n = static_cast<int>(tree.size()) - 1; n >= 0; --n) {
    const TreeNode& node = tree[n];
    if (node.count > 0) {
      sum[n].setZero();
      outer[n].setZero();
      for (int k = node.first; k < node.first + node.count; ++k)
        for (const Eigen::Vector3d& p : triangles[k]) {
          sum[n] += p;
          outer[n] += p * p.transpose();
        }
    } else {
      sum[n] = sum[n + 1] + sum[node.first];
      outer[n] = outer[n + 1] + outer[node.first];
    }
    const double points = 3.0 * (ranges[n].second - ranges[n].first);
    const Eigen::Vector3d mean = sum[n] / points;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(outer[n] / points - mean * mean.transpose());
    Eigen::Matrix3d axes = solver.eigenvectors();
    // computeDirect's vectors are orthonormal up to rounding; re-orthonormalise so that the
    // projections bound the points exactly as an orthonormal frame would.
    axes.col(0).normalize();
    axes.col(1) = (axes.col(1) - axes.col(1).dot(axes.col(0)) * axes.col(0)).normalized();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    if (!axes.allFinite()) axes.setIdentity();
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (int k = ranges[n].first; k < ranges[n].second; ++k)
      for (const Eigen::Vector3d& p : triangles[k]) {
        const Eigen::Vector3d along = axes.transpose() * p;
        low = low.cwiseMin(along);
        high = high.cwiseMax(along);
      }
    OrientedBox& box = boxes[n];
    box.axes = axes;
    box.centre = axes * (0.5 * (low + high));
    box.half = 0.5 * (high - low);
  }
  return boxes;
}

std::vector<OrientedBox> plate_node_boxes(const std::vector<TreeNode>& tree,
                                          const TriangleMesh& mesh) {
  // Bottom-up, each box turned about y to a unit axis (ax, az) in (x, z): a leaf's longest chord
  // from its first corner (along a grid quad of triangulate_plate, which then has no thickness),
  // an inner node's the children's axes averaged by their face counts (close to its own chord
  // along a bent strip). Extents: a leaf's corners, an inner node's children's box corners
  // (slightly looser than its vertices, but O(1) a node). Scalar code throughout: small Eigen
  // vectors assembled from scalars stall on store forwarding, at about twice the cost here.
  std::vector<OrientedBox> boxes(tree.size());
  struct Turn {
    double ax = 1.0, az = 0.0;  // the box's axis in (x, z)
    int faces = 0;
  };
  std::vector<Turn> turns(tree.size());
  constexpr int kMostPoints = 8;  // 4 corners of each child; a leaf of at most 2 faces has 6
  std::array<double, kMostPoints> px, pz;
  for (int n = static_cast<int>(tree.size()) - 1; n >= 0; --n) {
    const TreeNode& node = tree[n];
    int count = 0;
    double y_low = std::numeric_limits<double>::infinity(), y_high = -y_low;
    double ax = 0.0, az = 0.0;
    const bool small_leaf = node.count > 0 && 3 * node.count <= kMostPoints;
    if (node.count > 0) {
      const double x0 = mesh.vertices(mesh.faces(node.first, 0), 0);
      const double z0 = mesh.vertices(mesh.faces(node.first, 0), 2);
      double longest = 0.0;
      for (int k = node.first; k < node.first + node.count; ++k)
        for (int c = 0; c < 3; ++c) {
          const int v = mesh.faces(k, c);
          const double x = mesh.vertices(v, 0), y = mesh.vertices(v, 1), z = mesh.vertices(v, 2);
          if (small_leaf) {
            px[count] = x;
            pz[count++] = z;
          }
          y_low = std::min(y_low, y);
          y_high = std::max(y_high, y);
          const double dx = x - x0, dz = z - z0, squared = dx * dx + dz * dz;
          if (squared > longest) {
            longest = squared;
            ax = dx;
            az = dz;
          }
        }
      turns[n].faces = node.count;
    } else {
      for (const int child : {n + 1, node.first}) {
        const OrientedBox& b = boxes[child];
        const Turn& t = turns[child];
        const double ux = b.half.x() * t.ax, uz = b.half.x() * t.az;
        const double vx = -b.half.z() * t.az, vz = b.half.z() * t.ax;
        for (const double su : {-1.0, 1.0})
          for (const double sv : {-1.0, 1.0}) {
            px[count] = b.centre.x() + su * ux + sv * vx;
            pz[count++] = b.centre.z() + su * uz + sv * vz;
          }
        y_low = std::min(y_low, b.centre.y() - b.half.y());
        y_high = std::max(y_high, b.centre.y() + b.half.y());
        // Axes are directions without sign: the second child's is flipped to agree.
        const double sign = child == n + 1 || t.ax * ax + t.az * az >= 0.0 ? 1.0 : -1.0;
        ax += sign * t.faces * t.ax;
        az += sign * t.faces * t.az;
      }
      turns[n].faces = turns[n + 1].faces + turns[node.first].faces;
    }
    const double norm = std::sqrt(ax * ax + az * az);
    if (norm > 0.0) {
      const double inverse = 1.0 / norm;
      ax *= inverse;
      az *= inverse;
    } else {
      ax = 1.0;
      az = 0.0;
    }
    turns[n].ax = ax;
    turns[n].az = az;
    double along_low = std::numeric_limits<double>::infinity(), along_high = -along_low;
    double across_low = along_low, across_high = -along_low;
    const auto extend = [&](double x, double z) {
      const double along = ax * x + az * z, across = ax * z - az * x;
      along_low = std::min(along_low, along);
      along_high = std::max(along_high, along);
      across_low = std::min(across_low, across);
      across_high = std::max(across_high, across);
    };
    if (node.count > 0 && !small_leaf) {
      for (int k = node.first; k < node.first + node.count; ++k)
        for (int c = 0; c < 3; ++c)
          extend(mesh.vertices(mesh.faces(k, c), 0), mesh.vertices(mesh.faces(k, c), 2));
    } else {
      for (int k = 0; k < count; ++k) extend(px[k], pz[k]);
    }
    // Columns: the axis (in x, z), y, and the perpendicular (-az, ax) in (x, z).
    OrientedBox& box = boxes[n];
    box.axes << ax, 0.0, -az, 0.0, 1.0, 0.0, az, 0.0, ax;
    const double along_mid = 0.5 * (along_low + along_high);
    const double across_mid = 0.5 * (across_low + across_high);
    box.centre = Eigen::Vector3d(ax * along_mid - az * across_mid, 0.5 * (y_low + y_high),
                                 az * along_mid + ax * across_mid);
    box.half = Eigen::Vector3d(0.5 * (along_high - along_low), 0.5 * (y_high - y_low),
                               0.5 * (across_high - across_low));
  }
  return boxes;
}

}  // namespace fprm
