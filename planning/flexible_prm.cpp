#include "fprm/planning/flexible_prm.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iterator>
#include <numeric>

#include "fprm/planning/query_endpoint.hpp"
#include "fprm/planning/random_streams.hpp"

namespace fprm {

namespace {

// Purposes of the random streams (random_stream's second key).
enum Stream : std::uint64_t {
  kGraspSample = 1,
  kWalkSelection = 2,
  kWalk = 3,
  kSlideSelection = 4
};

class PhaseTimer {
 public:
  explicit PhaseTimer(double& total) : total_(total), begin_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point begin_;
};

// Hash of what the grasp phase of a local plan depends on at one end: the grasp and the shape,
// rounded to cells of `quantum` metres (theta: quantum / L radians). Nodes sampled from one
// grasp share a cell exactly; nodes along a slide of a flat or circular plate, whose grasp and
// shape agree to rounding, share one too.
std::uint64_t mechanical_key(const Configuration& c, double quantum, double length) {
  const auto cell = [&](double x, double q) {
    return static_cast<std::uint64_t>(std::llround(x / q));
  };
  std::uint64_t h = splitmix64(cell(c.grasp.x1, quantum));
  h = splitmix64(h ^ cell(c.grasp.x3, quantum));
  h = splitmix64(h ^ cell(c.grasp.theta, quantum / length));
  for (Eigen::Index i = 0; i < c.shape.size(); ++i)
    h = splitmix64(h ^ cell(c.shape.data()[i], quantum));
  return h;
}

// Outcomes of a local plan decided by the grasp phase's mechanics alone, not by the pose.
bool mechanical_failure(LocalPlanOutcome outcome) {
  return outcome == LocalPlanOutcome::inadmissible || outcome == LocalPlanOutcome::snap_through ||
         outcome == LocalPlanOutcome::shape_mismatch;
}

}  // namespace

std::string_view to_string(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::solved:
      return "solved";
    case PlannerStatus::budget_exhausted:
      return "budget exhausted";
    case PlannerStatus::no_query:
      return "no query";
    case PlannerStatus::goal_infeasible:
      return "goal infeasible without bending";
  }
  return "unknown";
}

FlexiblePrm::FlexiblePrm(const Plate& plate, const ShapeSolver& solver,
                         const ConfigurationValidator& validator, const PlannerOptions& options)
    : plate_(plate),
      solver_(solver),
      validator_(validator),
      options_(resolved(options, plate)),
      local_planner_(plate, solver, validator, local_planner_options(options_)),
      roadmap_(ConfigurationMetric(plate.length)) {
  clear();
}

void FlexiblePrm::set_query(const Configuration& start, const Configuration& goal) {
  const Configuration s = checked_query_endpoint(solver_, validator_, start, "start");
  Configuration g = checked_query_endpoint(solver_, validator_, goal, "goal");
  path_.clear();
  Query query;
  if (options_.rigid) {
    g.grasp = s.grasp;
    g.shape = s.shape;
    query.goal_infeasible = !validator_.is_valid(g);
  }
  for (const Grasp& q : {s.grasp, g.grasp}) include_grasp(options_.grasp_bounds, q);
  query.start = query_node(s, std::nullopt);
  if (query.goal_infeasible) {
    query_ = query;
    return;
  }
  query.goal = query_node(std::move(g), query.start);
  query_ = query;
  connect({query.start, query.goal}, TerminationCondition());
}

std::size_t FlexiblePrm::query_node(Configuration c, std::optional<std::size_t> exclude) {
  if (roadmap_.node_count() > 0) {
    const std::vector<std::size_t> nearest = roadmap_.nearest(c, 1, exclude);
    if (!nearest.empty()) {
      const Configuration& n = roadmap_.node(nearest.front()).configuration;
      if (n.grasp.x1 == c.grasp.x1 && n.grasp.x3 == c.grasp.x3 && n.grasp.theta == c.grasp.theta &&
          n.pose.translation == c.pose.translation && n.pose.rotation == c.pose.rotation &&
          n.shape == c.shape)
        return nearest.front();
    }
  }
  return roadmap_.add_node(std::move(c));
}

void FlexiblePrm::clear_query() {
  query_.reset();
  path_.clear();
}

void FlexiblePrm::clear() {
  clear_query();
  roadmap_.clear();
  next_grasp_sample_ = next_walk_ = 0;
  mechanical_failures_.clear();
  counters_ = PlannerStats{};
  local_plans_ = 0;
  local_plan_successes_ = 0;
  plan_solves_ = walk_solves_ = walk_legs_ = move_solves_ = 0;
  slid_.clear();
  turned_.clear();
  bridged_nodes_ = 0;
  solves_at_clear_ = solver_.solves();
  checks_at_clear_ = validator_.checks();
}

bool FlexiblePrm::solved() const {
  return query_ && roadmap_.same_component(query_->start, query_->goal);
}

void FlexiblePrm::restore(Roadmap roadmap, StreamPositions positions) {
  clear();
  roadmap_ = std::move(roadmap);
  next_grasp_sample_ = positions.grasp_samples;
  next_walk_ = positions.walks;
}

PlannerStatus FlexiblePrm::solve(const TerminationCondition& condition, ProgressCallback progress) {
  if (!query_) return PlannerStatus::no_query;
  if (query_->goal_infeasible) return PlannerStatus::goal_infeasible;
  path_.clear();
  progress_ = std::move(progress);
  for (;;) {
    if (solved()) {
      build_path();
      progress_ = {};
      return PlannerStatus::solved;
    }
    if (condition.reached(roadmap_.node_count(), counters_.basic_steps)) {
      progress_ = {};
      return PlannerStatus::budget_exhausted;
    }
    basic_step(condition);
    report_progress();
  }
}

void FlexiblePrm::report_progress() const {
  if (progress_) progress_(stats());
}

void FlexiblePrm::basic_step(const TerminationCondition& condition) {
  ++counters_.basic_steps;
  // Slides first: they are cheap and grow the query's components through the narrow channels
  // and slots that uniform sampling hardly ever hits.
  slide_query_components(condition);
  if (solved()) return;
  turn_query_edges(condition);
  if (solved()) return;
  std::vector<std::size_t> fresh;
  {
    PhaseTimer timer(counters_.sampling_seconds);
    fresh = sample_nodes();
  }
  {
    PhaseTimer timer(counters_.connection_seconds);
    connect_fresh(fresh, condition);
  }
  if (solved() || condition.reached(roadmap_.node_count(), counters_.basic_steps)) return;
  // Step 3 and the query retry.
  enhance(condition);
  if (solved()) return;
  PhaseTimer timer(counters_.connection_seconds);
  connect({query_->start, query_->goal}, condition);
  if (!solved() && !options_.rigid && !paper()) bridge_query_components(condition);
}

std::vector<std::size_t> FlexiblePrm::sample_nodes() {
  const std::size_t count = options_.grasps_per_step;
  const std::uint64_t first = next_grasp_sample_;
  next_grasp_sample_ += count;
  const Configuration& start = roadmap_.node(query_->start).configuration;
  std::vector<std::vector<Configuration>> found(count);
  std::vector<char> admissible(count, 0);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    std::mt19937_64 engine = random_stream(options_.seed, kGraspSample, first + i);
    Configuration sample;
    if (options_.rigid) {
      sample.grasp = start.grasp;
      sample.shape = start.shape;
    } else {
      const GraspBounds& b = options_.grasp_bounds;
      sample.grasp = Grasp{uniform(engine, b.min.x1, b.max.x1), uniform(engine, b.min.x3, b.max.x3),
                           uniform(engine, b.min.theta, b.max.theta)};
      ShapeResult solved = solver_.solve(sample.grasp);
      if (!solved.admissible) return;
      sample.shape = std::move(solved.shape);
    }
    admissible[i] = 1;
    std::vector<Pose> poses(options_.poses_per_grasp);
    for (Pose& pose : poses) {
      const Eigen::AlignedBox3d& w = options_.workspace;
      for (int d = 0; d < 3; ++d) pose.translation[d] = uniform(engine, w.min()[d], w.max()[d]);
      pose.rotation = uniform_rotation_vector(engine);
    }
    const std::vector<bool> valid = validator_.valid_poses(sample.shape, poses);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (!valid[k]) continue;
      found[i].push_back(sample);
      found[i].back().pose = poses[k];
    }
  });
  counters_.grasps_sampled += count;
  std::vector<std::size_t> added;
  for (std::size_t i = 0; i < count; ++i) {
    counters_.grasps_admissible += admissible[i];
    for (Configuration& c : found[i]) added.push_back(roadmap_.add_node(std::move(c)));
  }
  return added;
}

LocalPath FlexiblePrm::local_path(std::size_t from, std::size_t to) const {
  local_plans_.fetch_add(1, std::memory_order_relaxed);
  LocalPath path =
      local_planner_.plan(roadmap_.node(from).configuration, roadmap_.node(to).configuration);
  if (path.success()) local_plan_successes_.fetch_add(1, std::memory_order_relaxed);
  plan_solves_.fetch_add(path.solves, std::memory_order_relaxed);
  return path;
}

std::vector<std::size_t> FlexiblePrm::nearest_matching(
    std::size_t v, std::size_t k, const std::function<bool(std::size_t)>& accept) const {
  // The nearest K * kConnectionSearchFactor nodes, widened (doubling, up to
  // kConnectionSearchLimit times K) while fewer than k are accepted: a node inside a dense chain
  // of its own component may have hundreds of those nearest. A node closer than
  // kCandidateSpacing resolutions to one of its component already chosen is left out: the chains
  // of slides and walks put nodes a few resolutions apart, and consecutive nodes of one chain
  // would fail (or succeed) alike.
  const double spacing = planner_tuning::kCandidateSpacing * options_.resolution;
  const std::size_t K = options_.neighbors;
  std::vector<std::size_t> chosen;
  for (std::size_t wanted = K * planner_tuning::kConnectionSearchFactor;; wanted *= 2) {
    chosen.clear();
    const std::vector<std::size_t> near =
        roadmap_.nearest(roadmap_.node(v).configuration, wanted, v);
    for (const std::size_t u : near) {
      if (chosen.size() == k) break;
      if (!accept(u)) continue;
      const Configuration& c = roadmap_.node(u).configuration;
      const bool crowded = std::any_of(chosen.begin(), chosen.end(), [&](std::size_t w) {
        return roadmap_.same_component(u, w) &&
               roadmap_.metric().distance(c, roadmap_.node(w).configuration) < spacing;
      });
      if (!crowded) chosen.push_back(u);
    }
    if (chosen.size() >= k || near.size() < wanted ||
        wanted >= K * planner_tuning::kConnectionSearchLimit)
      return chosen;
  }
}

std::vector<std::size_t> FlexiblePrm::connection_candidates(std::size_t v) const {
  // The paper: the K nearest nodes, those of other components tried (connect() drops the
  // others as components merge).
  if (paper()) return roadmap_.nearest(roadmap_.node(v).configuration, options_.neighbors, v);
  // K nodes of other components, the nearest node of each other component first (cheap
  // merging), then the others by distance.
  const std::vector<std::size_t> near = nearest_matching(
      v, options_.neighbors, [&](std::size_t u) { return !roadmap_.same_component(u, v); });
  std::vector<std::size_t> firsts, others;
  for (const std::size_t u : near) {
    const bool seen = std::any_of(firsts.begin(), firsts.end(),
                                  [&](std::size_t f) { return roadmap_.same_component(u, f); });
    (seen ? others : firsts).push_back(u);
  }
  firsts.insert(firsts.end(), others.begin(), others.end());
  return firsts;
}

std::array<std::vector<std::size_t>, 2> FlexiblePrm::query_component_nodes(
    std::size_t first) const {
  std::array<std::vector<std::size_t>, 2> sides;
  for (std::size_t i = first; i < roadmap_.node_count(); ++i) {
    if (roadmap_.same_component(i, query_->goal)) sides[0].push_back(i);
    if (roadmap_.same_component(i, query_->start)) sides[1].push_back(i);
  }
  return sides;
}

void FlexiblePrm::bridge_query_components(const TerminationCondition& condition) {
  // The query's two components grow toward each other (slides, one-handed walks), but their
  // nodes' K candidates are mostly the many small components of free-space samples. So nodes
  // each component gained since the last bridge, evenly spaced, try the nearest nodes of the
  // other query component directly, as RRT-Connect joins its two trees.
  const std::array<std::vector<std::size_t>, 2> gained = query_component_nodes(bridged_nodes_);
  bridged_nodes_ = roadmap_.node_count();
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t other = side == 0 ? query_->start : query_->goal;
    const std::size_t count = std::min(gained[side].size(), planner_tuning::kBridgeNodes);
    for (std::size_t k = 1; k <= count; ++k) {
      const std::size_t v = gained[side][gained[side].size() * k / count - 1];
      for (const std::size_t u :
           nearest_matching(v, planner_tuning::kBridgeCandidates,
                            [&](std::size_t w) { return roadmap_.same_component(w, other); }))
        if (roadmap_.mark_tried(u, v)) pairs.emplace_back(v, u);
    }
  }
  const std::size_t wave_size = planner_tuning::kConnectionWave;
  for (std::size_t begin = 0; begin < pairs.size() && !solved() && !condition.out_of_time();
       begin += wave_size) {
    const std::size_t end = std::min(pairs.size(), begin + wave_size);
    std::vector<char> success(end - begin, 0);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      success[i - begin] = local_path(pairs[i].first, pairs[i].second).success();
    });
    for (std::size_t i = begin; i < end; ++i) {
      roadmap_.record_attempt(pairs[i].first, pairs[i].second, success[i - begin]);
      if (success[i - begin]) roadmap_.add_edge(pairs[i].first, pairs[i].second);
    }
  }
}

void FlexiblePrm::connect_fresh(const std::vector<std::size_t>& fresh,
                                const TerminationCondition& condition) {
  // Fresh samples come in groups sharing a grasp and shape (N poses each). First the local plans
  // inside groups: rigid motions only, no equilibrium to solve. Then the others, which follow a
  // grasp path (on the bundled scenes ~100 solves each), from at most K of each component's
  // fresh nodes' attempts: one success merges the whole group, so trying every node of a group
  // (the paper's step 2) spent the box scene's entire budget in its first basic step.
  if (paper()) {
    connect(fresh, condition);
    return;
  }
  connect(fresh, condition, ConnectionScope::same_shape);
  connect(fresh, condition, ConnectionScope::per_component_budget);
}

void FlexiblePrm::connect(const std::vector<std::size_t>& nodes,
                          const TerminationCondition& condition, ConnectionScope scope) {
  // Each node tries its candidates in waves of a fixed size evaluated in parallel and merged in
  // order; before each wave, candidates already in the node's component are dropped (they would
  // only add a cycle). Fixed waves keep the result independent of threads; the time budget is
  // checked between waves, as one node's waves can take seconds of grasp phases.
  const std::size_t wave_size = planner_tuning::kConnectionWave;
  // Attempts spent per component (by a representative node), for per_component_budget.
  std::vector<std::pair<std::size_t, std::size_t>> spent;
  for (const std::size_t v : nodes) {
    if (condition.reached(roadmap_.node_count(), counters_.basic_steps)) return;
    std::size_t* attempts = nullptr;
    if (scope == ConnectionScope::per_component_budget) {
      auto it = std::find_if(spent.begin(), spent.end(), [&](const auto& entry) {
        return roadmap_.same_component(entry.first, v);
      });
      if (it == spent.end()) it = spent.insert(spent.end(), {v, 0});
      if (it->second >= options_.neighbors) continue;
      attempts = &it->second;
    }
    const std::vector<std::size_t> candidates = connection_candidates(v);
    const auto key_of = [&](std::size_t node) {
      return mechanical_key(roadmap_.node(node).configuration, options_.shape_match_tolerance,
                            plate_.length);
    };
    const std::uint64_t from_key = key_of(v);
    std::size_t next = 0;
    while (next < candidates.size() && !condition.out_of_time()) {
      std::vector<std::size_t> wave;
      std::vector<std::uint64_t> keys;
      for (; next < candidates.size() && wave.size() < wave_size; ++next) {
        const std::size_t u = candidates[next];
        const std::uint64_t to_key = key_of(u);
        if (scope == ConnectionScope::same_shape && to_key != from_key) continue;
        if (roadmap_.same_component(u, v) || !roadmap_.mark_tried(u, v)) continue;
        // A grasp phase that failed mechanically between these two (grasp, shape) cells fails
        // at every pose, and almost surely between the cells' other members: skip it (the
        // memo only removes edges, never adds one).
        const std::uint64_t key = splitmix64(from_key ^ splitmix64(to_key));
        if (!paper() && mechanical_failures_.contains(key)) {
          roadmap_.record_attempt(v, u, false);
          ++counters_.local_plans_skipped;
          continue;
        }
        wave.push_back(u);
        keys.push_back(key);
      }
      if (attempts) *attempts += wave.size();
      std::vector<LocalPlanOutcome> outcome(wave.size());
      tbb::parallel_for(std::size_t{0}, wave.size(),
                        [&](std::size_t i) { outcome[i] = local_path(v, wave[i]).outcome; });
      // The memo is written in order after each wave, so what a wave sees is thread-independent.
      for (std::size_t i = 0; i < wave.size(); ++i) {
        const bool success = outcome[i] == LocalPlanOutcome::success;
        roadmap_.record_attempt(v, wave[i], success);
        if (success) roadmap_.add_edge(v, wave[i]);
        if (!paper() && mechanical_failure(outcome[i])) mechanical_failures_.insert(keys[i]);
      }
    }
  }
}

void FlexiblePrm::enhance(const TerminationCondition& condition) {
  const std::size_t count = options_.enhancement_nodes;
  if (count == 0) return;
  std::vector<double> difficulty(roadmap_.node_count());
  for (std::size_t i = 0; i < difficulty.size(); ++i) {
    const RoadmapNode& node = roadmap_.node(i);
    difficulty[i] = double(node.failures) / double(node.attempts + 1);
  }
  if (std::accumulate(difficulty.begin(), difficulty.end(), 0.0) <= 0.0) return;
  std::mt19937_64 selection = random_stream(options_.seed, kWalkSelection, counters_.basic_steps);
  std::discrete_distribution<std::size_t> pick(difficulty.begin(), difficulty.end());
  // Query bias: every kQueryWalkPeriod-th walk starts from a node of the goal's component, the
  // next such one from the start's, alternately; the others from difficult nodes. The query's
  // walks are one-handed (except for the rigid baseline): fitting a part into an assembly ends
  // with moves of one held edge, which a 9-D random direction almost never follows.
  const auto [goal_side, start_side] = query_component_nodes(0);
  std::vector<std::size_t> origins(count);
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t period = planner_tuning::kQueryWalkPeriod;
    if (j % period != 0 || paper()) {
      origins[j] = pick(selection);
      continue;
    }
    const std::vector<std::size_t>& side = (j / period) % 2 == 0 ? goal_side : start_side;
    origins[j] = side[std::uniform_int_distribution<std::size_t>(0, side.size() - 1)(selection)];
  }
  const auto one_handed = [&](std::size_t j) {
    return !options_.rigid && !paper() && j % planner_tuning::kQueryWalkPeriod == 0;
  };
  const std::uint64_t first = next_walk_;
  next_walk_ += count;
  // In batches, so that a time budget can stop the phase and a solved query ends it; each
  // batch's walks join the roadmap as chains of edges from their origins (what a walk explored
  // belongs to its origin's component), and the chain ends are connected to their neighbours
  // before the next batch. Batch boundaries are fixed, so results do not depend on threads.
  for (std::size_t begin = 0; begin < count; begin += planner_tuning::kWalkBatch) {
    if (solved() || condition.reached(roadmap_.node_count(), counters_.basic_steps)) break;
    const std::size_t end = std::min(count, begin + planner_tuning::kWalkBatch);
    std::vector<MoveChain> walks(end - begin);
    {
      PhaseTimer timer(counters_.enhancement_seconds);
      tbb::parallel_for(begin, end, [&](std::size_t j) {
        std::mt19937_64 engine = random_stream(options_.seed, kWalk, first + j);
        const Configuration& origin = roadmap_.node(origins[j]).configuration;
        MoveChain& walk = walks[j - begin];
        if (!one_handed(j)) {
          walk.configurations = random_walk(origin, engine, condition);
          return;
        }
        // A one-handed walk's end is slid from at once, both ways: re-gripping an edge and
        // then pulling the plate along itself is how a part leaves a slot it lies bent in.
        walk.configurations = one_handed_walk(origin, engine, condition);
        slide_along(walk, 1, kSlideKinds, condition);
      });
    }
    counters_.walks += end - begin;
    for (std::size_t j = begin; j < end; ++j) counters_.one_handed_walks += one_handed(j);
    ToConnect ends;
    for (std::size_t j = begin; j < end; ++j) {
      counters_.walk_nodes += walks[j - begin].configurations.size();
      const std::size_t last = add_move_chain(origins[j], walks[j - begin], ends);
      if (last != origins[j]) ends.first.push_back(last);
    }
    {
      PhaseTimer timer(counters_.connection_seconds);
      connect_in_order(ends, condition);
    }
    report_progress();
  }
}

std::vector<Configuration> FlexiblePrm::random_walk(const Configuration& origin,
                                                    std::mt19937_64& engine,
                                                    const TerminationCondition& condition) const {
  // Direction in metric coordinates: translation (3), rotation vector scaled by L (3), grasp
  // (x1, x3, L theta), so a leg of `leg` metres moves every term comparably
  // (ConfigurationMetric). Each leg is the local planner's extend() toward the point `leg`
  // away, stopping where it is blocked; then the walk reflects.
  const double L = plate_.length;
  const double leg =
      double(options_.max_walk_steps) * planner_tuning::kWalkStepFraction * options_.resolution;
  const int dimension = options_.rigid ? 6 : 9;
  std::vector<Configuration> chain;
  Configuration current = origin;
  Eigen::VectorXd direction = uniform_direction(engine, dimension);
  for (std::size_t reflection = 0; reflection <= options_.max_reflections; ++reflection) {
    if (condition.out_of_time()) break;
    Pose pose = current.pose;
    pose.translation += leg * direction.head<3>();
    pose.rotation = rotation_vector(rotation_matrix(leg / L * direction.segment<3>(3)) *
                                    rotation_matrix(current.pose.rotation));
    Grasp grasp = current.grasp;
    if (dimension == 9) {
      const GraspBounds& b = options_.grasp_bounds;
      grasp.x1 = std::clamp(grasp.x1 + leg * direction[6], b.min.x1, b.max.x1);
      grasp.x3 = std::clamp(grasp.x3 + leg * direction[7], b.min.x3, b.max.x3);
      grasp.theta = std::clamp(grasp.theta + leg / L * direction[8], b.min.theta, b.max.theta);
    }
    LocalPath path = local_planner_.extend(current, grasp, pose);
    walk_legs_.fetch_add(1, std::memory_order_relaxed);
    walk_solves_.fetch_add(path.solves, std::memory_order_relaxed);
    // A leg that reached its target is exactly what local_path(current, end) replays (plan() is
    // extend() plus the end-shape test, passed at distance zero). A blocked leg's end is kept
    // only if the local planner connects it on its own terms, so that every chain edge replays.
    bool keep = path.configurations.size() > 1 && path.success();
    if (path.configurations.size() > 1 && !keep) {
      const LocalPath replay = local_planner_.plan(current, path.configurations.back());
      walk_solves_.fetch_add(replay.solves, std::memory_order_relaxed);
      keep = replay.success();
    }
    if (keep) {
      current = std::move(path.configurations.back());
      chain.push_back(current);
    }
    // Reflect: a fresh random direction, mirrored into the half-space away from the last one
    // when that one was blocked.
    Eigen::VectorXd fresh = uniform_direction(engine, dimension);
    const double along = fresh.dot(direction);
    if (!path.success() && along > 0.0) fresh -= 2.0 * along * direction;
    direction = fresh.normalized();
  }
  return chain;
}

void FlexiblePrm::slide_query_components(const TerminationCondition& condition) {
  if (options_.rigid || options_.slide_origins == 0 || paper()) return;
  const auto [goal_side, start_side] = query_component_nodes(0);
  std::mt19937_64 selection = random_stream(options_.seed, kSlideSelection, counters_.basic_steps);
  // Origins: nodes of the goal's and the start's components never slid from, uniformly, half on
  // each side; each slides both ways along the plate. Chains join their origin's component,
  // like random walks.
  std::vector<std::size_t> origins;
  for (const std::vector<std::size_t>* side : {&goal_side, &start_side}) {
    std::vector<std::size_t> fresh;
    std::copy_if(side->begin(), side->end(), std::back_inserter(fresh),
                 [&](std::size_t i) { return !slid_.contains(i); });
    for (std::size_t k = 0; k < (options_.slide_origins + 1) / 2 && !fresh.empty(); ++k) {
      const std::size_t pick =
          std::uniform_int_distribution<std::size_t>(0, fresh.size() - 1)(selection);
      origins.push_back(fresh[pick]);
      fresh.erase(fresh.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  }
  if (origins.empty()) return;
  std::vector<std::vector<Configuration>> chains(kSlideKinds * origins.size());
  {
    PhaseTimer timer(counters_.enhancement_seconds);
    tbb::parallel_for(std::size_t{0}, chains.size(), [&](std::size_t j) {
      chains[j] = slide(roadmap_.node(origins[j / kSlideKinds]).configuration,
                        slide_kind(j % kSlideKinds), condition);
    });
  }
  ToConnect ends;
  for (std::size_t j = 0; j < chains.size(); ++j) {
    slid_.insert(origins[j / kSlideKinds]);
    add_slide_chain(origins[j / kSlideKinds], chains[j], slide_kind(j % kSlideKinds).lead, ends);
  }
  PhaseTimer timer(counters_.connection_seconds);
  connect_in_order(ends, condition);
}

void FlexiblePrm::turn_query_edges(const TerminationCondition& condition) {
  if (options_.rigid || options_.slide_origins == 0 || paper()) return;
  // Once per query node: each of its edges turns in place both ways by up to kEdgeTurn, and the
  // plate slides both ways from every kEdgeTurn / kEdgeTurnSlidePoints of turn. A part bent
  // into an assembly usually leaves it edge first once that edge faces the opening (a U in a box
  // turns an edge to its slot, then slides out along itself), and a turn in place is a direction
  // the random one-handed walks almost never draw.
  std::vector<std::size_t> origins;
  for (const std::size_t node : {query_->goal, query_->start})
    if (turned_.insert(node).second) origins.push_back(node);
  if (origins.empty()) return;
  const double step_turn =
      planner_tuning::kOneHandedStepFraction * options_.resolution / plate_.length;
  const auto steps = static_cast<std::size_t>(std::ceil(planner_tuning::kEdgeTurn / step_turn));
  constexpr std::size_t kTurnsPerNode = 4;  // two edges, two ways
  std::vector<MoveChain> turns(kTurnsPerNode * origins.size());
  {
    PhaseTimer timer(counters_.enhancement_seconds);
    tbb::parallel_for(std::size_t{0}, turns.size(), [&](std::size_t j) {
      const GraspedEdge edge = (j / 2) % 2 == 0 ? GraspedEdge::first : GraspedEdge::second;
      const double way = j % 2 == 0 ? 1.0 : -1.0;
      one_handed_leg(roadmap_.node(origins[j / kTurnsPerNode]).configuration, edge,
                     Eigen::Vector3d(0.0, 0.0, way * planner_tuning::kEdgeTurn / double(steps)),
                     steps, turns[j].configurations, condition);
      slide_along(turns[j], planner_tuning::kEdgeTurnSlidePoints, kSlideKinds, condition);
    });
  }
  counters_.edge_turns += turns.size();
  ToConnect ends;
  for (std::size_t j = 0; j < turns.size(); ++j) {
    counters_.move_nodes += turns[j].configurations.size();
    const std::size_t origin = origins[j / kTurnsPerNode];
    const std::size_t last = add_move_chain(origin, turns[j], ends);
    if (last != origin) ends.first.push_back(last);
  }
  PhaseTimer timer(counters_.connection_seconds);
  connect_in_order(ends, condition);
}

void FlexiblePrm::slide_along(MoveChain& move, std::size_t points, std::size_t kinds,
                              const TerminationCondition& condition) const {
  const std::size_t count = move.configurations.size();
  for (std::size_t k = 1; k <= points; ++k) {
    const std::size_t at = count * k / points;
    if (at == 0 || (k > 1 && at == count * (k - 1) / points)) continue;
    for (std::size_t kind = 0; kind < kinds; ++kind)
      move.slides.push_back({at - 1, slide_kind(kind), {}});
  }
  tbb::parallel_for(std::size_t{0}, move.slides.size(), [&](std::size_t k) {
    MoveChain::Slide& branch = move.slides[k];
    branch.configurations = slide(move.configurations[branch.at], branch.kind, condition);
  });
}

std::size_t FlexiblePrm::add_move_chain(std::size_t origin, MoveChain& move,
                                        ToConnect& to_connect) {
  const std::size_t count = move.configurations.size();
  const std::size_t last = add_chain(origin, move.configurations);
  for (MoveChain::Slide& branch : move.slides) {
    if (branch.configurations.empty()) continue;
    const std::size_t from = last + 1 - count + branch.at;
    slid_.insert(from);
    add_slide_chain(from, branch.configurations, branch.kind.lead, to_connect);
  }
  return last;
}

std::size_t FlexiblePrm::add_chain(std::size_t origin, std::vector<Configuration>& chain) {
  std::size_t previous = origin;
  for (Configuration& c : chain) {
    const std::size_t next = roadmap_.add_node(std::move(c));
    roadmap_.add_edge(previous, next);
    previous = next;
  }
  return previous;
}

void FlexiblePrm::connect_in_order(const ToConnect& nodes, const TerminationCondition& condition) {
  connect(nodes.first, condition);
  if (!solved()) connect(nodes.later, condition);
}

void FlexiblePrm::add_slide_chain(std::size_t origin, std::vector<Configuration>& chain,
                                  SlideLead lead, ToConnect& to_connect) {
  const std::size_t count = chain.size();
  const std::size_t last = add_chain(origin, chain);
  for (std::size_t node = last + 1 - count; node <= last && count > 0; ++node) slid_.insert(node);
  ++counters_.slides;
  counters_.move_nodes += count;
  // A chain's end is not always its best-connected node (a plate slid out of a channel may keep
  // turning until it faces away from everything), so evenly spaced nodes are connected.
  for (std::size_t k = 1; k <= planner_tuning::kSlideConnections && count > 0; ++k)
    (lead == SlideLead::straight ? to_connect.first : to_connect.later)
        .push_back(last + 1 - count + (count * k) / planner_tuning::kSlideConnections - 1);
}

bool FlexiblePrm::step_toward(const SlideTarget& target, Configuration& current,
                              std::vector<Configuration>& chain) const {
  LocalPath path = local_planner_.extend(current, target.grasp, target.pose);
  move_solves_.fetch_add(path.solves, std::memory_order_relaxed);
  if (!path.success()) return false;
  current = std::move(path.configurations.back());
  chain.push_back(current);
  return true;
}

FlexiblePrm::SlideKind FlexiblePrm::slide_kind(std::size_t k) {
  // Both ways along the plate, the leading edge continuing on its circle (along a curved
  // channel) or straight (out of a bend into the open: measured 2.9x shorter paths out of
  // meshes/box and 1.3x out of meshes/pipes than circles alone).
  return {k % 2 == 0 ? 1.0 : -1.0, (k / 2) % 2 == 0 ? SlideLead::straight : SlideLead::on_circle};
}

std::vector<Configuration> FlexiblePrm::slide(const Configuration& origin, SlideKind kind,
                                              const TerminationCondition& condition) const {
  // Steps along the plate (kind.direction +1: toward Pn, -1: toward P0) until blocked or
  // kSlideLengthFraction L slid, each short enough for the local planner's rigid phase
  // (slide_step_length). Each step is a local plan toward its slide target; one that reaches it
  // is what local_path() replays between the chain's nodes (as for walk legs).
  const double swing = planner_tuning::kSlideSwingFraction * options_.resolution;
  const double length = planner_tuning::kSlideLengthFraction * plate_.length;
  std::vector<Configuration> chain;
  Configuration current = origin;
  for (double slid = 0.0; slid < length && !condition.out_of_time();) {
    const double step = slide_step_length(plate_, current, swing);
    if (!step_toward(slide_target(plate_, current, kind.direction * step, kind.lead), current,
                     chain))
      break;
    slid += step;
  }
  return chain;
}

std::vector<Configuration> FlexiblePrm::one_handed_walk(
    const Configuration& origin, std::mt19937_64& engine,
    const TerminationCondition& condition) const {
  // Legs in random directions of one edge's planar motion (d1, d3, L turn), each edge chosen at
  // random per leg, in steps short enough that the local planner's rigid-then-grasp order stays
  // close to the coordinated one-handed motion; a leg ends where a step is blocked.
  const double L = plate_.length;
  const double step = planner_tuning::kOneHandedStepFraction * options_.resolution;
  std::vector<Configuration> chain;
  for (std::size_t leg = 0; leg < planner_tuning::kOneHandedLegs; ++leg) {
    const GraspedEdge edge =
        std::bernoulli_distribution(0.5)(engine) ? GraspedEdge::first : GraspedEdge::second;
    const Eigen::VectorXd direction = step * uniform_direction(engine, 3);
    one_handed_leg(origin, edge, Eigen::Vector3d(direction[0], direction[1], direction[2] / L),
                   planner_tuning::kOneHandedLegSteps, chain, condition);
  }
  return chain;
}

void FlexiblePrm::one_handed_leg(const Configuration& origin, GraspedEdge edge,
                                 const Eigen::Vector3d& step, std::size_t steps,
                                 std::vector<Configuration>& chain,
                                 const TerminationCondition& condition) const {
  Configuration current = chain.empty() ? origin : chain.back();
  for (std::size_t k = 0; k < steps && !condition.out_of_time(); ++k)
    if (!step_toward(one_handed_target(current, edge, step[0], step[1], step[2]), current, chain))
      return;
}

void FlexiblePrm::build_path() {
  PhaseTimer timer(counters_.path_seconds);
  const std::optional<std::vector<RoadmapEdge>> edges =
      roadmap_.shortest_path(query_->start, query_->goal);
  if (!edges) throw std::logic_error("FlexiblePrm: start and goal share a component but no path");
  std::vector<std::size_t> sequence{query_->start};
  for (const RoadmapEdge& e : *edges) sequence.push_back(e.from == sequence.back() ? e.to : e.from);
  // Local paths are not stored; they are recomputed, bit for bit as when the edge was validated.
  std::vector<LocalPath> pieces(edges->size());
  tbb::parallel_for(std::size_t{0}, edges->size(), [&](std::size_t i) {
    const RoadmapEdge& e = (*edges)[i];
    pieces[i] = local_path(e.from, e.to);
    if (e.from != sequence[i])
      std::reverse(pieces[i].configurations.begin(), pieces[i].configurations.end());
  });
  path_.clear();
  path_.push_back(roadmap_.node(query_->start).configuration);
  for (const LocalPath& piece : pieces) {
    if (!piece.success()) throw std::logic_error("FlexiblePrm: a roadmap edge failed on replay");
    path_.insert(path_.end(), piece.configurations.begin() + 1, piece.configurations.end());
  }
}

PlannerStats FlexiblePrm::stats() const {
  PlannerStats out = counters_;
  out.nodes = roadmap_.node_count();
  out.edges = roadmap_.edge_count();
  out.components = roadmap_.component_count();
  out.local_plans = local_plans_.load();
  out.local_plan_successes = local_plan_successes_.load();
  out.plan_equilibria = plan_solves_.load();
  out.walk_equilibria = walk_solves_.load();
  out.walk_legs = walk_legs_.load();
  out.move_equilibria = move_solves_.load();
  out.equilibria = solver_.solves() - solves_at_clear_;
  out.collision_checks = validator_.checks() - checks_at_clear_;
  return out;
}

}  // namespace fprm
