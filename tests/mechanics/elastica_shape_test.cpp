// The elastica's shape as geometry carries it: one vertex count per plate, derived from the
// curvature limit and the mesh tolerance, its polylines meshed, sampled, weighed and checked for
// self-contact by their own rules, and the elastic limits bounded along the blend of two.

#include "fprm/mechanics/elastica_shape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fprm/geometry/input_error.hpp"
#include "fprm/mechanics/elastic_limits_along_blend.hpp"
#include "fprm/mechanics/elastica_midline.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {
namespace {

Plate elastica_belt() {
  Plate plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), 16};
  plate.model = PlateModel::elastica;
  return plate;
}

// The chords of the arc of curvature k from the origin, tangent to x1 there: K vertices at
// equal arc length over the plate's length.
Eigen::Matrix2Xd arc(double k, double length, int vertices) {
  Eigen::Matrix2Xd points(2, vertices);
  for (int j = 0; j < vertices; ++j) {
    const double s = length * j / (vertices - 1);
    points.col(j) << std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k;
  }
  return points;
}

// Chords of l = L / K may be at most sqrt(8 (tau - 1e-6 L) / kappa_max) long: for the belt
// (kappa_max = 24 /m, tau = 0.1 mm) 5.76 mm, so 86.8 segments, and the next power of two.
TEST(ElasticaShape, SegmentsComeFromTheCurvatureLimitAndTheTolerance) {
  const Plate belt = elastica_belt();
  EXPECT_EQ(elastica_shape_segments(belt, 1e-4), 128);
  EXPECT_EQ(elastica_shape_segments(belt, 2e-4), 64);  // 61.4 segments
  EXPECT_EQ(elastica_shape_segments(belt, 0.01), 16);  // the fewest
  EXPECT_LE(polyline_shape_error(belt, 129), 1e-4);
  EXPECT_GT(polyline_shape_error(belt, 65), 1e-4);
  EXPECT_THROW(elastica_shape_segments(belt, 1e-7), InputError);
  // RK4 steps: 10 kappa_max L = 120 for the belt, so its 128 segments; a thinner plate more.
  EXPECT_EQ(elastica_shape_options(belt, 128).steps, 128);
  EXPECT_EQ(elastica_shape_options(belt, 16).steps, 128);
  EXPECT_EQ(elastica_shape_options(belt, 1024).steps, 1024);
  Plate foil = belt;
  foil.thickness = 0.0001;  // kappa_max = 120 /m: 600 steps
  EXPECT_EQ(elastica_shape_options(foil, 128).steps, 1024);
}

// The shape is the trace's nodes, so its chords keep the bound: on the tightest admissible
// buckle of the belt every point of a 16 times finer trace is within polyline_shape_error.
TEST(ElasticaShape, ShapeIsTheTracesNodesWithinTheBound) {
  const Plate belt = elastica_belt();
  const ElasticaSolver solver(belt, elastica_shape_options(belt, 128));
  const ElasticaSolution buckle = solver.solve(Grasp{0.3, 0.0, 0.0});
  ASSERT_TRUE(buckle.converged && buckle.stable);
  ASSERT_LE(buckle.max_curvature, belt.curvature_limit());
  const Eigen::Matrix2Xd shape = elastica_shape(buckle, 128);
  ASSERT_EQ(shape.cols(), 129);
  const Eigen::Index stride = (buckle.nodes.cols() - 1) / 128;
  EXPECT_EQ(shape.col(32), buckle.nodes.col(32 * stride));
  ElasticaOptions fine;
  fine.steps = 16 * 512;
  const ElasticaSolution traced =
      ElasticaSolver(belt, fine).integrate(buckle.curvature[0], buckle.force);
  double deviation = 0.0;
  for (Eigen::Index j = 0; j < traced.nodes.cols(); ++j) {
    const double at = 128.0 * j / (traced.nodes.cols() - 1);
    const Eigen::Index k = std::min<Eigen::Index>(static_cast<Eigen::Index>(at), 127);
    const Eigen::Vector2d a = shape.col(k), b = shape.col(k + 1), p = traced.nodes.col(j);
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    deviation = std::max(deviation, (p - a - t * (b - a)).norm());
  }
  EXPECT_LE(deviation, polyline_shape_error(belt, 129));
  EXPECT_GT(deviation, 0.1 * polyline_shape_error(belt, 129));
  EXPECT_THROW(elastica_shape(buckle, 100), std::invalid_argument);
}

TEST(ElasticaShape, ArcsWeighAndFaceAsTheirCurve) {
  const Plate belt = elastica_belt();
  const double k = 4.0, l = belt.length / 128;
  const Eigen::Matrix2Xd chords = arc(k, belt.length, 129);
  EXPECT_NEAR(polyline_bending_energy(belt, chords),
              0.5 * belt.bending_stiffness() * k * k * (belt.length - l), 1e-12);
  const Eigen::Matrix2Xd normals = polyline_vertex_normals(chords);
  for (int j = 1; j < 128; ++j)  // the bisector of two chords is the arc's normal at the vertex
    EXPECT_NEAR(normals.col(j).dot(Eigen::Vector2d(-std::sin(k * j * l), std::cos(k * j * l))), 1.0,
                1e-12);
  const Eigen::Matrix2Xd halfway = shape_samples(belt, chords, 3);
  EXPECT_LT((halfway.col(1) - chords.col(64)).norm(), 1e-15);
  EXPECT_LT((halfway.col(2) - chords.col(128)).norm(), 1e-15);
}

// The blend's curvature bound is at least the turning per length of every blend sampled
// densely, equals it for a = b, and fails a blend through a kink beyond the limit.
TEST(ElasticaShape, BlendBoundHoldsOverDenseSamples) {
  const Plate belt = elastica_belt();
  const Eigen::Matrix2Xd a = arc(4.0, belt.length, 129);
  Eigen::Matrix2Xd b = arc(6.0, belt.length, 129);
  b.row(1) += 0.002 * Eigen::RowVectorXd::LinSpaced(129, 0.0, 1.0).array().square().matrix();
  const auto turning = [&](const Eigen::Matrix2Xd& p) {
    double most = 0.0;
    for (int j = 1; j < 128; ++j) {
      const Eigen::Vector2d e1 = p.col(j) - p.col(j - 1), e2 = p.col(j + 1) - p.col(j);
      most = std::max(most, std::abs(std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2))));
    }
    return most * 128 / belt.length;
  };
  const BlendElasticBound bound = elastica_limits_along_blend(belt, a, b);
  double sampled = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = i / 1000.0;
    sampled = std::max(sampled, turning((1.0 - s) * a + s * b));
  }
  EXPECT_GE(bound.max_curvature, sampled);
  EXPECT_LE(bound.max_curvature, sampled * (1.0 + 1e-6));
  EXPECT_TRUE(bound.within);
  EXPECT_EQ(bound.max_strain, 0.0);
  EXPECT_NEAR(elastica_limits_along_blend(belt, a, a).max_curvature, 4.0, 1e-9);

  // Blends of arcs with their vertices moved at random: wherever over s the turning peaks, at an
  // end or inside, the bound is it.
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> jitter(-3e-4, 3e-4);
  for (int pair = 0; pair < 40; ++pair) {
    Eigen::Matrix2Xd p = arc(2.0 + pair % 5, belt.length, 129),
                     q = arc(6.0 - pair % 4, belt.length, 129);
    for (Eigen::Index j = 1; j < 129; ++j)
      for (Eigen::Matrix2Xd* m : {&p, &q})
        m->col(j) += Eigen::Vector2d(jitter(engine), jitter(engine));
    double most = 0.0;
    for (int i = 0; i <= 400; ++i)
      most = std::max(most, turning((1.0 - i / 400.0) * p + i / 400.0 * q));
    const double bounded = elastica_limits_along_blend(belt, p, q).max_curvature;
    EXPECT_GE(bounded * (1.0 + 1e-12), most) << "pair " << pair;  // exact up to roundoff
    EXPECT_LE(bounded, most * 1.001) << "pair " << pair;
  }

  Eigen::Matrix2Xd kinked = a;
  kinked.row(1).rightCols(64).array() +=
      0.01 * Eigen::ArrayXd::LinSpaced(64, 1.0, 64.0).transpose();
  EXPECT_FALSE(elastica_limits_along_blend(belt, a, kinked).within);
}

// A hairpin whose straight arms' midlines are 0.3 mm apart, less than the 0.5 mm thickness: the
// polyline's bound is at most that, and a flat polyline keeps far more than the thickness.
TEST(ElasticaShape, SelfDistanceOfAPolylineIsALowerBound) {
  const Plate belt = elastica_belt();
  const double l = belt.length / 128, gap = 0.0003;
  Eigen::Matrix2Xd hairpin(2, 129);
  for (int j = 0; j < 129; ++j)
    if (j <= 64)
      hairpin.col(j) << j * l, 0.0;
    else
      hairpin.col(j) << 64 * l - std::sqrt(l * l - gap * gap) - (j - 65) * l, gap;
  const double self = shape_self_distance(belt, hairpin);
  EXPECT_LE(self, gap);
  EXPECT_GT(self, gap - 2.0 * polyline_shape_error(belt, 129) - 1e-12);
  EXPECT_GT(shape_self_distance(belt, arc(1e-6, belt.length, 129)), belt.thickness);
}

}  // namespace
}  // namespace fprm
