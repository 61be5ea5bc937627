#include "meshes/generator/voxel_cavity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fprm::meshgen {

namespace {

// Squared Euclidean distance transform along one line (Felzenszwalb and Huttenlocher 2012):
// f holds 0 at seeds and +infinity elsewhere, or the previous pass's values; returns
// min_q (p - q)^2 + f(q) for each p.
void distance_transform_1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                           std::vector<double>& z) {
  const int n = int(f.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  int first = -1;
  for (int q = 0; q < n; ++q)
    if (f[std::size_t(q)] < kInf) {
      first = q;
      break;
    }
  if (first < 0) return;
  v[0] = first;
  for (int q = first + 1; q < n; ++q) {
    if (!(f[std::size_t(q)] < kInf)) continue;
    double s;
    for (;;) {
      const int p = v[std::size_t(k)];
      s = ((f[std::size_t(q)] + double(q) * q) - (f[std::size_t(p)] + double(p) * p)) /
          (2.0 * (q - p));
      if (s <= z[std::size_t(k)] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[std::size_t(k)] = q;
    z[std::size_t(k)] = s;
    z[std::size_t(k) + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[std::size_t(k) + 1] < q) ++k;
    const int p = v[std::size_t(k)];
    d[std::size_t(q)] = double(q - p) * (q - p) + f[std::size_t(p)];
  }
  std::copy(d.begin(), d.end(), f.begin());
}

}  // namespace

TriangleMesh voxel_cavity(const std::vector<Eigen::Vector3d>& points,
                          const CavityOptions& options) {
  if (points.empty() || !(options.voxel > 0.0))
    throw std::invalid_argument("voxel_cavity: no points or a non-positive voxel");
  const double c = options.voxel;
  const double inner = options.clearance + std::sqrt(3.0) * c;
  const double outer = inner + std::max(options.thickness, c);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  const Eigen::Vector3d origin = box.min() - Eigen::Vector3d::Constant(outer + 2.0 * c);
  std::array<int, 3> size{};
  for (int a = 0; a < 3; ++a)
    size[std::size_t(a)] = int(std::ceil((box.max()[a] - origin[a] + outer + 2.0 * c) / c)) + 1;
  const auto index = [&](int i, int j, int k) {
    return (std::size_t(k) * std::size_t(size[1]) + std::size_t(j)) * std::size_t(size[0]) +
           std::size_t(i);
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> field(std::size_t(size[0]) * std::size_t(size[1]) * std::size_t(size[2]),
                            kInf);
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d g = (p - origin) / c;
    field[index(int(g.x()), int(g.y()), int(g.z()))] = 0.0;
  }
  // Separable transform: x, then y, then z lines.
  const int longest = *std::max_element(size.begin(), size.end());
  const auto line = static_cast<std::size_t>(longest);
  std::vector<double> f(line), d(line), z(line + 1);
  std::vector<int> v(line);
  for (int axis = 0; axis < 3; ++axis) {
    const int n = size[std::size_t(axis)];
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    f.resize(std::size_t(n));
    d.resize(std::size_t(n));
    for (int p = 0; p < size[std::size_t(a1)]; ++p)
      for (int q = 0; q < size[std::size_t(a2)]; ++q) {
        std::array<int, 3> at{};
        at[std::size_t(a1)] = p;
        at[std::size_t(a2)] = q;
        for (int t = 0; t < n; ++t) {
          at[std::size_t(axis)] = t;
          f[std::size_t(t)] = field[index(at[0], at[1], at[2])];
        }
        distance_transform_1d(f, d, v, z);
        for (int t = 0; t < n; ++t) {
          at[std::size_t(axis)] = t;
          field[index(at[0], at[1], at[2])] = f[std::size_t(t)];
        }
      }
  }
  const auto solid = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= size[0] || j >= size[1] || k >= size[2]) return false;
    const double distance = std::sqrt(field[index(i, j, k)]) * c;
    return distance >= inner && distance <= outer;
  };
  // The faces between shell voxels and free ones, merged greedily into rectangles per plane
  // and side (a tight cavity puts much of its shell near the plate, and the collision queries
  // cost by the triangles nearby): each rectangle is grown along u, then along w.
  MeshBuilder builder;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int nu = size[std::size_t(u)], nw = size[std::size_t(w)];
    for (const int side : {-1, 1})
      for (int layer = 0; layer < size[std::size_t(axis)]; ++layer) {
        std::vector<char> face(std::size_t(nu) * std::size_t(nw), 0);
        for (int b = 0; b < nw; ++b)
          for (int a = 0; a < nu; ++a) {
            std::array<int, 3> at{};
            at[std::size_t(axis)] = layer;
            at[std::size_t(u)] = a;
            at[std::size_t(w)] = b;
            if (!solid(at[0], at[1], at[2])) continue;
            at[std::size_t(axis)] += side;
            face[std::size_t(b) * std::size_t(nu) + std::size_t(a)] = !solid(at[0], at[1], at[2]);
          }
        const auto open = [&](int a, int b) {
          return face[std::size_t(b) * std::size_t(nu) + std::size_t(a)] != 0;
        };
        for (int b = 0; b < nw; ++b)
          for (int a = 0; a < nu; ++a) {
            if (!open(a, b)) continue;
            int a_end = a + 1;
            while (a_end < nu && open(a_end, b)) ++a_end;
            int b_end = b + 1;
            for (; b_end < nw; ++b_end) {
              bool row = true;
              for (int t = a; t < a_end && row; ++t) row = open(t, b_end);
              if (!row) break;
            }
            for (int bb = b; bb < b_end; ++bb)
              for (int t = a; t < a_end; ++t)
                face[std::size_t(bb) * std::size_t(nu) + std::size_t(t)] = 0;
            Eigen::Vector3d corner = origin, du = Eigen::Vector3d::Zero(),
                            dw = Eigen::Vector3d::Zero(), outward = Eigen::Vector3d::Zero();
            corner[axis] += c * (layer + (side > 0 ? 1 : 0));
            corner[u] += c * a;
            corner[w] += c * b;
            du[u] = c * (a_end - a);
            dw[w] = c * (b_end - b);
            outward[axis] = side;
            builder.quad_facing(corner, corner + du, corner + du + dw, corner + dw, outward);
          }
      }
  }
  return builder.mesh();
}

}  // namespace fprm::meshgen
