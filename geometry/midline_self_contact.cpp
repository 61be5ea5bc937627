#include "fprm/geometry/midline_self_contact.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fprm {

namespace {

// Segments per leaf of the tree over the polyline: leaf pairs are compared segment by segment.
constexpr int kLeafSegments = 4;
// Most polyline segments compared: 4096 keep a 16-point hairpin at the curvature limit of a
// 0.5 mm steel belt within h/10 and cost ~1 ms at worst.
constexpr int kMaxSegments = 4096;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double point_segment_squared(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

double segment_squared_distance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
  const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 0.0;
  return std::min({point_segment_squared(a0, b0, b1), point_segment_squared(a1, b0, b1),
                   point_segment_squared(b0, a0, a1), point_segment_squared(b1, a0, a1)});
}

double box_squared_distance(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b) {
  const Eigen::Vector2d gap =
      (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(Eigen::Vector2d::Zero());
  return gap.squaredNorm();
}

// A range of the polyline's segments [begin, end) and the box of their points; an inner range
// has its halves at `left` and `right`, a leaf -1.
struct SegmentRange {
  int begin = 0, end = 0;
  int left = -1, right = -1;
  Eigen::AlignedBox2d box;
};

int build_ranges(const Eigen::Matrix2Xd& points, int begin, int end,
                 std::vector<SegmentRange>& ranges) {
  const int index = static_cast<int>(ranges.size());
  ranges.push_back({begin, end, -1, -1, {}});
  if (end - begin <= kLeafSegments) {
    Eigen::AlignedBox2d box;
    for (int k = begin; k <= end; ++k) box.extend(points.col(k));
    ranges[index].box = box;
  } else {
    const int middle = begin + (end - begin) / 2;
    const int left = build_ranges(points, begin, middle, ranges);
    const int right = build_ranges(points, middle, end, ranges);
    ranges[index].left = left;
    ranges[index].right = right;
    ranges[index].box = ranges[left].box.merged(ranges[right].box);
  }
  return index;
}

void add_directions(const ControlPoints& shape, std::vector<double>& angles) {
  const double scale = shape.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i + 1 < shape.cols(); ++i) {
    const Eigen::Vector2d d = shape.col(i + 1) - shape.col(i);
    if (d.norm() > 1e-14 * scale) angles.push_back(std::atan2(d.y(), d.x()));
  }
}

}  // namespace

bool tangent_cone_narrow(const ControlPoints& shape, const ControlPoints* other) {
  std::vector<double> angles;
  add_directions(shape, angles);
  if (other) add_directions(*other, angles);
  if (angles.size() < 2) return true;
  std::sort(angles.begin(), angles.end());
  // The cone is the circle less its widest gap between consecutive directions.
  double widest = angles.front() + 2.0 * std::numbers::pi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i)
    widest = std::max(widest, angles[i] - angles[i - 1]);
  return 2.0 * std::numbers::pi - widest < 2.0 * std::numbers::pi / 3.0;
}

double self_distance(const BezierCurve& midline, const SelfDistanceOptions& options) {
  if (!(options.neighbourhood > 0.0))
    throw std::invalid_argument("self_distance: the neighbourhood must be positive");
  if (!(options.tolerance > 0.0))
    throw std::invalid_argument("self_distance: the tolerance must be positive");
  // A narrow cone makes every chord at least half its arc: pairs that are not neighbours are
  // at least neighbourhood / 2 apart.
  if (options.neighbourhood / 2.0 >= options.cap && tangent_cone_narrow(midline.control_points()))
    return options.neighbourhood / 2.0;

  // Segments so that the polyline stays within the tolerance (plate_length_segments' bound),
  // at most kMaxSegments: beyond, the tolerance the segments reach is used instead.
  const ControlPoints& p = midline.control_points();
  const int n = midline.degree();
  double bend = 0.0;
  for (int j = 0; j + 2 <= n; ++j)
    bend = std::max(bend, (p.col(j + 2) - 2.0 * p.col(j + 1) + p.col(j)).norm());
  const double second = n * (n - 1) * bend;  // bounds |B''|
  const int segments = static_cast<int>(std::clamp(
      std::ceil(std::sqrt(second / (8.0 * options.tolerance))), 1.0, double(kMaxSegments)));
  const double tolerance = second / (8.0 * segments * segments);
  return polyline_self_distance(midline.sample(segments + 1), tolerance, options);
}

double polyline_self_distance(const Eigen::Matrix2Xd& points, double tolerance,
                              const SelfDistanceOptions& options) {
  if (!(options.neighbourhood > 0.0))
    throw std::invalid_argument("self_distance: the neighbourhood must be positive");
  if (!(tolerance >= 0.0)) throw std::invalid_argument("self_distance: negative tolerance");
  if (points.cols() < 2) throw std::invalid_argument("self_distance: need at least 2 points");
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const int segments = static_cast<int>(points.cols()) - 1;
  std::vector<double> arc(segments + 1, 0.0);
  for (int k = 0; k < segments; ++k)
    arc[k + 1] = arc[k] + (points.col(k + 1) - points.col(k)).norm();
  // Segment pairs whose nearest points are at least half the neighbourhood apart along the
  // polyline are compared: every pair of curve points a neighbourhood apart lies on one.
  const double separation = options.neighbourhood / 2.0;
  const auto apart = [&](int i, int j) { return arc[j] - arc[i + 1] >= separation; };

  // Pairs of segment ranges are refined while some pair of theirs is apart and their boxes are
  // closer than the best distance so far: the least distance over all pairs apart (or the
  // cap), without comparing the many pairs that are far apart in space.
  if (!apart(0, segments - 1)) return kInfinity;  // the most apart pair is not
  thread_local std::vector<SegmentRange> ranges;
  thread_local std::vector<std::pair<int, int>> stack;
  ranges.clear();
  build_ranges(points, 0, segments, ranges);
  const double reach = options.cap + 2.0 * tolerance;
  double best = std::isfinite(reach) ? reach * reach : kInfinity;
  stack.assign(1, {0, 0});
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const SegmentRange& A = ranges[a];
    const SegmentRange& B = ranges[b];
    // A is B or lies before it; its first and B's last segment are its most apart pair.
    if (!apart(A.begin, B.end - 1) || box_squared_distance(A.box, B.box) >= best) continue;
    if (A.left < 0 && B.left < 0) {
      for (int i = A.begin; i < A.end; ++i)
        for (int j = std::max(B.begin, i + 1); j < B.end; ++j)
          if (apart(i, j))
            best = std::min(best, segment_squared_distance(points.col(i), points.col(i + 1),
                                                           points.col(j), points.col(j + 1)));
    } else if (a == b) {
      stack.push_back({A.left, A.left});
      stack.push_back({A.left, A.right});
      stack.push_back({A.right, A.right});
    } else if (B.left < 0 || (A.left >= 0 && A.end - A.begin >= B.end - B.begin)) {
      stack.push_back({A.left, b});
      stack.push_back({A.right, b});
    } else {
      stack.push_back({a, B.left});
      stack.push_back({a, B.right});
    }
  }
  return std::max(0.0, std::sqrt(best) - 2.0 * tolerance);
}

}  // namespace fprm
