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
      roadmap_(ConfigurationMetric(plate.length)),
      sampler_(solver, validator, options_),
      edges_(local_planner_),
      connector_(roadmap_, edges_, options_, plate.length),
      bridge_(roadmap_, connector_, edges_) {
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
  connector_.connect({query.start, query.goal}, TerminationCondition(), counters_.basic_steps);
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
  connector_.clear();
  bridge_.clear();
  edges_.reset_counts();
  counters_ = PlannerStats{};
  walk_solves_ = walk_legs_ = move_solves_ = 0;
  slid_.clear();
  turned_.clear();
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
    connector_.connect_fresh(fresh, condition, counters_.basic_steps);
  }
  if (solved() || condition.reached(roadmap_.node_count(), counters_.basic_steps)) return;
  // Step 3 and the query retry.
  enhance(condition);
  if (solved()) return;
  PhaseTimer timer(counters_.connection_seconds);
  connector_.connect({query_->start, query_->goal}, condition, counters_.basic_steps);
  if (!solved() && !options_.rigid && !paper())
    bridge_.bridge(query_->start, query_->goal, condition);
}

std::vector<std::size_t> FlexiblePrm::sample_nodes() {
  const std::size_t count = options_.grasps_per_step;
  GraspPoseSampler::Samples samples =
      sampler_.sample(next_grasp_sample_, count, roadmap_.node(query_->start).configuration);
  next_grasp_sample_ += count;
  counters_.grasps_sampled += count;
  counters_.grasps_admissible += samples.admissible;
  std::vector<std::size_t> added;
  for (Configuration& c : samples.configurations) added.push_back(roadmap_.add_node(std::move(c)));
  return added;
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
  std::mt19937_64 selection =
      random_stream(options_.seed, kWalkSelectionStream, counters_.basic_steps);
  std::discrete_distribution<std::size_t> pick(difficulty.begin(), difficulty.end());
  // Query bias: every kQueryWalkPeriod-th walk starts from a node of the goal's component, the
  // next such one from the start's, alternately; the others from difficult nodes. The query's
  // walks are one-handed (except for the rigid baseline): fitting a part into an assembly ends
  // with moves of one held edge, which a 9-D random direction almost never follows.
  const auto [goal_side, start_side] =
      query_component_nodes(roadmap_, query_->start, query_->goal, 0);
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
        std::mt19937_64 engine = random_stream(options_.seed, kWalkStream, first + j);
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
    // A leg that reached its target is exactly what the edge's local plan from current to end
    // replays (plan() is extend() plus the end-shape test, passed at distance zero). A blocked
    // leg's end is kept only if the local planner connects it on its own terms, so that every chain
    // edge replays.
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
  const auto [goal_side, start_side] =
      query_component_nodes(roadmap_, query_->start, query_->goal, 0);
  std::mt19937_64 selection =
      random_stream(options_.seed, kSlideSelectionStream, counters_.basic_steps);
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
  connector_.connect(nodes.first, condition, counters_.basic_steps);
  if (!solved()) connector_.connect(nodes.later, condition, counters_.basic_steps);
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
  // is what the edge's local plan replays between the chain's nodes (as for walk legs).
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
    pieces[i] = edges_.plan(roadmap_, e.from, e.to);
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
  const EdgeValidator::Counts plans = edges_.counts();
  out.local_plans = plans.plans;
  out.local_plan_successes = plans.successes;
  out.plan_equilibria = plans.solves;
  out.local_plans_skipped = connector_.skipped();
  out.walk_equilibria = walk_solves_.load();
  out.walk_legs = walk_legs_.load();
  out.move_equilibria = move_solves_.load();
  out.equilibria = solver_.solves() - solves_at_clear_;
  out.collision_checks = validator_.checks() - checks_at_clear_;
  return out;
}

}  // namespace fprm
