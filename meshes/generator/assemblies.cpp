#include "meshes/generator/assemblies.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "fprm/mechanics/control_point_choice.hpp"
#include "fprm/mechanics/material.hpp"
#include "meshes/generator/arc_shape.hpp"
#include "meshes/generator/primitives.hpp"
#include "meshes/generator/scene_json.hpp"

namespace fprm::meshgen {

namespace {

using Eigen::Vector3d;
using nlohmann::ordered_json;
constexpr double kPi = std::numbers::pi;

struct PlateDescription {
  double length, width, thickness;
  const char* material;
};

// The scenes write the control-point count out, because their goals carry control points; it
// is fprm's default count for the plate (mechanics/control_point_choice.hpp), which does not
// lock, so the planner's strain and curvature checks can be trusted.
Plate to_plate(const PlateDescription& d) {
  Plate plate;
  plate.length = d.length;
  plate.width = d.width;
  plate.thickness = d.thickness;
  plate.material = *material_preset(d.material);
  plate.control_points = default_control_points(plate);
  return plate;
}

struct SceneDescription {
  PlateDescription plate;
  Vector3d workspace_min, workspace_max;
  Vector3d start_translation;  // the start is the flat plate, unrotated
  double goal_turning;         // the goal is the plate bent into an arc turning this much (rad)
  Vector3d goal_translation, goal_rotation;
};

ordered_json scene_json(const SceneDescription& d, const std::vector<Piece>& pieces) {
  const Plate plate = to_plate(d.plate);
  const Grasp goal_grasp = arc_grasp(plate.length, d.goal_turning);
  ordered_json obstacles = ordered_json::array();
  for (const Piece& piece : pieces) obstacles.push_back({{"mesh", piece.name + ".off"}});
  return {
      {"format", "fprm-scene"},
      {"version", 1},
      {"plate",
       {{"length", d.plate.length},
        {"width", d.plate.width},
        {"thickness", d.plate.thickness},
        {"control_points", plate.control_points},
        {"material", d.plate.material}}},
      {"obstacles", obstacles},
      {"workspace", {{"min", array3(d.workspace_min)}, {"max", array3(d.workspace_max)}}},
      {"clearance", 0.0},
      {"start",
       configuration_json(Grasp{plate.length, 0.0, 0.0}, d.start_translation, Vector3d::Zero())},
      {"goal", configuration_json(goal_grasp, d.goal_translation, d.goal_rotation,
                                  arc_control_points(plate, goal_grasp, d.goal_turning))},
      // resolution = L/100, the default of docs/scene-format.md, written out so the file says it.
      {"planner", {{"seed", 1}, {"max_time", 60}, {"resolution", plate.length / 100.0}}}};
}

// The claims the scenes rest on, checked whenever the assemblies are generated: a cavity whose
// diagonal is shorter than the plate holds no flat plate, and an opening whose diagonal is
// shorter than the plate lets a flat plate through only edge-first.
void require_no_flat_fit(const Vector3d& cavity_lo, const Vector3d& cavity_hi, double length) {
  if ((cavity_hi - cavity_lo).norm() >= length)
    throw std::logic_error("a flat plate would fit in the cavity");
}

void require_narrower(const RectYZ& opening, double length) {
  if ((opening.hi - opening.lo).norm() >= length)
    throw std::logic_error("a flat plate would pass the opening broadside");
}

std::string numbered(const char* stem, int index) {
  return std::string(stem) + (index < 10 ? "_0" : "_") + std::to_string(index);
}

}  // namespace

Assembly pipes_assembly() {
  // A spring-steel belt (meshes/plates/spring_steel_belt.json) lies in the goal as a quarter
  // circle in the x–z plane: first edge at the origin heading +x, centre O = (0, 0, R).
  const PlateDescription belt{0.5, 0.06, 0.0005, "spring_steel"};
  const double turning = kPi / 2.0;
  const double radius = belt.length / turning;
  const Vector3d centre(0.0, 0.0, radius);
  // The channel: pipes along y on both sides of the arc, leaving `gap` between their surfaces
  // and the belt's midline, so the belt fits bent but never flat.
  const double gap = 0.03;
  const double outer_pipe = 0.016, inner_pipe = 0.012;
  const double outer_ring = radius + gap + outer_pipe, inner_ring = radius - gap - inner_pipe;
  // The outer pipe whose centre lies on z = 0, the line a flat belt at the goal pose would follow.
  const double crossing = std::acos(radius / outer_ring);
  const auto on_ring = [&](double ring, double s) {
    return Vector3d(ring * std::sin(s), 0.0, radius - ring * std::cos(s));
  };
  const auto along_y = [](const Vector3d& p, double half) {
    return std::vector<Vector3d>{{p.x(), -half, p.z()}, {p.x(), half, p.z()}};
  };
  constexpr double kBracketY = 0.2;  // the channel pipes end on the two brackets

  std::vector<Piece> pieces;
  int tube_index = 0;
  const auto add_tube = [&](const std::vector<Vector3d>& corners, double r, double bend) {
    pieces.push_back({numbered("pipe", ++tube_index), round_tube(corners, r, bend)});
  };
  for (double s : {0.10, crossing, 0.85, 1.25})
    add_tube(along_y(on_ring(outer_ring, s), kBracketY), outer_pipe, 0.05);
  for (double s : {0.30, 0.75, 1.20})
    add_tube(along_y(on_ring(inner_ring, s), kBracketY), inner_pipe, 0.05);
  // The main pipe the belt wraps around, through both brackets.
  add_tube(along_y(centre, 0.35), 0.04, 0.1);
  // A parallel bundle below the channel, turning down at its far end.
  for (double y : {-0.05, 0.0, 0.05})
    add_tube({{-0.15, y, -0.13}, {0.45, y, -0.13}, {0.45, y, -0.40}}, 0.018, 0.06);
  // An elbowed pipe beyond the channel's end, and one overhead with two elbows.
  add_tube({{0.52, -0.35, 0.05}, {0.52, 0.15, 0.05}, {0.52, 0.15, 0.55}}, 0.025, 0.08);
  add_tube({{-0.25, 0.3, 0.7}, {0.2, 0.3, 0.7}, {0.2, -0.3, 0.7}, {0.2, -0.3, 0.3}}, 0.02, 0.07);

  pieces.push_back({"bracket_01", box({-0.08, kBracketY, -0.08}, {0.40, kBracketY + 0.015, 0.40})});
  pieces.push_back(
      {"bracket_02", box({-0.08, -kBracketY - 0.015, -0.08}, {0.40, -kBracketY, 0.40})});
  pieces.push_back({"bracket_03", box({0.0, -0.1, -0.22}, {0.1, 0.1, -0.148})});

  const SceneDescription scene{belt,    {-1.0, -0.4, -0.5}, {0.8, 0.4, 1.0}, {-0.85, 0.0, 0.15},
                               turning, Vector3d::Zero(),   Vector3d::Zero()};
  return {"pipes", pieces, scene_json(scene, pieces)};
}

Assembly box_assembly() {
  // Inner cavity x in [0, 0.46], y in [-0.08, 0.08], z in [0, 0.27]: its diagonal, 0.557 m, is
  // shorter than the plate, so no flat plate fits inside.
  const PlateDescription plate{0.6, 0.08, 0.0003, "aluminum"};
  const double wall = 0.01;
  const Vector3d inner_lo(0.0, -0.08, 0.0), inner_hi(0.46, 0.08, 0.27);
  // The slot in the -x wall: 0.12 m wide for the 0.08 m plate, 0.08 m tall, level with the goal
  // U's first edge. (Session 1 put it at mid-height, z in [0.095, 0.175]: no path out of the goal
  // was known, and turning the first edge toward that slot dragged the U onto the floor. From
  // this one the first edge turns toward the slot and the plate slides out along itself:
  // tests/io/bundled_scenes_test.cpp BundledSceneWitness.BoxGoal...)
  const RectYZ slot{{-0.06, 0.17}, {0.06, 0.25}};
  std::vector<Piece> pieces{{"box", hollow_box(inner_lo - Vector3d::Constant(wall),
                                               inner_hi + Vector3d::Constant(wall), wall, slot)}};
  // Goal: a U (half circle, R = L/pi = 0.191 m) hanging from the top, its chord along x: the
  // rotation by pi/2 about y maps the plate's x1 to world -z and x3 to world +x. Centred in the
  // cavity, it keeps about 0.04 m from every wall.
  const double turning = kPi;
  const double radius = plate.length / turning;
  const Vector3d goal(0.5 * (inner_hi.x() - 2.0 * radius), 0.0,
                      inner_hi.z() - 0.5 * (inner_hi.z() - radius));
  const SceneDescription scene{
      plate,
      {-1.2, -0.4, -0.4},
      {0.8, 0.4, 0.7},
      {-0.85, 0.0, 0.5 * (slot.lo.y() + slot.hi.y())},
      turning,
      {std::round(goal.x() * 1e4) / 1e4, 0.0, std::round(goal.z() * 1e4) / 1e4},
      {0.0, 1.5708, 0.0}};
  return {"box", pieces, scene_json(scene, pieces)};
}

Assembly slot_assembly() {
  // The belt passes a wall with a 0.11 m x 0.37 m opening into a chamber with cavity
  // x in [0.01, 0.26], y in [-0.065, 0.065], z in [0, 0.40]: depth 0.25 m and diagonal
  // 0.489 m are shorter than L, so the belt stays bent inside. The opening is narrower than L
  // (a flat belt passes it only edge-first) but lets the goal U through unchanged, 26 mm from
  // its rim, so a planner can solve this scene in CI time.
  const PlateDescription belt{0.5, 0.06, 0.0005, "spring_steel"};
  const RectYZ opening{{-0.055, 0.015}, {0.055, 0.385}};
  const double wall = 0.01;
  const Vector3d chamber_lo(0.0, -0.075, -0.01), chamber_hi(0.27, 0.075, 0.41);
  std::vector<Piece> pieces{
      {"wall", slab_with_hole({-wall, -0.3, -0.15}, {0.0, 0.3, 0.55}, opening)},
      {"chamber", hollow_box(chamber_lo, chamber_hi, wall, opening)}};
  const Vector3d cavity_lo = chamber_lo + Vector3d::Constant(wall);
  const Vector3d cavity_hi = chamber_hi - Vector3d::Constant(wall);
  require_no_flat_fit(cavity_lo, cavity_hi, belt.length);
  require_narrower(opening, belt.length);
  // Goal: an upright U (R = L/pi = 0.159 m), first edge at the bottom heading into the chamber,
  // centred in the cavity.
  const double turning = kPi;
  const double radius = belt.length / turning;
  const Vector3d goal(cavity_lo.x() + 0.5 * (cavity_hi.x() - cavity_lo.x() - radius), 0.0,
                      cavity_lo.z() + 0.5 * (cavity_hi.z() - cavity_lo.z() - 2.0 * radius));
  const SceneDescription scene{
      belt,
      {-1.0, -0.4, -0.3},
      {0.5, 0.4, 0.7},
      {-0.75, 0.0, 0.5 * (opening.lo.y() + opening.hi.y())},
      turning,
      {std::round(goal.x() * 1e4) / 1e4, 0.0, std::round(goal.z() * 1e4) / 1e4},
      Vector3d::Zero()};
  return {"slot", pieces, scene_json(scene, pieces)};
}

}  // namespace fprm::meshgen
