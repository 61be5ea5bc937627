#include "fprm/geometry/collision_world.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "fprm/geometry/pose_range.hpp"
#include "fprm/geometry/triangle_distance.hpp"

namespace fprm {

namespace {

// Tuning constants of the trees. Obstacle leaves hold up to 4 triangles, the usual BVH
// trade-off between box tests and exact triangle tests (as in Embree's and FCL's builders);
// plate leaves hold 2 (one grid quad of triangulate_plate), whose exact moved box is cheap and
// tight, so the plate side prunes the large obstacle tree early.
constexpr int kObstacleLeafSize = 4;
constexpr int kPlateLeafSize = 2;
// Ray parity for the inside-a-solid test: a crossing within this barycentric margin of a
// triangle's edge is ambiguous (the ray may graze an edge shared by two faces and count it twice
// or not at all), and the test is repeated along the next direction. The directions are fixed,
// irrational-looking and far from the axes so that axis-aligned CAD faces are never grazed.
constexpr double kParityMargin = 1e-9;
const std::array<Eigen::Vector3d, 4> kParityDirections = {
    Eigen::Vector3d(0.5773502691896258, 0.5773502691896257, 0.5773502691896259).normalized(),
    Eigen::Vector3d(-0.31622776601683794, 0.8944271909999159, 0.31622776601683794).normalized(),
    Eigen::Vector3d(0.7071067811865476, -0.1414213562373095, 0.6928203230275509).normalized(),
    Eigen::Vector3d(-0.2672612419124244, -0.5345224838248488, -0.8017837257372732).normalized()};

using Triangle = std::array<Eigen::Vector3d, 3>;

// Lower bound on the distance between a triangle lying in the plane (normal n unit, through
// p) and the triangle (a, b, c): how far (a, b, c) lies entirely on one side of that plane.
double plane_gap(const Eigen::Vector3d& n, const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double sa = n.dot(a - p), sb = n.dot(b - p), sc = n.dot(c - p);
  return std::max({0.0, std::min({sa, sb, sc}), -std::max({sa, sb, sc})});
}

struct PairItem {
  int obstacle, plate;
  double lower;  // squared distance lower bound of the pair's boxes
  double size;   // sum of the oriented boxes' squared half diagonals: the tie-break, smaller first
};

// The plate under one pose, evaluated lazily: a query touches only the plate nodes and
// vertices its traversal reaches. A node's world box is the box of its plate-frame box after
// the rigid motion (centre R c + t, half-sizes |R| h): conservative, and O(1) without its
// descendants; a leaf's is the exact box of its moved faces. Memoised per query by generation
// stamps; one per thread, reused (no allocation once grown).
class PosedPlate {
 public:
  void reset(const TriangleMesh& mesh, const std::vector<TreeNode>& tree,
             const std::vector<OrientedBox>& oriented, const Pose& pose) {
    mesh_ = &mesh;
    tree_ = &tree;
    oriented_ = &oriented;
    rotation_ = rotation_matrix(pose.rotation);
    abs_rotation_ = rotation_.cwiseAbs();
    translation_ = pose.translation;
    if (++generation_ == 0) {  // wrapped: forget every stamp
      std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0u);
      std::fill(node_stamp_.begin(), node_stamp_.end(), 0u);
      std::fill(oriented_stamp_.begin(), oriented_stamp_.end(), 0u);
      generation_ = 1;
    }
    if (vertices_.size() < static_cast<std::size_t>(mesh.vertices.rows())) {
      vertices_.resize(mesh.vertices.rows());
      vertex_stamp_.resize(mesh.vertices.rows(), 0u);
    }
    if (node_boxes_.size() < tree.size()) {
      node_boxes_.resize(tree.size());
      node_stamp_.resize(tree.size(), 0u);
      oriented_boxes_.resize(tree.size());
      oriented_stamp_.resize(tree.size(), 0u);
    }
  }

  const Eigen::Vector3d& vertex(int v) {
    if (vertex_stamp_[v] != generation_) {
      vertices_[v] = rotation_ * mesh_->vertices.row(v).transpose() + translation_;
      vertex_stamp_[v] = generation_;
    }
    return vertices_[v];
  }

  const Eigen::AlignedBox3d& node_box(int n) {
    if (node_stamp_[n] != generation_ && (*tree_)[n].count > 0) {
      // Leaves (a few faces whose vertices the leaf test needs anyway) get their exact box.
      const TreeNode& leaf = (*tree_)[n];
      Eigen::AlignedBox3d box;
      for (int f = leaf.first; f < leaf.first + leaf.count; ++f)
        for (int k = 0; k < 3; ++k) box.extend(vertex(mesh_->faces(f, k)));
      node_boxes_[n] = box;
      node_stamp_[n] = generation_;
    } else if (node_stamp_[n] != generation_) {
      const Eigen::AlignedBox3d& local = (*tree_)[n].box;
      const Eigen::Vector3d centre = rotation_ * local.center() + translation_;
      const Eigen::Vector3d half = abs_rotation_ * (0.5 * local.sizes());
      node_boxes_[n] = Eigen::AlignedBox3d(centre - half, centre + half);
      node_stamp_[n] = generation_;
    }
    return node_boxes_[n];
  }

  // Node n's oriented box in the world.
  const OrientedBox& oriented_box(int n) {
    if (oriented_stamp_[n] != generation_) {
      const OrientedBox& local = (*oriented_)[n];
      oriented_boxes_[n].axes = rotation_ * local.axes;
      oriented_boxes_[n].centre = rotation_ * local.centre + translation_;
      oriented_boxes_[n].half = local.half;
      oriented_stamp_[n] = generation_;
    }
    return oriented_boxes_[n];
  }

  // The world triangle of face f and its box.
  void face(int f, const Eigen::Vector3d*& a, const Eigen::Vector3d*& b, const Eigen::Vector3d*& c,
            Eigen::AlignedBox3d& box) {
    a = &vertex(mesh_->faces(f, 0));
    b = &vertex(mesh_->faces(f, 1));
    c = &vertex(mesh_->faces(f, 2));
    box = Eigen::AlignedBox3d(a->cwiseMin(*b).cwiseMin(*c), a->cwiseMax(*b).cwiseMax(*c));
  }

 private:
  const TriangleMesh* mesh_ = nullptr;
  const std::vector<TreeNode>* tree_ = nullptr;
  Eigen::Matrix3d rotation_, abs_rotation_;
  Eigen::Vector3d translation_;
  unsigned generation_ = 0;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<unsigned> vertex_stamp_;
  std::vector<Eigen::AlignedBox3d> node_boxes_;
  std::vector<unsigned> node_stamp_;
  const std::vector<OrientedBox>* oriented_ = nullptr;
  std::vector<OrientedBox> oriented_boxes_;
  std::vector<unsigned> oriented_stamp_;
};

// Queries on a pose or plate outside the documented ranges answer as for a collision
// (docs/input-limits.md): O(vertices), small beside any query.
bool answerable(const PlateCollisionModel& plate, const Pose& pose) {
  return pose_in_range(pose) && mesh_in_range(plate.mesh());
}

}  // namespace

PlateCollisionModel::PlateCollisionModel(TriangleMesh plate_local)
    : mesh_(std::move(plate_local)),
      tree_(build_range_tree(static_cast<int>(mesh_.faces.rows()), kPlateLeafSize)),
      normals_(Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero(
          mesh_.vertices.rows(), 3)) {
  for (Eigen::Index f = 0; f < mesh_.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh_.vertices.row(mesh_.faces(f, 0));
    const Eigen::Vector3d b = mesh_.vertices.row(mesh_.faces(f, 1));
    const Eigen::Vector3d c = mesh_.vertices.row(mesh_.faces(f, 2));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);  // area-weighted
    for (int k = 0; k < 3; ++k) normals_.row(mesh_.faces(f, k)) += area_normal.transpose();
  }
  for (Eigen::Index v = 0; v < normals_.rows(); ++v)
    if (normals_.row(v).squaredNorm() > 0.0) normals_.row(v).normalize();
  std::vector<Eigen::AlignedBox3d> face_boxes(mesh_.faces.rows()), node_boxes;
  for (Eigen::Index f = 0; f < mesh_.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      face_boxes[f].extend(mesh_.vertices.row(mesh_.faces(f, k)).transpose());
  refit_boxes(tree_, face_boxes, node_boxes);
  for (std::size_t n = 0; n < tree_.size(); ++n) tree_[n].box = node_boxes[n];
  oriented_ = plate_node_boxes(tree_, mesh_);
}

struct CollisionWorld::Impl {
  std::vector<TreeNode> nodes;
  std::vector<Triangle> triangles;  // tree order
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<OrientedBox> oriented;     // per node
  std::vector<Eigen::Vector3d> normals;  // unit face normals, tree order
  std::vector<int> components;           // tree order
  std::vector<int> closed;               // ids of closed components
  std::vector<Eigen::AlignedBox3d> component_bounds;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  mutable std::atomic<std::uint64_t> in_collision_calls{0}, clearance_calls{0},
      closer_than_calls{0}, ray_calls{0};

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  static PosedPlate& pose_plate(const PlateCollisionModel& plate, const Pose& pose) {
    thread_local PosedPlate posed;
    posed.reset(plate.mesh(), plate.tree_, plate.oriented_, pose);
    return posed;
  }

  // Ray parity of point p against closed component c: true when p is inside.
  bool inside_component(const Eigen::Vector3d& p, int c) const {
    bool inside = false;
    for (const Eigen::Vector3d& d : kParityDirections) {
      int crossings = 0;
      bool ambiguous = false;
      const Eigen::Vector3d inverse = d.cwiseInverse();
      std::vector<int> stack = {0};
      while (!stack.empty() && !ambiguous) {
        const int n = stack.back();
        stack.pop_back();
        const TreeNode& node = nodes[n];
        // Slab test of the ray p + t d, t >= 0, against the node's box.
        const Eigen::Vector3d t0 = (node.box.min() - p).cwiseProduct(inverse);
        const Eigen::Vector3d t1 = (node.box.max() - p).cwiseProduct(inverse);
        const double enter = t0.cwiseMin(t1).maxCoeff(), leave = t0.cwiseMax(t1).minCoeff();
        if (leave < std::max(enter, 0.0)) continue;
        if (node.count == 0) {
          stack.push_back(n + 1);
          stack.push_back(node.first);
          continue;
        }
        for (int k = node.first; k < node.first + node.count && !ambiguous; ++k) {
          if (components[k] != c) continue;
          // Möller-Trumbore, with barycentric margins flagging edge grazes.
          const Triangle& t = triangles[k];
          const Eigen::Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0];
          const Eigen::Vector3d h = d.cross(e2);
          const double det = e1.dot(h);
          const double scale = e1.norm() * e2.norm();
          if (std::abs(det) <= kParityMargin * scale) {  // ray parallel to the face's plane
            const Eigen::Vector3d n_face = e1.cross(e2);
            if (std::abs(n_face.dot(p - t[0])) <= kParityMargin * scale) ambiguous = true;
            continue;
          }
          const Eigen::Vector3d s = p - t[0];
          const double u = s.dot(h) / det;
          const Eigen::Vector3d q = s.cross(e1);
          const double v = d.dot(q) / det;
          const double along = e2.dot(q) / det;
          if (u < -kParityMargin || v < -kParityMargin || u + v > 1.0 + kParityMargin) continue;
          if (along < 0.0) continue;
          if (u < kParityMargin || v < kParityMargin || u + v > 1.0 - kParityMargin) {
            ambiguous = true;
            continue;
          }
          ++crossings;
        }
      }
      inside = crossings % 2 == 1;
      if (!ambiguous) break;
    }
    return inside;
  }

  bool inside_closed_obstacle(const Eigen::Vector3d& p) const {
    for (int c : closed)
      if (component_bounds[c].contains(p) && inside_component(p, c)) return true;
    return false;
  }

  bool intersects(const PlateCollisionModel& plate, PosedPlate& posed) const {
    std::vector<std::pair<int, int>> stack;
    stack.reserve(64);
    stack.push_back({0, 0});
    while (!stack.empty()) {
      const auto [o, p] = stack.back();
      stack.pop_back();
      const TreeNode& on = nodes[o];
      const TreeNode& pn = plate.tree_[p];
      const Eigen::AlignedBox3d& pbox = posed.node_box(p);
      if (!on.box.intersects(pbox)) continue;
      if (on.count > 0 && pn.count > 0) {
        for (int j = pn.first; j < pn.first + pn.count; ++j) {
          const Eigen::Vector3d *a0, *a1, *a2;
          Eigen::AlignedBox3d face_box;
          posed.face(j, a0, a1, a2, face_box);
          for (int i = on.first; i < on.first + on.count; ++i) {
            if (!boxes[i].intersects(face_box)) continue;
            const Triangle& t = triangles[i];
            if (triangles_intersect(*a0, *a1, *a2, t[0], t[1], t[2])) return true;
          }
        }
      } else if (pn.count > 0 ||
                 (on.count == 0 && on.box.sizes().squaredNorm() >= pbox.sizes().squaredNorm())) {
        stack.push_back({o + 1, p});
        stack.push_back({on.first, p});
      } else {
        stack.push_back({o, p + 1});
        stack.push_back({o, pn.first});
      }
    }
    return false;
  }

  // Least squared triangle distance below `cap2` (cap2 itself when none is); returns as soon as
  // one below `cap2` is found when `first_below` is set. Best-first: pairs are expanded in order
  // of their boxes' distance, ties (overlapping boxes) smallest pair first, so the first leaves
  // reached are the nearest and the bound prunes the rest early. A pair's bound is the larger
  // of its axis-aligned and its oriented boxes' gaps: near a dense mesh turned off the axes
  // (a voxel shell, a CAD part in an arbitrary frame) axis-aligned boxes are as thick as they
  // are wide and overlap everything within a few millimetres of the plate, oriented ones lie
  // flat on the faces and the plate (bench/geometry, CavityMargin).
  double min_squared_distance(const PlateCollisionModel& plate, PosedPlate& posed, double cap2,
                              bool first_below) const {
    double best = cap2;
    auto make = [&](int o, int p) {
      // The axis-aligned boxes first (cheaper); the oriented ones only where those do not
      // already rule the pair out.
      double lower = box_squared_distance(nodes[o].box, posed.node_box(p));
      if (lower < best) {
        const double gap = oriented_box_gap(oriented[o], posed.oriented_box(p));
        lower = std::max(lower, gap * gap);
      }
      return PairItem{o, p, lower,
                      oriented[o].half.squaredNorm() + plate.oriented_[p].half.squaredNorm()};
    };
    auto later = [](const PairItem& x, const PairItem& y) {
      return x.lower != y.lower ? x.lower > y.lower : x.size > y.size;
    };
    thread_local std::vector<PairItem> heap;
    heap.clear();
    heap.push_back(make(0, 0));
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const PairItem item = heap.back();
      heap.pop_back();
      if (item.lower >= best) break;  // every pair left is at least as far
      const TreeNode& on = nodes[item.obstacle];
      const TreeNode& pn = plate.tree_[item.plate];
      if (on.count > 0 && pn.count > 0) {
        for (int j = pn.first; j < pn.first + pn.count; ++j) {
          const Eigen::Vector3d *a0, *a1, *a2;
          Eigen::AlignedBox3d face_box;
          posed.face(j, a0, a1, a2, face_box);
          const Eigen::Vector3d plate_normal = (*a1 - *a0).cross(*a2 - *a0).normalized();
          for (int i = on.first; i < on.first + on.count; ++i) {
            if (box_squared_distance(boxes[i], face_box) >= best) continue;
            const Triangle& t = triangles[i];
            // Cheap lower bounds before the exact distance: the gap between the triangles'
            // projections on either face normal.
            const double gap = std::max(plane_gap(normals[i], t[0], *a0, *a1, *a2),
                                        plane_gap(plate_normal, *a0, t[0], t[1], t[2]));
            if (gap * gap >= best) continue;
            const double d2 = triangle_squared_distance(*a0, *a1, *a2, t[0], t[1], t[2]);
            if (d2 < best) {
              best = d2;
              if (first_below || best == 0.0) return best;
            }
          }
        }
        continue;
      }
      const bool split_obstacle =
          pn.count > 0 || (on.count == 0 && oriented[item.obstacle].half.squaredNorm() >=
                                                plate.oriented_[item.plate].half.squaredNorm());
      for (const PairItem& child :
           split_obstacle
               ? std::array{make(item.obstacle + 1, item.plate), make(on.first, item.plate)}
               : std::array{make(item.obstacle, item.plate + 1), make(item.obstacle, pn.first)}) {
        if (child.lower >= best) continue;
        heap.push_back(child);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
    return best;
  }
};

CollisionWorld::CollisionWorld(const ObstacleAssembly& assembly) : impl_(std::make_unique<Impl>()) {
  const TriangleMesh& mesh = assembly.mesh();
  const Eigen::Index count = mesh.faces.rows();
  std::vector<Eigen::AlignedBox3d> boxes(count);
  for (Eigen::Index f = 0; f < count; ++f)
    for (int k = 0; k < 3; ++k) boxes[f].extend(mesh.vertices.row(mesh.faces(f, k)).transpose());
  std::vector<int> order;
  impl_->nodes = build_median_tree(boxes, kObstacleLeafSize, order);
  impl_->triangles.resize(count);
  impl_->boxes.resize(count);
  impl_->normals.resize(count);
  impl_->components.resize(count);
  const auto& component_closed = assembly.component_closed();
  impl_->component_bounds.resize(component_closed.size());
  for (Eigen::Index k = 0; k < count; ++k) {
    const int f = order[k];
    for (int j = 0; j < 3; ++j)
      impl_->triangles[k][j] = mesh.vertices.row(mesh.faces(f, j)).transpose();
    impl_->boxes[k] = boxes[f];
    const Triangle& t = impl_->triangles[k];
    impl_->normals[k] = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    impl_->components[k] = assembly.face_components()[f];
    impl_->component_bounds[impl_->components[k]].extend(boxes[f]);
  }
  for (std::size_t c = 0; c < component_closed.size(); ++c)
    if (component_closed[c]) impl_->closed.push_back(static_cast<int>(c));
  impl_->oriented = principal_node_boxes(impl_->nodes, impl_->triangles);

  if (count == 0) return;
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  impl_->scene = rtcNewScene(impl_->device);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * count));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
  for (Eigen::Index k = 0; k < count; ++k)
    for (int j = 0; j < 3; ++j) {
      for (int axis = 0; axis < 3; ++axis)
        vertices[9 * k + 3 * j + axis] = static_cast<float>(impl_->triangles[k][j][axis]);
      indices[3 * k + j] = static_cast<unsigned>(3 * k + j);
    }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::in_collision(const PlateCollisionModel& plate, const Pose& pose) const {
  impl_->in_collision_calls.fetch_add(1, std::memory_order_relaxed);
  if (!answerable(plate, pose)) return true;
  if (impl_->nodes.empty() || plate.tree_.empty()) return false;
  PosedPlate& posed = Impl::pose_plate(plate, pose);
  return impl_->intersects(plate, posed) || impl_->inside_closed_obstacle(posed.vertex(0));
}

bool CollisionWorld::in_collision(const TriangleMesh& plate_local, const Pose& pose) const {
  return in_collision(PlateCollisionModel(plate_local), pose);
}

double CollisionWorld::clearance(const PlateCollisionModel& plate, const Pose& pose) const {
  impl_->clearance_calls.fetch_add(1, std::memory_order_relaxed);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!answerable(plate, pose)) return 0.0;
  if (impl_->nodes.empty() || plate.tree_.empty()) return kInfinity;
  PosedPlate& posed = Impl::pose_plate(plate, pose);
  const double d2 = impl_->min_squared_distance(plate, posed, kInfinity, false);
  if (d2 == 0.0 || impl_->inside_closed_obstacle(posed.vertex(0))) return 0.0;
  return std::sqrt(d2);
}

double CollisionWorld::clearance_up_to(const PlateCollisionModel& plate, const Pose& pose,
                                       double cap) const {
  impl_->clearance_calls.fetch_add(1, std::memory_order_relaxed);
  if (!(cap > 0.0)) return 0.0;
  if (impl_->nodes.empty() || plate.tree_.empty()) return cap;
  PosedPlate& posed = Impl::pose_plate(plate, pose);
  const double d2 = impl_->min_squared_distance(plate, posed, cap * cap, false);
  if (d2 == 0.0 || impl_->inside_closed_obstacle(posed.vertex(0))) return 0.0;
  return std::min(cap, std::sqrt(d2));
}

double CollisionWorld::clearance(const TriangleMesh& plate_local, const Pose& pose) const {
  return clearance(PlateCollisionModel(plate_local), pose);
}

bool CollisionWorld::closer_than(const PlateCollisionModel& plate, const Pose& pose,
                                 double distance) const {
  if (!(distance > 0.0)) return in_collision(plate, pose) || std::isnan(distance);
  impl_->closer_than_calls.fetch_add(1, std::memory_order_relaxed);
  if (!answerable(plate, pose)) return true;
  if (impl_->nodes.empty() || plate.tree_.empty()) return false;
  PosedPlate& posed = Impl::pose_plate(plate, pose);
  const double cap2 = distance * distance;
  return impl_->min_squared_distance(plate, posed, cap2, true) < cap2 ||
         impl_->inside_closed_obstacle(posed.vertex(0));
}

double CollisionWorld::ray_clearance(const PlateCollisionModel& plate, const Pose& pose) const {
  impl_->ray_calls.fetch_add(1, std::memory_order_relaxed);
  double best2 = std::numeric_limits<double>::infinity();
  if (!answerable(plate, pose)) return 0.0;
  if (!impl_->scene) return best2;
  const Eigen::Matrix3d rotation = rotation_matrix(pose.rotation);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const auto& local = plate.mesh().vertices;
  for (Eigen::Index v = 0; v < local.rows(); ++v) {
    const Eigen::Vector3d origin = rotation * local.row(v).transpose() + pose.translation;
    const Eigen::Vector3d normal = rotation * plate.normals_.row(v).transpose();
    if (normal.squaredNorm() == 0.0) continue;
    for (double side : {1.0, -1.0}) {
      RTCRayHit hit;
      hit.ray.org_x = static_cast<float>(origin.x());
      hit.ray.org_y = static_cast<float>(origin.y());
      hit.ray.org_z = static_cast<float>(origin.z());
      hit.ray.dir_x = static_cast<float>(side * normal.x());
      hit.ray.dir_y = static_cast<float>(side * normal.y());
      hit.ray.dir_z = static_cast<float>(side * normal.z());
      hit.ray.tnear = 0.0f;
      hit.ray.tfar = std::numeric_limits<float>::infinity();
      hit.ray.mask = 0xFFFFFFFFu;
      hit.ray.flags = 0;
      hit.ray.time = 0.0f;
      hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->scene, &context, &hit);
      if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      // The float ray only picks the triangle; the distance to it is recomputed exactly, so
      // the result is a true upper bound of the clearance.
      const Triangle& t = impl_->triangles[hit.hit.primID];
      best2 = std::min(best2, point_triangle_squared_distance(origin, t[0], t[1], t[2]));
    }
  }
  return std::sqrt(best2);
}

double CollisionWorld::ray_clearance(const TriangleMesh& plate_local, const Pose& pose) const {
  return ray_clearance(PlateCollisionModel(plate_local), pose);
}

std::size_t CollisionWorld::triangle_count() const { return impl_->triangles.size(); }

CollisionCounters CollisionWorld::counters() const {
  return {impl_->in_collision_calls.load(), impl_->clearance_calls.load(),
          impl_->closer_than_calls.load(), impl_->ray_calls.load()};
}

void CollisionWorld::reset_counters() {
  impl_->in_collision_calls = 0;
  impl_->clearance_calls = 0;
  impl_->closer_than_calls = 0;
  impl_->ray_calls = 0;
}

}  // namespace fprm
