#include "fprm/io/planner_settings.hpp"

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/json_reader.hpp"

namespace fprm {

namespace {

// A million of anything the planner counts (nodes, neighbours, poses per grasp, steps) is far
// beyond the bundled scenes' needs (hundreds) and still fits in memory.
constexpr int kMaxCount = 1'000'000;

// About 116 days: beyond, the deadline would overflow the clock's range for no purpose.
constexpr double kMaxTime = 1e7;

std::size_t count(const JsonObjectReader& reader, const std::string& key, std::size_t fallback,
                  std::size_t minimum) {
  const std::optional<int> value = reader.optional_integer(key);
  if (!value) return fallback;
  if (*value < static_cast<int>(minimum) || *value > kMaxCount)
    reader.fail(key,
                "must be from " + std::to_string(minimum) + " to " + std::to_string(kMaxCount));
  return static_cast<std::size_t>(*value);
}

GraspBounds read_grasp_bounds(const JsonObjectReader& reader) {
  reader.reject_unknown_keys({"min", "max"});
  const Eigen::Vector3d low = reader.grasp("min"), high = reader.grasp("max");
  if ((low.array() > high.array()).any()) reader.fail("max", "must be >= min in every coordinate");
  return {Grasp{low[0], low[1], low[2]}, Grasp{high[0], high[1], high[2]}};
}

// The member `key`, one of `choices` by its to_string name, or `fallback` when absent.
template <typename Enum, std::size_t N>
Enum choice(const JsonObjectReader& reader, const std::string& key, const Enum (&choices)[N],
            Enum fallback) {
  if (!reader.has(key)) return fallback;
  const nlohmann::json& value = reader.member(key);
  std::string names;
  for (std::size_t i = 0; i < N; ++i) {
    const std::string name(to_string(choices[i]));
    if (value == name) return choices[i];
    if (i > 0) names.append(i + 1 == N ? " or " : ", ");
    names.append("\"").append(name).append("\"");
  }
  reader.fail(key, "must be " + names + ", not " + json_excerpt(value));
}

}  // namespace

PlannerSettings parse_planner_settings(const nlohmann::json& planner, const std::string& source,
                                       const Plate& plate, const Eigen::AlignedBox3d& workspace) {
  const JsonObjectReader reader(planner, source, "planner");
  reader.reject_unknown_keys(
      {"seed", "max_time", "resolution", "poses_per_grasp", "enhancement_nodes", "neighbors",
       "grasps_per_step", "max_reflections", "max_walk_steps", "max_nodes", "grasp_bounds", "rigid",
       "slide_origins", "strategy", "sampler", "tree_share", "tree_steps"});
  PlannerSettings settings;
  PlannerOptions& options = settings.options;
  if (const auto seed = reader.optional_unsigned("seed")) options.seed = *seed;
  if (const auto time = reader.optional_number("max_time")) {
    if (!(*time > 0 && *time <= kMaxTime))
      reader.fail("max_time", "must be a positive number of seconds, at most 1e7");
    settings.max_time = *time;
  }
  if (const auto resolution = reader.optional_number("resolution")) {
    if (*resolution <= 0 || *resolution > plate.length)
      reader.fail("resolution", "must be a positive length in metres, at most the plate's length");
    options.resolution = *resolution;
  }
  options.poses_per_grasp = count(reader, "poses_per_grasp", options.poses_per_grasp, 1);
  options.enhancement_nodes = count(reader, "enhancement_nodes", options.enhancement_nodes, 0);
  options.neighbors = count(reader, "neighbors", options.neighbors, 1);
  options.grasps_per_step = count(reader, "grasps_per_step", options.grasps_per_step, 1);
  options.max_reflections = count(reader, "max_reflections", options.max_reflections, 0);
  options.max_walk_steps = count(reader, "max_walk_steps", options.max_walk_steps, 1);
  options.slide_origins = count(reader, "slide_origins", options.slide_origins, 0);
  settings.max_nodes = count(reader, "max_nodes", 0, 0);
  if (const auto share = reader.optional_number("tree_share")) {
    if (!(*share >= 0.0 && *share < 1.0))
      reader.fail("tree_share", "must be a fraction of the work, at least 0 and less than 1");
    options.tree_share = *share;
  }
  if (reader.has("grasp_bounds"))
    options.grasp_bounds = read_grasp_bounds(reader.object("grasp_bounds"));
  if (reader.has("rigid")) {
    if (!reader.member("rigid").is_boolean()) reader.fail("rigid", "must be true or false");
    options.rigid = reader.member("rigid").get<bool>();
  }
  options.strategy = choice(reader, "strategy",
                            {PlannerStrategy::fprm, PlannerStrategy::paper, PlannerStrategy::trees},
                            options.strategy);
  options.sampler =
      choice(reader, "sampler", {GraspSampling::grasp, GraspSampling::wrench}, options.sampler);
  options.tree_steps =
      choice(reader, "tree_steps", {TreeSteps::wrench, TreeSteps::straight}, options.tree_steps);
  options.workspace = workspace;
  settings.options = resolved(options, plate);
  return settings;
}

}  // namespace fprm
