#include "fprm/geometry/triangle_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fprm {

namespace {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Closed 2D segments [a, b] and [c, d] share a point.
bool segments_intersect_2d(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient2d(c, d, a), d2 = orient2d(c, d, b);
  const double d3 = orient2d(a, b, c), d4 = orient2d(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on_segment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on [p, q], collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

// Closed 2D triangle (a, b, c) of either orientation contains p.
bool triangle_contains_2d(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const double s1 = orient2d(a, b, p), s2 = orient2d(b, c, p), s3 = orient2d(c, a, p);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

bool coplanar_triangles_intersect(const Vec3& normal, const Vec3 (&a)[3], const Vec3 (&b)[3]) {
  // Project onto the coordinate plane where the triangles have the largest area.
  Eigen::Index drop = 0;
  normal.cwiseAbs().maxCoeff(&drop);
  const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
  Vec2 p[3], q[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = Vec2(a[i][u], a[i][v]);
    q[i] = Vec2(b[i][u], b[i][v]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segments_intersect_2d(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3])) return true;
  return triangle_contains_2d(p[0], p[1], p[2], q[0]) ||
         triangle_contains_2d(q[0], q[1], q[2], p[0]);
}

// The interval where a triangle crosses the line of intersection of the two planes, as
// parameters along that line: `proj` are the vertex projections on the line, `dist` the signed
// distances of the vertices to the other plane. Returns false when all three are on the plane.
bool crossing_interval(const double (&proj)[3], const double (&dist)[3], double& lo, double& hi) {
  int lone;  // the vertex alone on its side of the plane
  if (dist[0] * dist[1] > 0)
    lone = 2;
  else if (dist[0] * dist[2] > 0)
    lone = 1;
  else if (dist[1] * dist[2] > 0 || dist[0] != 0)
    lone = 0;
  else if (dist[1] != 0)
    lone = 1;
  else if (dist[2] != 0)
    lone = 2;
  else
    return false;
  const int i = (lone + 1) % 3, j = (lone + 2) % 3;
  const double t1 = proj[lone] + (proj[i] - proj[lone]) * dist[lone] / (dist[lone] - dist[i]);
  const double t2 = proj[lone] + (proj[j] - proj[lone]) * dist[lone] / (dist[lone] - dist[j]);
  lo = std::min(t1, t2);
  hi = std::max(t1, t2);
  return true;
}

}  // namespace

bool triangles_intersect(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                         const Vec3& b1, const Vec3& b2) {
  const Vec3 na = (a1 - a0).cross(a2 - a0);
  const double db[3] = {na.dot(b0 - a0), na.dot(b1 - a0), na.dot(b2 - a0)};
  if ((db[0] > 0 && db[1] > 0 && db[2] > 0) || (db[0] < 0 && db[1] < 0 && db[2] < 0)) return false;
  const Vec3 nb = (b1 - b0).cross(b2 - b0);
  const double da[3] = {nb.dot(a0 - b0), nb.dot(a1 - b0), nb.dot(a2 - b0)};
  if ((da[0] > 0 && da[1] > 0 && da[2] > 0) || (da[0] < 0 && da[1] < 0 && da[2] < 0)) return false;
  const Vec3 a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  if (db[0] == 0 && db[1] == 0 && db[2] == 0) return coplanar_triangles_intersect(na, a, b);
  // Both triangles cross the line na x nb; project on its dominant axis (same order of
  // parameters, cheaper than a dot product).
  const Vec3 direction = na.cross(nb);
  Eigen::Index axis = 0;
  direction.cwiseAbs().maxCoeff(&axis);
  const double pa[3] = {a0[axis], a1[axis], a2[axis]}, pb[3] = {b0[axis], b1[axis], b2[axis]};
  double alo, ahi, blo, bhi;
  if (!crossing_interval(pa, da, alo, ahi) || !crossing_interval(pb, db, blo, bhi))
    return coplanar_triangles_intersect(na, a, b);
  return !(ahi < blo || bhi < alo);
}

double point_triangle_squared_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  // Inside the face: the distance to the plane, computed from the normal for accuracy.
  const Vec3 normal = ab.cross(ac);
  const double height = normal.dot(ap);
  return height * height / normal.squaredNorm();
}

double segment_segment_squared_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                        const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s, t;
  if (a == 0 && e == 0) return r.squaredNorm();
  if (a == 0) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

double triangle_squared_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                                 const Vec3& b1, const Vec3& b2) {
  if (triangles_intersect(a0, a1, a2, b0, b1, b2)) return 0.0;
  const Vec3 a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, point_triangle_squared_distance(a[i], b0, b1, b2));
    best = std::min(best, point_triangle_squared_distance(b[i], a0, a1, a2));
    for (int j = 0; j < 3; ++j)
      best = std::min(best,
                      segment_segment_squared_distance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
  }
  return best;
}

}  // namespace fprm
