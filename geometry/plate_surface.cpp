#include "fprm/geometry/plate_surface.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

// Point B(u) and derivative B'(u) by de Casteljau: after n - 1 levels the two remaining points
// Q0, Q1 give B = (1 - u) Q0 + u Q1 and B' = n (Q1 - Q0). `work` is scratch of n + 1 points.
void evaluate_with_tangent(const ControlPoints& p, double u, std::vector<Eigen::Vector2d>& work,
                           Eigen::Vector2d& point, Eigen::Vector2d& tangent) {
  const int n = static_cast<int>(p.cols()) - 1;
  for (int i = 0; i <= n; ++i) work[i] = p.col(i);
  const double v = 1.0 - u;
  for (int level = n; level > 1; --level)
    for (int i = 0; i < level; ++i) work[i] = v * work[i] + u * work[i + 1];
  point = v * work[0] + u * work[1];
  tangent = n * (work[1] - work[0]);
}

}  // namespace

int plate_length_segments(const BezierCurve& midline, double chordal_tolerance, int max_segments) {
  if (!(chordal_tolerance > 0.0))
    throw InputError("", "chordal_tolerance", number_text(chordal_tolerance),
                     "must be a positive length in metres");
  const ControlPoints& p = midline.control_points();
  const int n = midline.degree();
  double second = 0.0;
  for (int i = 0; i + 2 <= n; ++i)
    second = std::max(second, (p.col(i + 2) - 2.0 * p.col(i + 1) + p.col(i)).norm());
  const double bound = n * (n - 1) * second;
  const double segments = std::ceil(std::sqrt(bound / (8.0 * chordal_tolerance)));
  if (!(segments <= max_segments))
    throw InputError("", "chordal_tolerance", number_text(chordal_tolerance),
                     "needs " + number_text(segments) + " segments along the plate, more than " +
                         std::to_string(max_segments));
  return std::max(1, static_cast<int>(segments));
}

namespace {

void require_meshable(double width, const PlateMeshOptions& options) {
  if (!(width > 0.0))
    throw InputError("", "width", std::to_string(width), "must be a positive length in metres");
  if (options.width_segments < 1)
    throw InputError("", "width_segments", std::to_string(options.width_segments),
                     "must be at least 1");
  if (options.solid && !(options.thickness > 0.0))
    throw InputError("", "thickness", std::to_string(options.thickness),
                     "a solid plate needs a positive thickness in metres");
}

// The grid of quads over the midline rows `points` (2 x (nu + 1)), each sheet row offset along
// its unit `normals` column for a solid.
TriangleMesh triangulate_rows(const Eigen::Matrix2Xd& points, const Eigen::Matrix2Xd& normals,
                              double width, const PlateMeshOptions& options) {
  const int nu = static_cast<int>(points.cols()) - 1;
  const int nw = options.width_segments;
  const int row = nw + 1;
  const int sheet = (nu + 1) * row;
  const int sheets = options.solid ? 2 : 1;

  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(sheet) * sheets, 3);
  const double half = 0.5 * options.thickness;
  for (int i = 0; i <= nu; ++i) {
    const Eigen::Vector2d point = points.col(i);
    const Eigen::Vector2d normal = normals.col(i);
    for (int s = 0; s < sheets; ++s) {
      // Sheet 0 is the midline surface (open plate) or the +h/2 side; sheet 1 the -h/2 side.
      const Eigen::Vector2d at =
          options.solid ? Eigen::Vector2d(point + (s == 0 ? half : -half) * normal) : point;
      for (int j = 0; j <= nw; ++j)
        mesh.vertices.row(s * sheet + i * row + j) << at.x(), -0.5 * width + width * j / nw, at.y();
    }
  }

  const int sheet_faces = 2 * nu * nw;
  const int wall_faces = options.solid ? 4 * nu + 4 * nw : 0;
  mesh.faces.resize(sheets * sheet_faces + wall_faces, 3);
  int face = 0;
  // Quad a b c d, counter-clockwise around its outward normal (b - a) x (d - a).
  auto quad = [&](int a, int b, int c, int d) {
    mesh.faces.row(face++) << a, b, c;
    mesh.faces.row(face++) << a, c, d;
  };
  auto top = [&](int i, int j) { return i * row + j; };
  auto bottom = [&](int i, int j) { return sheet + i * row + j; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nw; ++j) quad(top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1));
  if (options.solid) {
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nw; ++j)
        quad(bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1), bottom(i + 1, j));
    for (int i = 0; i < nu; ++i) {
      quad(bottom(i, 0), bottom(i + 1, 0), top(i + 1, 0), top(i, 0));      // x2 = -W/2
      quad(top(i, nw), top(i + 1, nw), bottom(i + 1, nw), bottom(i, nw));  // x2 = +W/2
    }
    for (int j = 0; j < nw; ++j) {
      quad(top(0, j), top(0, j + 1), bottom(0, j + 1), bottom(0, j));      // u = 0 end
      quad(bottom(nu, j), bottom(nu, j + 1), top(nu, j + 1), top(nu, j));  // u = 1 end
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh triangulate_plate(const BezierCurve& midline, double width,
                               const PlateMeshOptions& options) {
  require_meshable(width, options);
  const int nu =
      plate_length_segments(midline, options.chordal_tolerance, options.max_length_segments);
  Eigen::Matrix2Xd points(2, nu + 1), normals(2, nu + 1);
  std::vector<Eigen::Vector2d> work(midline.control_points().cols());
  for (int i = 0; i <= nu; ++i) {
    Eigen::Vector2d point, tangent;
    evaluate_with_tangent(midline.control_points(), static_cast<double>(i) / nu, work, point,
                          tangent);
    points.col(i) = point;
    normals.col(i) = Eigen::Vector2d(-tangent.y(), tangent.x()).normalized();
  }
  return triangulate_rows(points, normals, width, options);
}

TriangleMesh triangulate_polyline_plate(const Eigen::Matrix2Xd& points,
                                        const Eigen::Matrix2Xd& normals, double width,
                                        const PlateMeshOptions& options) {
  require_meshable(width, options);
  if (points.cols() < 2 || normals.cols() != points.cols())
    throw InputError("", "midline", std::to_string(points.cols()) + " points",
                     "a polyline midline needs at least 2 points and one normal per point");
  return triangulate_rows(points, normals, width, options);
}

}  // namespace fprm
