#include "fprm/io/scene_renderer.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fprm {

namespace {

struct DeviceDeleter {
  void operator()(RTCDevice device) const { rtcReleaseDevice(device); }
};
struct SceneDeleter {
  void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
};
using DeviceHandle = std::unique_ptr<RTCDeviceTy, DeviceDeleter>;
using SceneHandle = std::unique_ptr<RTCSceneTy, SceneDeleter>;

void check_device(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(error)) + ")");
}

// Adds `mesh` to `scene` as one triangle geometry (skipped when empty); Embree works in float.
void attach(RTCDevice device, RTCScene scene, const TriangleMesh& mesh) {
  if (mesh.faces.rows() == 0) return;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              3 * sizeof(float), static_cast<std::size_t>(mesh.vertices.rows())));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), static_cast<std::size_t>(mesh.faces.rows())));
  check_device(device, "allocating a triangle buffer");
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    for (int k = 0; k < 3; ++k) vertices[3 * v + k] = static_cast<float>(mesh.vertices(v, k));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices[3 * f + k] = static_cast<unsigned>(mesh.faces(f, k));
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
}

SceneHandle build_scene(RTCDevice device, const std::vector<const TriangleMesh*>& meshes) {
  SceneHandle scene(rtcNewScene(device));
  check_device(device, "creating a scene");
  // Robust traversal: rays along shared edges of the fine plate meshes must not slip through.
  rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);
  for (const TriangleMesh* mesh : meshes) attach(device, scene.get(), *mesh);
  rtcCommitScene(scene.get());
  check_device(device, "building the ray-tracing structure");
  return scene;
}

struct Hit {
  bool found = false;
  float distance = 0.0f;
  unsigned geometry = RTC_INVALID_GEOMETRY_ID;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, either side
};

Hit intersect(RTCScene scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
              float near, float far) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query{};
  query.ray.org_x = origin.x();
  query.ray.org_y = origin.y();
  query.ray.org_z = origin.z();
  query.ray.dir_x = direction.x();
  query.ray.dir_y = direction.y();
  query.ray.dir_z = direction.z();
  query.ray.tnear = near;
  query.ray.tfar = far;
  query.ray.mask = std::numeric_limits<unsigned>::max();
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &query);
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.found = true;
  hit.distance = query.ray.tfar;
  hit.geometry = query.hit.geomID;
  hit.normal = Eigen::Vector3d(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z).normalized();
  return hit;
}

std::uint8_t to_byte(double value) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
}

}  // namespace

struct SceneRenderer::Impl {
  ShadingOptions options;
  DeviceHandle device;
  SceneHandle obstacles;
};

SceneRenderer::SceneRenderer(const TriangleMesh& obstacles, const ShadingOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->device.reset(rtcNewDevice(nullptr));
  if (!impl_->device) throw std::runtime_error("embree: cannot create a device");
  impl_->obstacles = build_scene(impl_->device.get(), {&obstacles});
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

RgbImage SceneRenderer::render(const std::vector<ColouredMesh>& plates, const Camera& camera,
                               int width, int height) const {
  if (width < 1 || height < 1)
    throw std::invalid_argument("SceneRenderer::render: the image must be at least 1 x 1");
  const ShadingOptions& options = impl_->options;
  std::vector<const TriangleMesh*> plate_meshes;
  // Geometry ids are given in attach order, skipping empty meshes: map them back to colours.
  std::vector<Eigen::Vector3d> plate_colours;
  for (const ColouredMesh& plate : plates) {
    if (plate.mesh.faces.rows() == 0) continue;
    plate_meshes.push_back(&plate.mesh);
    plate_colours.push_back(plate.colour);
  }
  const SceneHandle plate_scene = build_scene(impl_->device.get(), plate_meshes);
  RTCScene obstacle_scene = impl_->obstacles.get();

  // Distance by which a ray continuing past an obstacle surface starts beyond it: float
  // rounding of the hit distance is ~1e-7 relative, and a surface counted twice (a ray through
  // an edge shared by two triangles) would draw a dark line.
  const auto step_past = [](float distance) { return distance * (1.0f + 1e-5f) + 1e-6f; };
  const Eigen::Vector3f origin = camera.eye.cast<float>();

  const auto trace = [&](const Eigen::Vector3d& direction, double py) -> Eigen::Vector3d {
    const Eigen::Vector3f dir = direction.cast<float>();
    const float infinity = std::numeric_limits<float>::infinity();
    const Hit plate = intersect(plate_scene.get(), origin, dir, 0.0f, infinity);
    const float plate_distance = plate.found ? plate.distance : infinity;

    Eigen::Vector3d colour = Eigen::Vector3d::Zero();
    double transmitted = 1.0;
    float near = 0.0f;
    for (int layer = 0; layer < options.max_layers; ++layer) {
      const Hit wall = intersect(obstacle_scene, origin, dir, near, plate_distance);
      if (!wall.found) break;
      const double facing = std::abs(wall.normal.dot(direction));
      const double alpha =
          std::min(1.0, options.obstacle_alpha + options.obstacle_rim * std::pow(1 - facing, 3));
      colour += transmitted * alpha * (options.ambient + options.diffuse * facing) *
                options.obstacle_colour;
      transmitted *= 1 - alpha;
      near = step_past(wall.distance);
    }
    if (plate.found) {
      const double facing = std::abs(plate.normal.dot(direction));
      const Eigen::Vector3d lit =
          (options.ambient + options.diffuse * facing) * plate_colours[plate.geometry] +
          options.specular * std::pow(facing, options.shininess) * Eigen::Vector3d::Ones();
      colour += transmitted * lit;
    } else {
      const double s = std::clamp(py / height, 0.0, 1.0);
      colour += transmitted * ((1 - s) * options.background_top + s * options.background_bottom);
    }
    return colour;
  };

  const auto index = [width](int x, int y) { return std::size_t(y) * width + x; };
  std::vector<Eigen::Vector3d> colours(std::size_t(width) * height);
  std::vector<unsigned> plate_ids(colours.size());
  const int samples = std::max(1, options.samples_per_axis);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < width; ++x) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int j = 0; j < samples; ++j)
          for (int i = 0; i < samples; ++i) {
            const double px = x + (i + 0.5) / samples;
            const double py = y + (j + 0.5) / samples;
            sum += trace(camera.ray_direction(px, py, width, height), py);
          }
        colours[index(x, y)] = sum / (samples * samples);
        const Eigen::Vector3f centre =
            camera.ray_direction(x + 0.5, y + 0.5, width, height).cast<float>();
        plate_ids[index(x, y)] = intersect(plate_scene.get(), origin, centre, 0.0f,
                                           std::numeric_limits<float>::infinity())
                                     .geometry;
      }
  });

  RgbImage image(width, height);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < width; ++x) {
        const unsigned id = plate_ids[index(x, y)];
        const bool edge = (x > 0 && plate_ids[index(x - 1, y)] != id) ||
                          (x + 1 < width && plate_ids[index(x + 1, y)] != id) ||
                          (y > 0 && plate_ids[index(x, y - 1)] != id) ||
                          (y + 1 < height && plate_ids[index(x, y + 1)] != id);
        Eigen::Vector3d colour = colours[index(x, y)];
        if (edge)
          colour = (1 - options.outline) * colour + options.outline * options.outline_colour;
        std::uint8_t* pixel = image.pixel(x, y);
        for (int k = 0; k < 3; ++k) pixel[k] = to_byte(colour[k]);
      }
  });
  return image;
}

}  // namespace fprm
