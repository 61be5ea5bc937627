#pragma once
// Small meshes built in code for the geometry tests: boxes, tubes, planes, plate midlines.

#include <cmath>
#include <numbers>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm::test {

/// Closed box [lo, hi], 12 outward-facing triangles.
inline TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    mesh.vertices.row(i) << (i & 1 ? hi.x() : lo.x()), (i & 2 ? hi.y() : lo.y()),
        (i & 4 ? hi.z() : lo.z());
  mesh.faces.resize(12, 3);
  mesh.faces << 0, 2, 1, 1, 2, 3,  // z = lo
      4, 5, 6, 5, 7, 6,            // z = hi
      0, 1, 4, 1, 5, 4,            // y = lo
      2, 6, 3, 3, 6, 7,            // y = hi
      0, 4, 2, 2, 4, 6,            // x = lo
      1, 3, 5, 3, 7, 5;            // x = hi
  return mesh;
}

/// Square of side `size` in the plane z = height, centred on the z axis, normal +z.
inline TriangleMesh plane_mesh(double size, double height) {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  const double h = 0.5 * size;
  mesh.vertices << -h, -h, height, h, -h, height, h, h, height, -h, h, height;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}

/// Closed prism approximating a cylinder of `radius` along the y axis, y in [-length/2,
/// length/2], `segments` sides, one ring vertex at the top (x = 0, z = radius), capped ends.
inline TriangleMesh cylinder_mesh(double radius, double length, int segments) {
  TriangleMesh mesh;
  mesh.vertices.resize(2 * segments + 2, 3);
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? -0.5 * length : 0.5 * length;
    for (int k = 0; k < segments; ++k) {
      const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * k / segments;
      mesh.vertices.row(s * segments + k) << radius * std::cos(a), y, radius * std::sin(a);
    }
    mesh.vertices.row(2 * segments + s) << 0.0, y, 0.0;
  }
  mesh.faces.resize(4 * segments, 3);
  int f = 0;
  for (int k = 0; k < segments; ++k) {
    const int a = k, b = (k + 1) % segments, c = segments + k, d = segments + (k + 1) % segments;
    mesh.faces.row(f++) << a, b, d;
    mesh.faces.row(f++) << a, d, c;
    mesh.faces.row(f++) << 2 * segments, b, a;
    mesh.faces.row(f++) << 2 * segments + 1, c, d;
  }
  return mesh;
}

/// Eight control points of a smooth S-shaped midline of about `length` (m) along x1.
inline BezierCurve s_curve(double length) {
  ControlPoints p(2, 8);
  const double h = length / 7;
  p << 0, h, 2 * h, 3 * h, 4 * h, 5 * h, 6 * h, 7 * h,  //
      0, 0, 0.15 * length, 0.2 * length, -0.05 * length, -0.2 * length, -0.1 * length,
      -0.1 * length;
  return BezierCurve(p);
}

/// Straight midline of `length` along x1 (n + 1 = 8 control points).
inline BezierCurve straight_line(double length) {
  ControlPoints p(2, 8);
  for (int i = 0; i < 8; ++i) p.col(i) << length * i / 7, 0.0;
  return BezierCurve(p);
}

}  // namespace fprm::test
