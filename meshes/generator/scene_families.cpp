#include "meshes/generator/scene_families.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/control_point_choice.hpp"
#include "fprm/mechanics/material.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "fprm/planning/random_streams.hpp"
#include "meshes/generator/primitives.hpp"
#include "meshes/generator/scene_json.hpp"
#include "meshes/generator/voxel_cavity.hpp"
#include "meshes/generator/witness_motion.hpp"

namespace fprm::meshgen {

namespace {

using Eigen::Vector3d;
using nlohmann::ordered_json;
constexpr double kPi = std::numbers::pi;

// The chordal tolerance of the plate mesh the collision checks use (docs/path-format.md, "The
// solid and its clearance"): a configuration keeps distance d - h/2 - tau between its solid and
// the obstacles, d that of the meshed midsurface.
constexpr double kPlateMeshTolerance = 1e-4;
// Grid spacing (m) of the plate's bounding boxes: a box grows by at most spacing / sqrt(2).
constexpr double kBoundsSpacing = 5e-4;
// The witness's steps, in resolutions: below 1 because displacement_bound, which bounds them,
// exceeds the largest displacement `fprm validate` holds against the resolution.
constexpr double kWitnessStep = 0.9;

// The spring-steel belt of meshes/slot and meshes/pipes.
Plate belt() {
  Plate plate;
  plate.length = 0.5;
  plate.width = 0.06;
  plate.thickness = 0.0005;
  plate.material = *material_preset("spring_steel");
  plate.control_points = default_control_points(plate);
  return plate;
}

Pose pose_at(const Vector3d& translation, const Vector3d& rotation = Vector3d::Zero()) {
  return {translation, rotation};
}

// Lower bounds of an obstacle's distance over point clouds, in chunks whose bounding spheres
// settle most points at once (a distance function is 1-Lipschitz).
class PointChunks {
 public:
  explicit PointChunks(const std::vector<Vector3d>& points) : points_(points) {
    for (std::size_t begin = 0; begin < points.size(); begin += kChunk) {
      const std::size_t end = std::min(points.size(), begin + kChunk);
      Eigen::AlignedBox3d box;
      for (std::size_t i = begin; i < end; ++i) box.extend(points[i]);
      chunks_.push_back({box.center(), 0.5 * box.diagonal().norm(), begin, end});
    }
  }
  // The least distance(p) over the points, or any value >= `enough` once it is known to be.
  double least(const std::function<double(const Vector3d&)>& distance, double enough) const {
    double best = enough;
    for (const Chunk& chunk : chunks_) {
      if (distance(chunk.center) - chunk.radius >= best) continue;
      for (std::size_t i = chunk.begin; i < chunk.end; ++i)
        best = std::min(best, distance(points_[i]));
    }
    return best;
  }

 private:
  static constexpr std::size_t kChunk = 512;
  struct Chunk {
    Vector3d center;
    double radius;
    std::size_t begin, end;
  };
  const std::vector<Vector3d>& points_;
  std::vector<Chunk> chunks_;
};

double segment_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

// What one family instance is built from: the plate, its solver, the random stream, the
// margin, and the pieces placed so far.
class Builder {
 public:
  Builder(std::uint64_t family, std::uint64_t seed, double margin)
      : plate_(belt()),
        solver_(plate_),
        resolution_(plate_.length / 100.0),
        margin_(margin),
        rng_(random_stream(seed, 0x5ce9e000 + family, 0)) {}

  const Plate& plate() const { return plate_; }
  double length() const { return plate_.length; }
  double u(double lo, double hi) { return uniform(rng_, lo, hi); }
  // Coordinates drawn in order x, y, z (a constructor's arguments have no evaluation order).
  Vector3d u(const Vector3d& lo, const Vector3d& hi) {
    Vector3d v;
    for (int a = 0; a < 3; ++a) v[a] = u(lo[a], hi[a]);
    return v;
  }
  bool coin() { return std::bernoulli_distribution(0.5)(rng_); }
  Vector3d random_rotation() { return uniform_rotation_vector(rng_); }
  Vector3d random_direction() { return uniform_direction(rng_, 3); }

  // The distance a point of the midsurface known to within `error` must keep from an obstacle
  // so that `fprm validate` certifies the margin: the solid is h/2 + tau beyond the meshed
  // midsurface, and the certificate of a step proves its ends' margins less half its speed
  // bound (docs/path-format.md), at most half the witness's step.
  double need(double error) const {
    return margin_ + 0.5 * plate_.thickness + kPlateMeshTolerance + error +
           0.5 * kWitnessStep * resolution_;
  }
  // need() for bounding boxes of a configuration (plate_bounds()).
  double bounds_need() const { return need(kBoundsSpacing / std::sqrt(2.0)); }

  Configuration configuration(double turning, const Pose& pose) const {
    return keyframe_configuration(plate_, solver_, {turning, pose});
  }
  Eigen::AlignedBox3d plate_bounds(const Configuration& c) const {
    Eigen::AlignedBox3d box;
    for (const Vector3d& p : plate_points(plate_, c, kBoundsSpacing)) box.extend(p);
    return box;
  }
  std::vector<Configuration> witness(const std::vector<Keyframe>& keys) const {
    return witness_motion(plate_, solver_, keys, kWitnessStep * resolution_);
  }
  // Samples of the midsurface along `witness`, half a resolution apart.
  SweptSamples swept(const std::vector<Configuration>& witness) const {
    return swept_samples(plate_, witness, 0.5 * resolution_);
  }

  void add(std::string name, TriangleMesh mesh) {
    pieces_.push_back({std::move(name), std::move(mesh)});
  }
  std::size_t piece_count() const { return pieces_.size(); }

  // A wall normal to x, x in [x0, x0 + depth], with a hole around the y–z extent of `bounds`
  // grown by bounds_need(), reaching L + 0.3 m beyond the hole every way so that the plate cannot
  // pass around it.
  void add_wall(const std::string& name, double x0, double depth,
                const Eigen::AlignedBox3d& bounds) {
    const double grow = bounds_need(), frame = length() + 0.3;
    const RectYZ hole{{bounds.min().y() - grow, bounds.min().z() - grow},
                      {bounds.max().y() + grow, bounds.max().z() + grow}};
    add(name, slab_with_hole(Vector3d(x0, hole.lo.x() - frame, hole.lo.y() - frame),
                             Vector3d(x0 + depth, hole.hi.x() + frame, hole.hi.y() + frame), hole));
  }

  GeneratedScene finish(const std::string& family, std::uint64_t seed,
                        std::vector<Configuration> witness) {
    // The whole instance turned as one: the families' orientation is random too.
    const Eigen::Matrix3d turn = rotation_matrix(random_rotation());
    Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
    world.linear() = turn;
    for (Piece& piece : pieces_) piece.mesh = transformed(std::move(piece.mesh), world);
    Eigen::AlignedBox3d reach;
    for (Configuration& c : witness) {
      c.pose.translation = turn * c.pose.translation;
      c.pose.rotation = rotation_vector(turn * rotation_matrix(c.pose.rotation));
      reach.extend(c.pose.translation);
    }
    const Vector3d slack = Vector3d::Constant(0.5 * length());
    ordered_json obstacles = ordered_json::array();
    for (const Piece& piece : pieces_) obstacles.push_back({{"mesh", piece.name + ".off"}});
    const auto endpoint = [](const Configuration& c) {
      return configuration_json(c.grasp, c.pose.translation, c.pose.rotation, c.shape);
    };
    ordered_json scene = {
        {"format", "fprm-scene"},
        {"version", 1},
        {"plate",
         {{"length", plate_.length},
          {"width", plate_.width},
          {"thickness", plate_.thickness},
          {"control_points", plate_.control_points},
          {"material", "spring_steel"}}},
        {"obstacles", obstacles},
        {"workspace", {{"min", array3(reach.min() - slack)}, {"max", array3(reach.max() + slack)}}},
        {"clearance", 0.0},
        {"start", endpoint(witness.front())},
        {"goal", endpoint(witness.back())},
        {"planner", {{"seed", 1}, {"max_time", 60}, {"resolution", resolution_}}}};
    GeneratedScene out;
    out.assembly = {family + "_" + std::to_string(seed), std::move(pieces_), std::move(scene)};
    out.plate = plate_;
    out.witness = std::move(witness);
    out.family = family;
    out.seed = seed;
    out.margin = margin_;
    return out;
  }

  // An obstacle drawn at its smallest size: its distance function, and its mesh grown by g
  // (m), which lowers its distance to any point by at most lipschitz * g.
  struct Candidate {
    std::function<double(const Vector3d&)> distance;
    std::function<TriangleMesh(double)> grown;
    double lipschitz = 1.0, max_growth = 0.0;
  };
  // Candidates drawn by `draw` kept where every sampled point of the witness stays
  // need(samples.error) away, each grown as far as that allows (up to its max_growth), so that
  // tight margins make tight passages; up to `keep` of `tries`.
  void scatter(const std::string& name, const SweptSamples& samples, std::size_t tries,
               std::size_t keep, const std::function<Candidate()>& draw) {
    const PointChunks chunks(samples.points);
    const double need_distance = need(samples.error);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < tries && kept < keep; ++t) {
      const Candidate candidate = draw();
      const double enough = need_distance + candidate.lipschitz * candidate.max_growth;
      const double spare = chunks.least(candidate.distance, enough) - need_distance;
      if (spare < 0.0) continue;
      add(name + "_" + std::to_string(++kept),
          candidate.grown(std::min(candidate.max_growth, spare / candidate.lipschitz)));
    }
  }

  double cavity_clearance(const SweptSamples& samples) const { return need(samples.error); }
  double resolution() const { return resolution_; }

 private:
  Plate plate_;
  EquilibriumShapeSolver solver_;
  double resolution_;
  double margin_;
  std::mt19937_64 rng_;
  std::vector<Piece> pieces_;
};

// The flat plate at `x` (its first edge there, along +x), far enough before x = 0 that its
// bending in place stays `gap` from it.
double start_x(const Builder& b, double gap) { return -(b.length() + gap); }

GeneratedScene slot_family(std::uint64_t seed, Builder& b) {
  // A wall of random depth with a slot sized to the bent plate's cross-section; the witness
  // bends the plate in front of it and pushes it through along x.
  const double turning = b.u(0.6, 2.2), depth = b.u(0.01, 0.12);
  const Eigen::AlignedBox3d local = b.plate_bounds(b.configuration(turning, Pose{}));
  const double xs = start_x(b, b.bounds_need() + 0.05);
  const double xg = depth + b.bounds_need() + b.u(0.02, 0.15) - local.min().x();
  b.add_wall("wall", 0.0, depth, local);
  return b.finish("slot", seed,
                  b.witness({{0.0, pose_at({xs, 0, 0})},
                             {turning, pose_at({xs, 0, 0})},
                             {turning, pose_at({xg, 0, 0})}}));
}

GeneratedScene box_family(std::uint64_t seed, Builder& b) {
  // A closed box whose inside holds the plate only bent (a strong arc, shorter than L), entered
  // through an opening sized to that arc's cross-section.
  const double turning = b.u(2.0, 3.0), wall = b.u(0.005, 0.02);
  const Eigen::AlignedBox3d local = b.plate_bounds(b.configuration(turning, Pose{}));
  const double grow = b.bounds_need(), room = b.u(0.005, 0.03);
  const RectYZ opening{{local.min().y() - grow, local.min().z() - grow},
                       {local.max().y() + grow, local.max().z() + grow}};
  const double inside = local.sizes().x() + 2.0 * grow + b.u(0.0, 0.03);
  b.add("box", hollow_box(Vector3d(0.0, opening.lo.x() - room - wall, opening.lo.y() - room - wall),
                          Vector3d(2.0 * wall + inside, opening.hi.x() + room + wall,
                                   opening.hi.y() + room + wall),
                          wall, opening));
  const double xs = start_x(b, grow + 0.05);
  const double xg = wall + 0.5 * (inside - local.sizes().x()) - local.min().x();
  return b.finish("box", seed,
                  b.witness({{0.0, pose_at({xs, 0, 0})},
                             {turning, pose_at({xs, 0, 0})},
                             {turning, pose_at({xg, 0, 0})}}));
}

GeneratedScene openings_family(std::uint64_t seed, Builder& b) {
  // Two or three walls whose openings are turned about x against each other: between two walls
  // the plate rolls about its direction of travel and shifts, then goes straight through.
  const double turning = b.u(0.4, 1.2);
  const std::size_t walls = b.coin() ? 3 : 2;
  const Eigen::AlignedBox3d local = b.plate_bounds(b.configuration(turning, Pose{}));
  const double grow = b.bounds_need();
  double x = start_x(b, grow + 0.05), roll = 0.0, wall_x = 0.0;
  Vector3d offset = Vector3d::Zero();
  std::vector<Keyframe> keys{{0.0, pose_at({x, 0, 0})}, {turning, pose_at({x, 0, 0})}};
  for (std::size_t i = 0; i < walls; ++i) {
    const double depth = b.u(0.01, 0.05);
    const Pose before = pose_at({x, offset.y(), offset.z()}, {roll, 0.0, 0.0});
    b.add_wall("wall_" + std::to_string(i + 1), wall_x, depth,
               b.plate_bounds(b.configuration(turning, before)));
    // Rotations about x keep every point's x, so the plate clears a wall by its x extent.
    x = wall_x + depth + grow + b.u(0.01, 0.05) - local.min().x();
    keys.push_back({turning, pose_at({x, offset.y(), offset.z()}, {roll, 0.0, 0.0})});
    if (i + 1 == walls) break;
    roll += (b.coin() ? 1.0 : -1.0) * b.u(0.5, 1.4);
    offset = b.u(Vector3d(0.0, -0.06, -0.06), Vector3d(0.0, 0.06, 0.06));
    keys.push_back({turning, pose_at({x, offset.y(), offset.z()}, {roll, 0.0, 0.0})});
    wall_x = x + local.max().x() + grow + b.u(0.01, 0.05);
  }
  return b.finish("openings", seed, b.witness(keys));
}

GeneratedScene pipes_family(std::uint64_t seed, Builder& b) {
  // A bent plate threaded along a random polyline with turns; tubes of random radius and
  // direction (near y) are then scattered wherever they keep the margin from it.
  const double turning = b.u(0.5, 1.6);
  const double xs = start_x(b, 0.1);
  std::vector<Keyframe> keys{{0.0, pose_at({xs, 0, 0})}, {turning, pose_at({xs, 0, 0})}};
  Vector3d at(xs, 0.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    at += b.u(Vector3d(0.2, -0.05, -0.1), Vector3d(0.35, 0.05, 0.1));
    keys.push_back(
        {turning, pose_at(at, b.u(Vector3d(-0.3, -0.3, -0.5), Vector3d(0.3, 0.3, 0.5)))});
  }
  std::vector<Configuration> witness = b.witness(keys);
  const SweptSamples samples = b.swept(witness);
  Eigen::AlignedBox3d region;
  for (const Vector3d& p : samples.points) region.extend(p);
  region.min() -= Vector3d(0.05, 0.0, 0.15);
  region.max() += Vector3d(0.15, 0.0, 0.15);
  b.scatter("pipe", samples, 800, 45, [&] {
    Vector3d centre = b.u(region.min(), region.max());
    centre.y() = region.center().y();
    const Vector3d tilt = b.u(Vector3d(-0.35, 0.0, -0.35), Vector3d(0.35, 0.0, 0.35));
    const Vector3d direction = rotation_matrix(tilt) * Vector3d::UnitY();
    constexpr double kRadius = 0.008, kMaxRadius = 0.025;
    const double half = 0.5 * region.sizes().y() + 0.1;
    const Vector3d a = centre - half * direction, c = centre + half * direction;
    return Builder::Candidate{
        [a, c](const Vector3d& p) { return segment_distance(p, a, c) - kRadius; },
        [a, c](double grow) {
          return round_tube({a, c}, kRadius + grow, 2.0 * (kRadius + grow));
        },
        1.0, kMaxRadius - kRadius};
  });
  return b.finish("pipes", seed, std::move(witness));
}

GeneratedScene clutter_family(std::uint64_t seed, Builder& b) {
  // The goal, a bent plate rolled at random, among boxes scattered around it wherever they keep
  // the margin from the approach (flat start, bend, straight in).
  const double turning = b.u(1.0, 2.6), roll = b.u(-kPi, kPi);
  const double xs = start_x(b, 0.45);
  const Configuration goal = b.configuration(turning, pose_at(Vector3d::Zero(), {roll, 0, 0}));
  std::vector<Configuration> witness = b.witness({{0.0, pose_at({xs, 0, 0})},
                                                  {turning, pose_at({xs, 0, 0}, {roll, 0, 0})},
                                                  {turning, goal.pose}});
  const SweptSamples samples = b.swept(witness);
  Eigen::AlignedBox3d region = b.plate_bounds(goal);
  region.min() -= Vector3d::Constant(0.15);
  region.max() += Vector3d::Constant(0.15);
  b.scatter("block", samples, 1500, 40, [&] {
    const Vector3d half = b.u(Vector3d::Constant(0.01), Vector3d::Constant(0.04));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation_matrix(b.random_rotation());
    pose.translation() = b.u(region.min(), region.max());
    const Eigen::Isometry3d inverse = pose.inverse();
    // Growing every half edge by g moves the surface by at most sqrt(3) g (at the corners).
    return Builder::Candidate{[inverse, half](const Vector3d& p) {
                                return ((inverse * p).cwiseAbs() - half).cwiseMax(0.0).norm();
                              },
                              [pose, half](double grow) {
                                const Vector3d grown = half + Vector3d::Constant(grow);
                                return transformed(box(-grown, grown), pose);
                              },
                              std::sqrt(3.0), 0.03};
  });
  return b.finish("clutter", seed, std::move(witness));
}

GeneratedScene cavity_family(std::uint64_t seed, Builder& b) {
  // A closed cavity carved around a random quasi-static motion: from flat, three or four
  // keyframes each bending the plate anew (up to a near-U), climbing and turning it about a
  // random axis; free space is the swept plate grown by the margin.
  std::vector<Keyframe> keys{{0.0, Pose{}}};
  const int count = b.coin() ? 4 : 3;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vector3d at = Vector3d::Zero();
  for (int k = 0; k < count; ++k) {
    at += b.u(Vector3d(0.05, -0.06, 0.0), Vector3d(0.15, 0.06, 0.12));
    const Vector3d axis = b.random_direction();
    rotation = rotation_matrix(b.u(0.2, 0.8) * axis) * rotation;
    keys.push_back({b.u(0.4, 3.0), pose_at(at, rotation_vector(rotation))});
  }
  std::vector<Configuration> witness = b.witness(keys);
  const SweptSamples samples = b.swept(witness);
  const double voxel = b.resolution();
  b.add("cavity", voxel_cavity(samples.points, {voxel, b.cavity_clearance(samples), 2.0 * voxel}));
  return b.finish("cavity", seed, std::move(witness));
}

}  // namespace

const std::vector<std::string>& scene_family_names() {
  static const std::vector<std::string> names{"slot",     "box",     "pipes",
                                              "openings", "clutter", "cavity"};
  return names;
}

double default_family_margin(std::uint64_t seed) {
  constexpr double kMargins[] = {0.02, 0.008, 0.003};
  return kMargins[(seed + 2) % 3];
}

GeneratedScene generate_scene(const std::string& family, std::uint64_t seed, double margin) {
  if (!(margin > 0.0 && margin <= 0.1))
    throw std::invalid_argument("margin " + std::to_string(margin) + " m is not in (0, 0.1]");
  const std::vector<std::string>& names = scene_family_names();
  const auto it = std::find(names.begin(), names.end(), family);
  if (it == names.end()) throw std::invalid_argument("unknown family '" + family + "'");
  Builder b(std::uint64_t(it - names.begin()), seed, margin);
  using Make = GeneratedScene (*)(std::uint64_t, Builder&);
  constexpr Make kMakers[] = {slot_family,     box_family,     pipes_family,
                              openings_family, clutter_family, cavity_family};
  return kMakers[it - names.begin()](seed, b);
}

}  // namespace fprm::meshgen
