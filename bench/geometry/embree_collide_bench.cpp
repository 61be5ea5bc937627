// Embree's rtcCollide as a collision backend, on the same cases and poses as geometry_bench.cpp:
// obstacles and plate as user geometries of triangle boxes (Embree collides only user
// geometries), the plate scene refitted for every pose (RTC_BUILD_QUALITY_REFIT), and every
// reported box pair tested with fprm's exact triangle test. rtcCollide cannot stop early, so the
// callback only skips its tests once a contact is known. "mismatches" counts disagreements with
// CollisionWorld's verdict (0 expected: the 0.5 m plate never fits inside a 40 mm tube or a
// bracket, so the inside-a-solid test that only CollisionWorld has never decides these poses).

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "bench/geometry/bench_cases.hpp"
#include "fprm/geometry/triangle_distance.hpp"

namespace fprm::bench {
namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

// Float boxes rounded outwards, so that Embree's culling stays conservative.
void write_bounds(const Triangle& t, RTCBounds& out) {
  Eigen::Vector3d lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  auto down = [&](double x) { return std::nextafter(static_cast<float>(x), -kInf); };
  auto up = [&](double x) { return std::nextafter(static_cast<float>(x), kInf); };
  out.lower_x = down(lo.x());
  out.lower_y = down(lo.y());
  out.lower_z = down(lo.z());
  out.upper_x = up(hi.x());
  out.upper_y = up(hi.y());
  out.upper_z = up(hi.z());
}

void triangle_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* triangles = static_cast<const std::vector<Triangle>*>(args->geometryUserPtr);
  write_bounds((*triangles)[args->primID], *args->bounds_o);
}

struct UserScene {
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;
  std::vector<Triangle> triangles;

  UserScene(RTCDevice device, std::vector<Triangle> tris, bool dynamic)
      : triangles(std::move(tris)) {
    scene = rtcNewScene(device);
    if (dynamic) {
      rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC);
      rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_REFIT);
    }
    geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(triangles.size()));
    rtcSetGeometryUserData(geometry, &triangles);
    rtcSetGeometryBoundsFunction(geometry, triangle_bounds, &triangles);
    if (dynamic) rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcCommitScene(scene);
  }
  UserScene(const UserScene&) = delete;
  UserScene& operator=(const UserScene&) = delete;
  ~UserScene() {
    rtcReleaseGeometry(geometry);
    rtcReleaseScene(scene);
  }
  void recommit() {
    rtcCommitGeometry(geometry);
    rtcCommitScene(scene);
  }
};

std::vector<Triangle> triangles_of(const TriangleMesh& m) {
  std::vector<Triangle> out(m.faces.rows());
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) out[f][k] = m.vertices.row(m.faces(f, k)).transpose();
  return out;
}

struct CollideState {
  const std::vector<Triangle>* obstacles;
  const std::vector<Triangle>* plate;
  std::atomic<bool> hit{false};  // the callback may run on several threads
};

void on_collide(void* user, RTCCollision* collisions, unsigned count) {
  auto* state = static_cast<CollideState*>(user);
  for (unsigned k = 0; k < count && !state->hit.load(std::memory_order_relaxed); ++k) {
    const Triangle& a = (*state->obstacles)[collisions[k].primID0];
    const Triangle& b = (*state->plate)[collisions[k].primID1];
    if (triangles_intersect(a[0], a[1], a[2], b[0], b[1], b[2])) state->hit = true;
  }
}

RTCDevice device() {
  static const RTCDevice instance = rtcNewDevice("threads=1");
  return instance;
}

// Args: case, verdict, plate resolution (as in geometry_bench.cpp).
void BM_EmbreeCollide(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const bool colliding = state.range(1) != 0;
  const TriangleMesh local = plate_mesh(c.shape, c.width, static_cast<int>(state.range(2)));
  const UserScene obstacles(device(), triangles_of(c.assembly.mesh()), false);
  UserScene plate(device(), triangles_of(local), true);
  const std::vector<Pose>& set = colliding ? c.colliding_poses : c.free_poses;
  std::size_t i = 0, mismatches = 0;
  for (auto _ : state) {
    const Pose& pose = set[i++ % set.size()];
    const Eigen::Matrix3d r = rotation_matrix(pose.rotation);
    for (Eigen::Index f = 0; f < local.faces.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        plate.triangles[f][k] =
            r * local.vertices.row(local.faces(f, k)).transpose() + pose.translation;
    plate.recommit();
    CollideState run{&obstacles.triangles, &plate.triangles};
    rtcCollide(obstacles.scene, plate.scene, on_collide, &run);
    mismatches += run.hit != colliding;
  }
  state.SetLabel(c.name);
  state.counters["mismatches"] = static_cast<double>(mismatches);
}

BENCHMARK(BM_EmbreeCollide)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm::bench
