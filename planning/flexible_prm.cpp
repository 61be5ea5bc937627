#include "fprm/planning/flexible_prm.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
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
    : solver_(solver),
      validator_(validator),
      options_(resolved(options, plate)),
      local_planner_(plate, solver, validator, local_planner_options(options_)),
      roadmap_(ConfigurationMetric(plate.length)),
      sampler_(plate, solver, validator, options_),
      edges_(local_planner_),
      connector_(roadmap_, edges_, options_, plate.length),
      bridge_(roadmap_, connector_, edges_),
      walker_({plate, local_planner_, options_}),
      moves_({plate, local_planner_, options_}),
      trees_({plate, local_planner_, options_}) {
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
  walker_.reset_counts();
  moves_.reset_counts();
  trees_.reset_counts();
  slid_.clear();
  turned_.clear();
  tree_nodes_.clear();
  solves_at_clear_ = solver_.solves();
  checks_at_clear_ = validator_.checks();
  tree_work_ = 0;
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
  if (trees()) {
    grow_query_trees(condition);
    return;
  }
  // Slides first: they are cheap and grow the query's components through the narrow channels
  // and slots that uniform sampling hardly ever hits.
  slide_query_components(condition);
  if (solved()) return;
  turn_query_edges(condition);
  if (solved()) return;
  if (!paper() && options_.tree_share > 0.0) {
    grow_query_trees(condition);
    if (solved()) return;
  }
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

void FlexiblePrm::grow_query_trees(const TerminationCondition& condition) {
  const auto more = [&](std::size_t round) {
    if (trees()) return round < options_.enhancement_nodes;
    return double(tree_work_) < options_.tree_share * double(work());
  };
  for (std::size_t round = 0; more(round); ++round) {
    if (solved() || condition.reached(roadmap_.node_count(), counters_.basic_steps)) return;
    // The rounds run alone, so the change of the counts is theirs; a round counts at least one
    // unit, so the share always ends the phase.
    const std::uint64_t before = work();
    tree_round(condition);
    tree_work_ += std::max<std::uint64_t>(1, work() - before);
    report_progress();
  }
}

void FlexiblePrm::tree_round(const TerminationCondition& condition) {
  // A round draws a target; one tree (the goal's and the start's in turn) takes a step toward
  // it (QueryTrees::explore), and the other then steps straight toward that new node while its
  // steps reach their aims (RRT-Connect's "advanced"), until it is within a step of it, where
  // one local plan may join them. Sequential: every step depends on the trees so far.
  // The rounds count as walks in the stream positions.
  ++counters_.tree_rounds;
  const ConfigurationMetric& metric = roadmap_.metric();
  const std::uint64_t index = next_walk_++;
  std::mt19937_64 engine = random_stream(options_.seed, kTreeTargetStream, index);
  const Configuration target = trees_.target(engine);
  const bool goal_first = index % 2 == 0;
  const std::size_t grown = goal_first ? query_->goal : query_->start;
  const std::size_t other = goal_first ? query_->start : query_->goal;
  const std::size_t from = nearest_tree_node(target, grown);
  std::optional<Configuration> reached =
      trees_.explore(roadmap_.node(from).configuration, target, engine, metric, &condition);
  if (!reached) return;
  const std::size_t tip = add_tree_node(from, std::move(*reached));
  std::size_t toward = nearest_tree_node(roadmap_.node(tip).configuration, other);
  while (!condition.out_of_time()) {
    const Configuration& here = roadmap_.node(toward).configuration;
    if (metric.distance(here, roadmap_.node(tip).configuration) <= trees_.range()) {
      if (edges_.plan(roadmap_, toward, tip, &condition).success()) roadmap_.add_edge(toward, tip);
      return;
    }
    bool whole = false;
    std::optional<Configuration> next =
        trees_.step(here, roadmap_.node(tip).configuration, metric, &whole, &condition);
    if (!next) return;
    toward = add_tree_node(toward, std::move(*next));
    if (!whole) return;
  }
}

std::size_t FlexiblePrm::add_tree_node(std::size_t origin, Configuration reached) {
  std::vector<Configuration> chain{std::move(reached)};
  const std::size_t node = add_chain(origin, chain);
  tree_nodes_.insert(node);
  ++counters_.move_nodes;
  return node;
}

std::uint64_t FlexiblePrm::work() const {
  return (validator_.checks() - checks_at_clear_) + (solver_.solves() - solves_at_clear_);
}

std::size_t FlexiblePrm::nearest_tree_node(const Configuration& c, std::size_t root) const {
  for (std::size_t wanted = planner_tuning::kConnectionSearchFactor;; wanted *= 4) {
    const std::vector<std::size_t> near = roadmap_.nearest(c, wanted);
    for (const std::size_t u : near)
      if ((u == root || tree_nodes_.contains(u)) && roadmap_.same_component(u, root)) return u;
    if (near.size() < wanted) return root;
  }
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
        walks[j - begin] = one_handed(j) ? moves_.one_handed_walk(origin, engine, condition)
                                         : walker_.walk(origin, engine, condition);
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
      chains[j] = moves_.slide(roadmap_.node(origins[j / kSlideKinds]).configuration,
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
  constexpr std::size_t kTurnsPerNode = PlateMoveChains::kEdgeTurns;
  std::vector<MoveChain> turns(kTurnsPerNode * origins.size());
  {
    PhaseTimer timer(counters_.enhancement_seconds);
    tbb::parallel_for(std::size_t{0}, turns.size(), [&](std::size_t j) {
      turns[j] = moves_.edge_turn(roadmap_.node(origins[j / kTurnsPerNode]).configuration,
                                  j % kTurnsPerNode, condition);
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
  out.walk_equilibria = walker_.solves();
  out.walk_legs = walker_.legs();
  out.move_equilibria = moves_.solves() + trees_.solves();
  out.tree_work = tree_work_;
  out.equilibria = solver_.solves() - solves_at_clear_;
  out.collision_checks = validator_.checks() - checks_at_clear_;
  return out;
}

}  // namespace fprm
