// The other exact backends on the same cases and poses as geometry_bench.cpp, for the
// side-by-side comparison that chose fprm's own trees (collision_world.hpp):
//   - CGAL AABB tree (Epick) over the obstacles, queried with each transformed plate triangle;
//   - FCL BVHModel<OBBRSS> for obstacles and plate: same shape (plate model built once) and new
//     shape (plate model rebuilt per query), plus FCL's exact distance.
// Each benchmark counts its disagreements with CollisionWorld's verdict ("mismatches", 0
// expected: the 0.5 m plate never fits inside a tube or bracket, so the inside-a-solid test that
// only CollisionWorld has never decides these poses).

#include <benchmark/benchmark.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bench/geometry/bench_cases.hpp"

namespace fprm::bench {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalTriangle = Kernel::Triangle_3;
using CgalPrimitive =
    CGAL::AABB_triangle_primitive<Kernel, std::vector<CgalTriangle>::const_iterator>;
using CgalTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CgalPrimitive>>;
using FclModel = fcl::BVHModel<fcl::OBBRSSd>;

Kernel::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

struct CgalBackend {
  std::vector<CgalTriangle> triangles;
  CgalTree tree;
  explicit CgalBackend(const TriangleMesh& m) {
    for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
      triangles.emplace_back(point(m.vertices.row(m.faces(f, 0)).transpose()),
                             point(m.vertices.row(m.faces(f, 1)).transpose()),
                             point(m.vertices.row(m.faces(f, 2)).transpose()));
    tree.insert(triangles.begin(), triangles.end());
    tree.build();
  }
  bool in_collision(const TriangleMesh& local, const Pose& pose) const {
    const Eigen::Matrix3d r = rotation_matrix(pose.rotation);
    std::vector<Kernel::Point_3> world(local.vertices.rows());
    for (Eigen::Index v = 0; v < local.vertices.rows(); ++v)
      world[v] = point(r * local.vertices.row(v).transpose() + pose.translation);
    for (Eigen::Index f = 0; f < local.faces.rows(); ++f)
      if (tree.do_intersect(CgalTriangle(world[local.faces(f, 0)], world[local.faces(f, 1)],
                                         world[local.faces(f, 2)])))
        return true;
    return false;
  }
};

std::shared_ptr<FclModel> fcl_model(const TriangleMesh& m) {
  std::vector<fcl::Vector3d> points(m.vertices.rows());
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v) points[v] = m.vertices.row(v).transpose();
  std::vector<fcl::Triangle> triangles(m.faces.rows());
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    triangles[f] = fcl::Triangle(m.faces(f, 0), m.faces(f, 1), m.faces(f, 2));
  auto model = std::make_shared<FclModel>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d fcl_transform(const Pose& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = rotation_matrix(pose.rotation);
  t.translation() = pose.translation;
  return t;
}

bool fcl_collide(const FclModel& obstacles, const FclModel& plate, const Pose& pose) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&plate, fcl_transform(pose), &obstacles, fcl::Transform3d::Identity(), request,
               result);
  return result.isCollision();
}

// Per case: the backends' obstacle structures, built once (construction not timed).
struct Backends {
  CgalBackend cgal;
  std::shared_ptr<FclModel> fcl;
  explicit Backends(const BenchCase& c)
      : cgal(c.assembly.mesh()), fcl(fcl_model(c.assembly.mesh())) {}
};

const Backends& backends(int index) {
  static const Backends pipes(bench_case(0)), tubes(bench_case(1));
  return index == 0 ? pipes : tubes;
}

void label(benchmark::State& state, const BenchCase& c, std::size_t mismatches) {
  state.SetLabel(c.name);
  state.counters["mismatches"] = static_cast<double>(mismatches);
}

void BM_CgalAabbSameShape(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const BenchCase& c = bench_case(index);
  const Backends& b = backends(index);  // built before timing
  const PlateCollisionModel model(plate_mesh(c.shape, c.width, static_cast<int>(state.range(2))));
  const bool colliding = state.range(1) != 0;
  const std::vector<Pose>& set = colliding ? c.colliding_poses : c.free_poses;
  std::size_t i = 0, mismatches = 0;
  for (auto _ : state) {
    const Pose& pose = set[i++ % set.size()];
    mismatches += b.cgal.in_collision(model.mesh(), pose) != colliding;
  }
  label(state, c, mismatches);
}

void BM_FclSameShape(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const BenchCase& c = bench_case(index);
  const Backends& b = backends(index);  // built before timing
  const PlateCollisionModel model(plate_mesh(c.shape, c.width, static_cast<int>(state.range(2))));
  const auto plate = fcl_model(model.mesh());
  const bool colliding = state.range(1) != 0;
  const std::vector<Pose>& set = colliding ? c.colliding_poses : c.free_poses;
  std::size_t i = 0, mismatches = 0;
  for (auto _ : state)
    mismatches += fcl_collide(*b.fcl, *plate, set[i++ % set.size()]) != colliding;
  label(state, c, mismatches);
}

// New shape: meshing + FCL plate model build + query.
void BM_FclNewShape(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const BenchCase& c = bench_case(index);
  const Backends& b = backends(index);  // built before timing
  const int resolution = static_cast<int>(state.range(2));
  const PlateCollisionModel model(plate_mesh(c.shape, c.width, resolution));
  const std::vector<Pose>& set = state.range(1) != 0 ? c.colliding_poses : c.free_poses;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto plate = fcl_model(plate_mesh(c.shapes[i % c.shapes.size()], c.width, resolution));
    benchmark::DoNotOptimize(fcl_collide(*b.fcl, *plate, set[i++ % set.size()]));
  }
  state.SetLabel(c.name);
}

void BM_FclDistance(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const BenchCase& c = bench_case(index);
  const Backends& b = backends(index);  // built before timing
  const PlateCollisionModel model(triangulate_plate(c.shape, c.width));
  const auto plate = fcl_model(model.mesh());
  std::size_t i = 0, mismatches = 0;
  for (auto _ : state) {
    const Pose& pose = c.free_poses[i++ % c.free_poses.size()];
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(plate.get(), fcl_transform(pose), b.fcl.get(), fcl::Transform3d::Identity(),
                  request, result);
    state.PauseTiming();
    mismatches += std::abs(result.min_distance - c.world.clearance(model, pose)) > 1e-9;
    state.ResumeTiming();
  }
  label(state, c, mismatches);
}

BENCHMARK(BM_CgalAabbSameShape)
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FclSameShape)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FclNewShape)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FclDistance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm::bench
