#include "fprm/io/scene_renderer.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "fprm/io/render_camera.hpp"
#include "fprm/io/render_frames.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

// A square of side `side` centred at `centre` in the plane x = centre.x (normal along x).
TriangleMesh square_facing_x(const Eigen::Vector3d& centre, double side) {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  const double h = side / 2;
  mesh.vertices << centre.x(), centre.y() - h, centre.z() - h,  //
      centre.x(), centre.y() + h, centre.z() - h,               //
      centre.x(), centre.y() + h, centre.z() + h,               //
      centre.x(), centre.y() - h, centre.z() + h;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}

// Looking along +x from the origin with a 60 degree field of view.
Camera camera_along_x() {
  Camera camera;
  camera.eye = Eigen::Vector3d::Zero();
  camera.forward = Eigen::Vector3d::UnitX();
  camera.up = Eigen::Vector3d::UnitZ();
  camera.right = camera.forward.cross(camera.up);
  camera.vertical_field_of_view = M_PI / 3;
  camera.aspect = 1.0;
  return camera;
}

Eigen::Vector3d pixel_colour(const RgbImage& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

TEST(RenderCamera, ProjectInvertsRayDirection) {
  const Camera camera = frame_camera(
      Eigen::AlignedBox3d(Eigen::Vector3d(-1, 0, 2), Eigen::Vector3d(0.5, 0.3, 2.1)), 4.0 / 3.0);
  for (const auto& [px, py] : {std::pair{0.5, 0.5}, {80.0, 60.0}, {159.5, 3.25}}) {
    const Eigen::Vector3d point = camera.eye + 2.5 * camera.ray_direction(px, py, 160, 120);
    EXPECT_TRUE(test::near(camera.project(point, 160, 120), Eigen::Vector2d(px, py), 1e-9));
  }
}

// Every point inside the inner 1/margin of the image, one touching it (within 0.1 %), and the
// projections' extent centred to 1 % of the image.
void expect_tightly_framed(const Eigen::Matrix3Xd& points, double aspect) {
  const int height = 300, width = static_cast<int>(std::lround(height * aspect));
  const FramingOptions options;
  const Camera camera = frame_camera(points, double(width) / height, options);
  EXPECT_NEAR(camera.forward.dot(camera.right), 0.0, 1e-12);
  EXPECT_NEAR(camera.forward.dot(camera.up), 0.0, 1e-12);
  EXPECT_GT(camera.up.z(), 0.0);  // world z shows as up in the picture
  Eigen::Array2d low = Eigen::Array2d::Constant(1e300), high = -low;
  double reach = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector2d p = camera.project(points.col(i), width, height);
    const Eigen::Array2d r((p.x() - width / 2.0) / (width / 2.0),
                           (p.y() - height / 2.0) / (height / 2.0));
    low = low.min(r);
    high = high.max(r);
    reach = std::max(reach, r.abs().maxCoeff());
  }
  EXPECT_LE(reach, 1 / options.margin + 1e-9);
  EXPECT_NEAR(reach, 1 / options.margin, 1e-3) << "aspect " << aspect;
  EXPECT_LT((0.5 * (low + high)).abs().maxCoeff(), 0.02) << "aspect " << aspect;
}

TEST(RenderCamera, FramesABoxTightlyAndCentred) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0.2, -0.1, 0.0), Eigen::Vector3d(0.9, 0.4, 0.15));
  Eigen::Matrix3Xd corners(3, 8);
  for (int c = 0; c < 8; ++c)
    corners.col(c) = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
  for (double aspect : {4.0 / 3.0, 0.5, 2.0}) {
    expect_tightly_framed(corners, aspect);
    const Camera from_box = frame_camera(box, aspect);
    EXPECT_TRUE(test::near(from_box.eye, frame_camera(corners, aspect).eye, 0.0));
  }
}

TEST(RenderCamera, FramesAnArcOfPointsTightlyAndCentred) {
  // A bent strip's midline far from the origin: lopsided under perspective.
  Eigen::Matrix3Xd arc(3, 50);
  for (int i = 0; i < 50; ++i) {
    const double a = M_PI * i / 49;
    arc.col(i) = Eigen::Vector3d(2 + 0.3 * std::cos(a), 1 + 0.05 * i / 49.0, 0.3 * std::sin(a));
  }
  for (double aspect : {4.0 / 3.0, 0.5, 2.0}) expect_tightly_framed(arc, aspect);
}

TEST(RenderFrames, EvenlySpacedIndicesWithEndsAndNoRepeats) {
  EXPECT_EQ(frame_indices(10, 3), (std::vector<std::size_t>{0, 2, 5, 7, 9}));
  EXPECT_EQ(frame_indices(10, 0), (std::vector<std::size_t>{0, 9}));
  EXPECT_EQ(frame_indices(2, 5), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(frame_indices(1, 3), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(frame_indices(0, 3).empty());
}

TEST(RenderFrames, ColoursRunFromBlueToOrange) {
  const Eigen::Vector3d start = path_colour(0.0), goal = path_colour(1.0);
  EXPECT_GT(start.z(), start.x() + 0.5);  // blue
  EXPECT_GT(goal.x(), goal.z() + 0.5);    // orange
  // Halfway the hue is 305 degrees (magenta) at full strength, not a grey blend.
  const Eigen::Vector3d middle = path_colour(0.5);
  EXPECT_TRUE(test::near(middle, Eigen::Vector3d(0.9, 0.099, 0.83325), 1e-3)) << middle.transpose();
  EXPECT_TRUE(test::near(path_colour(-1.0), start, 0.0));
  EXPECT_TRUE(test::near(path_colour(2.0), goal, 0.0));
}

TEST(SceneRenderer, PlateFacingTheHeadlightHasItsLambertColour) {
  const ShadingOptions options;
  const SceneRenderer renderer(TriangleMesh{}, options);
  const Eigen::Vector3d colour(0.5, 0.2, 0.1);
  const RgbImage image = renderer.render({{square_facing_x(Eigen::Vector3d(2, 0, 0), 1.0), colour}},
                                         camera_along_x(), 40, 40);
  ASSERT_EQ(image.width, 40);
  ASSERT_EQ(image.height, 40);
  // Centre: the normal is along the view, so ambient + diffuse + specular in full.
  const Eigen::Vector3d expected =
      (options.ambient + options.diffuse) * colour + Eigen::Vector3d::Constant(options.specular);
  EXPECT_TRUE(test::near(pixel_colour(image, 20, 20), expected, 1.5 / 255));
  // Corner (0, 0): the square spans +-14 degrees of a +-30 degree view; background there.
  const double s = 0.5 / 40;  // the sample rows of pixel row 0 average to its centre
  const Eigen::Vector3d background =
      (1 - s) * options.background_top + s * options.background_bottom;
  EXPECT_TRUE(test::near(pixel_colour(image, 0, 0), background, 1.5 / 255));
}

TEST(SceneRenderer, PlateEdgesAreOutlined) {
  ShadingOptions plain;
  plain.outline = 0.0;
  const std::vector<ColouredMesh> plate{
      {square_facing_x(Eigen::Vector3d(2, 0, 0), 1.0), Eigen::Vector3d(0.5, 0.2, 0.1)}};
  const RgbImage outlined = SceneRenderer(TriangleMesh{}).render(plate, camera_along_x(), 40, 40);
  const RgbImage unlined =
      SceneRenderer(TriangleMesh{}, plain).render(plate, camera_along_x(), 40, 40);
  // The square spans tan(angle) in [-0.25, 0.25] of tan(30 deg) = 0.577, i.e. pixel centres
  // 11.5 .. 28.5 along the middle row: the outline is the last background pixel and the first
  // plate pixel on either side, each darker than without outlines.
  std::vector<int> changed;
  for (int x = 0; x < 40; ++x) {
    const double with = pixel_colour(outlined, x, 20).sum();
    const double without = pixel_colour(unlined, x, 20).sum();
    if (with != without) {
      changed.push_back(x);
      EXPECT_LT(with, 0.75 * without) << "pixel " << x;
    }
  }
  EXPECT_EQ(changed, (std::vector<int>{10, 11, 28, 29}));
}

TEST(SceneRenderer, ObstacleInFrontLetsThePlateShowThrough) {
  const ShadingOptions options;
  const SceneRenderer renderer(square_facing_x(Eigen::Vector3d(1, 0, 0), 0.5), options);
  const Eigen::Vector3d colour(0.1, 0.3, 0.8);
  const RgbImage image = renderer.render({{square_facing_x(Eigen::Vector3d(2, 0, 0), 1.0), colour}},
                                         camera_along_x(), 40, 40);
  const double lit = options.ambient + options.diffuse;  // facing = 1, no rim
  const Eigen::Vector3d expected =
      options.obstacle_alpha * lit * options.obstacle_colour +
      (1 - options.obstacle_alpha) * (lit * colour + Eigen::Vector3d::Constant(options.specular));
  EXPECT_TRUE(test::near(pixel_colour(image, 20, 20), expected, 1.5 / 255));
}

TEST(SceneRenderer, ObstacleBehindThePlateIsHidden) {
  const SceneRenderer renderer(square_facing_x(Eigen::Vector3d(3, 0, 0), 0.5));
  const SceneRenderer empty{TriangleMesh{}};
  const std::vector<ColouredMesh> plate{
      {square_facing_x(Eigen::Vector3d(2, 0, 0), 1.0), Eigen::Vector3d(0.1, 0.3, 0.8)}};
  EXPECT_EQ(renderer.render(plate, camera_along_x(), 40, 40).pixel(20, 20)[2],
            empty.render(plate, camera_along_x(), 40, 40).pixel(20, 20)[2]);
}

TEST(SceneRenderer, SameImageForOneThreadAndMany) {
  const SceneRenderer renderer(square_facing_x(Eigen::Vector3d(1, 0.1, 0), 0.4));
  const std::vector<ColouredMesh> plates{
      {square_facing_x(Eigen::Vector3d(2, 0, 0), 1.0), path_colour(0)},
      {square_facing_x(Eigen::Vector3d(2.5, 0.3, 0.2), 1.0), path_colour(1)}};
  const RgbImage many = renderer.render(plates, camera_along_x(), 64, 48);
  RgbImage one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = renderer.render(plates, camera_along_x(), 64, 48);
  }
  EXPECT_EQ(one.pixels, many.pixels);
}

TEST(SceneRenderer, RejectsAnEmptyImage) {
  const SceneRenderer renderer{TriangleMesh{}};
  EXPECT_THROW(renderer.render({}, camera_along_x(), 0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace fprm
