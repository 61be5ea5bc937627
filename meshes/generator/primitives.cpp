#include "meshes/generator/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fprm::meshgen {

namespace {

using Eigen::Vector3d;

// Faces of the box [lo, hi] normal to the axes; `sign` +1 faces out of the box (a solid), -1
// into it (the wall of a cavity). Faces normal to x can be left out to be replaced by rings.
void add_box_faces(MeshBuilder& builder, const Vector3d& lo, const Vector3d& hi, double sign,
                   bool with_min_x, bool with_max_x) {
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if (axis == 0 && ((side == 0 && !with_min_x) || (side == 1 && !with_max_x))) continue;
      Vector3d corner[4];
      const int cycle[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side ? hi[axis] : lo[axis];
        corner[k][b] = cycle[k][0] ? hi[b] : lo[b];
        corner[k][c] = cycle[k][1] ? hi[c] : lo[c];
      }
      const Vector3d normal = sign * (side ? 1.0 : -1.0) * Vector3d::Unit(axis);
      builder.quad_facing(corner[0], corner[1], corner[2], corner[3], normal);
    }
  }
}

Vector3d at_x(double x, double y, double z) { return {x, y, z}; }

// The plane x = `x` between the rectangle `outer` and the hole `hole` inside it, as 4 quads.
void add_face_with_hole(MeshBuilder& builder, double x, const RectYZ& outer, const RectYZ& hole,
                        double normal_x) {
  const Vector3d o[4] = {at_x(x, outer.lo.x(), outer.lo.y()), at_x(x, outer.hi.x(), outer.lo.y()),
                         at_x(x, outer.hi.x(), outer.hi.y()), at_x(x, outer.lo.x(), outer.hi.y())};
  const Vector3d h[4] = {at_x(x, hole.lo.x(), hole.lo.y()), at_x(x, hole.hi.x(), hole.lo.y()),
                         at_x(x, hole.hi.x(), hole.hi.y()), at_x(x, hole.lo.x(), hole.hi.y())};
  for (int k = 0; k < 4; ++k) {
    const int next = (k + 1) % 4;
    builder.quad_facing(o[k], o[next], h[next], h[k], Vector3d(normal_x, 0.0, 0.0));
  }
}

// The four walls of a rectangular hole running along x from x0 to x1, facing into the hole.
void add_hole_walls(MeshBuilder& builder, double x0, double x1, const RectYZ& hole) {
  const Eigen::Vector2d corner[4] = {{hole.lo.x(), hole.lo.y()},
                                     {hole.hi.x(), hole.lo.y()},
                                     {hole.hi.x(), hole.hi.y()},
                                     {hole.lo.x(), hole.hi.y()}};
  const Eigen::Vector2d centre = 0.5 * (hole.lo + hole.hi);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& p = corner[k];
    const Eigen::Vector2d& q = corner[(k + 1) % 4];
    const Eigen::Vector2d inward = centre - 0.5 * (p + q);
    builder.quad_facing(at_x(x0, p.x(), p.y()), at_x(x0, q.x(), q.y()), at_x(x1, q.x(), q.y()),
                        at_x(x1, p.x(), p.y()), Vector3d(0.0, inward.x(), inward.y()));
  }
}

RectYZ yz_extent(const Vector3d& lo, const Vector3d& hi) {
  return {{lo.y(), lo.z()}, {hi.y(), hi.z()}};
}

// Centreline stations of a tube: points and unit tangents.
struct Station {
  Vector3d point;
  Vector3d tangent;
};

std::vector<Station> centreline(const std::vector<Vector3d>& corners, double bend_radius) {
  if (corners.size() < 2) throw std::invalid_argument("a tube needs at least two corners");
  std::vector<Vector3d> direction;
  std::vector<double> length;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const Vector3d d = corners[i + 1] - corners[i];
    length.push_back(d.norm());
    direction.push_back(d.normalized());
  }
  std::vector<double> setback(corners.size(), 0.0);  // fillet tangent length at each corner
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const double angle = std::acos(std::clamp(direction[i - 1].dot(direction[i]), -1.0, 1.0));
    setback[i] = bend_radius * std::tan(0.5 * angle);
  }
  for (std::size_t i = 0; i + 1 < corners.size(); ++i)
    if (setback[i] + setback[i + 1] > length[i])
      throw std::invalid_argument("tube bends overlap: a segment is too short");

  std::vector<Station> stations{{corners.front(), direction.front()}};
  constexpr double kMaxBendStep = std::numbers::pi / 16.0;
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    const Vector3d& d0 = direction[i - 1];
    const Vector3d& d1 = direction[i];
    const double angle = std::acos(std::clamp(d0.dot(d1), -1.0, 1.0));
    if (angle < 1e-9) continue;
    const Vector3d start = corners[i] - setback[i] * d0;
    const Vector3d n = (d1 - d1.dot(d0) * d0).normalized();  // towards the bend centre
    const Vector3d centre = start + bend_radius * n;
    const int steps = static_cast<int>(std::ceil(angle / kMaxBendStep));
    for (int k = 0; k <= steps; ++k) {
      const double phi = angle * k / steps;
      stations.push_back({centre + bend_radius * (-std::cos(phi) * n + std::sin(phi) * d0),
                          std::sin(phi) * n + std::cos(phi) * d0});
    }
  }
  stations.push_back({corners.back(), direction.back()});
  return stations;
}

}  // namespace

TriangleMesh box(const Vector3d& lo, const Vector3d& hi) {
  MeshBuilder builder;
  add_box_faces(builder, lo, hi, 1.0, true, true);
  return builder.mesh();
}

TriangleMesh slab_with_hole(const Vector3d& lo, const Vector3d& hi, const RectYZ& hole) {
  MeshBuilder builder;
  add_box_faces(builder, lo, hi, 1.0, false, false);
  add_face_with_hole(builder, lo.x(), yz_extent(lo, hi), hole, -1.0);
  add_face_with_hole(builder, hi.x(), yz_extent(lo, hi), hole, 1.0);
  add_hole_walls(builder, lo.x(), hi.x(), hole);
  return builder.mesh();
}

TriangleMesh hollow_box(const Vector3d& lo, const Vector3d& hi, double wall,
                        const RectYZ& opening) {
  const Vector3d inner_lo = lo + Vector3d::Constant(wall);
  const Vector3d inner_hi = hi - Vector3d::Constant(wall);
  MeshBuilder builder;
  add_box_faces(builder, lo, hi, 1.0, false, true);
  add_face_with_hole(builder, lo.x(), yz_extent(lo, hi), opening, -1.0);
  add_box_faces(builder, inner_lo, inner_hi, -1.0, false, true);
  add_face_with_hole(builder, inner_lo.x(), yz_extent(inner_lo, inner_hi), opening, 1.0);
  add_hole_walls(builder, lo.x(), inner_lo.x(), opening);
  return builder.mesh();
}

TriangleMesh tube(const std::vector<Vector3d>& corners, double radius, double bend_radius,
                  int ring_segments) {
  if (bend_radius <= radius) throw std::invalid_argument("tube bend radius must exceed its radius");
  const std::vector<Station> stations = centreline(corners, bend_radius);
  // Parallel transport of a normal along the centreline keeps the rings untwisted.
  const Vector3d& t0 = stations.front().tangent;
  Vector3d normal = t0.unitOrthogonal();
  MeshBuilder builder;
  std::vector<std::vector<int>> rings;
  for (const Station& station : stations) {
    normal = (normal - normal.dot(station.tangent) * station.tangent).normalized();
    const Vector3d binormal = station.tangent.cross(normal);
    std::vector<int> ring;
    for (int j = 0; j < ring_segments; ++j) {
      const double a = 2.0 * std::numbers::pi * j / ring_segments;
      ring.push_back(
          builder.vertex(station.point + radius * (std::cos(a) * normal + std::sin(a) * binormal)));
    }
    rings.push_back(std::move(ring));
  }
  const int first_centre = builder.vertex(stations.front().point);
  const int last_centre = builder.vertex(stations.back().point);
  for (int j = 0; j < ring_segments; ++j) {
    const int next = (j + 1) % ring_segments;
    builder.triangle(first_centre, rings.front()[next], rings.front()[j]);
    builder.triangle(last_centre, rings.back()[j], rings.back()[next]);
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
      builder.triangle(rings[i][j], rings[i][next], rings[i + 1][next]);
      builder.triangle(rings[i][j], rings[i + 1][next], rings[i + 1][j]);
    }
  }
  return builder.mesh();
}

TriangleMesh round_tube(const std::vector<Eigen::Vector3d>& corners, double radius,
                        double bend_radius) {
  const double half_angle = std::acos(1.0 - kTubeChordTolerance / radius);
  const int segments = std::max(12, static_cast<int>(std::ceil(std::numbers::pi / half_angle)));
  return tube(corners, radius, bend_radius, segments);
}

}  // namespace fprm::meshgen
