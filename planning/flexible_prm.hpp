#pragma once
/// f-PRM (paper section 3): a probabilistic roadmap of equilibrium configurations of the grasped
/// plate, with quasi-static local paths, enhancement by random walks in difficult regions, and
/// queries answered by shortest paths.

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "fprm/planning/edge_validator.hpp"
#include "fprm/planning/grasp_pose_sampler.hpp"
#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/move_chain.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/plate_move_chains.hpp"
#include "fprm/planning/query_bridge.hpp"
#include "fprm/planning/query_trees.hpp"
#include "fprm/planning/random_walk.hpp"
#include "fprm/planning/roadmap.hpp"
#include "fprm/planning/roadmap_connector.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// After OMPL's PlannerStatus.
enum class PlannerStatus {
  solved,            ///< start and goal connected; path() holds the dense path
  budget_exhausted,  ///< the termination condition was reached first
  no_query,          ///< solve() called before set_query()
  goal_infeasible,   ///< rigid baseline: the goal pose with the start's shape is not valid
};

std::string_view to_string(PlannerStatus status);

/// Counters and phase times (seconds) since the last clear().
struct PlannerStats {
  std::size_t nodes = 0, edges = 0, components = 0, basic_steps = 0;
  std::uint64_t local_plans = 0, local_plan_successes = 0;
  std::uint64_t equilibria = 0;        ///< solves by the ShapeSolver (all of its calls)
  std::uint64_t collision_checks = 0;  ///< configurations checked by the validator (all its calls)
  std::size_t grasps_sampled = 0, grasps_admissible = 0, walks = 0;
  std::uint64_t local_plans_skipped = 0;  ///< not run: same grasps and shapes failed mechanically
  std::uint64_t walk_legs = 0;            ///< straight legs followed by the random walks
  std::uint64_t walk_nodes = 0;           ///< leg ends added to the roadmap as walk chains
  std::uint64_t plan_equilibria = 0;      ///< of `equilibria`, solved by local plans (edges)
  std::uint64_t walk_equilibria = 0;      ///< of `equilibria`, solved along random-walk legs
  std::uint64_t slides = 0;               ///< follow-the-leader slides (PlateMoveChains)
  std::uint64_t one_handed_walks = 0;     ///< walks of one grasped edge (PlateMoveChains)
  std::uint64_t edge_turns = 0;           ///< turns in place of a query node's edge
  std::uint64_t move_nodes = 0;       ///< steps of both, and of the query trees, added as chains
  std::uint64_t move_equilibria = 0;  ///< of `equilibria`, solved along them
  std::uint64_t tree_rounds = 0;      ///< rounds of the query trees (a target each)
  /// Of collision_checks + equilibria, those of the query trees' rounds (at least 1 a round):
  /// what PlannerOptions::tree_share bounds.
  std::uint64_t tree_work = 0;
  double sampling_seconds = 0.0, connection_seconds = 0.0, enhancement_seconds = 0.0,
         path_seconds = 0.0;
};

/// The planner's core: it keeps the roadmap, the query, the random streams' positions and the
/// counters, and each basic step (section 3.1) runs its parts in order, adding what they return
/// to the roadmap. fprm's slides of the query's components and, once per query, turns of the
/// start's and goal's edges (PlateMoveChains), then the query trees (QueryTrees) up to their
/// share of the work (PlannerOptions::tree_share); step 1, grasps_per_step grasps with N valid
/// poses each (GraspPoseSampler); step 2, connection of the new nodes to nodes of other components
/// (RoadmapConnector, whose local plans EdgeValidator runs and counts); step 3, M random walks
/// with reflections (RandomWalk) from nodes picked with probability failures/(attempts+1), every
/// planner_tuning::kQueryWalkPeriod-th one instead a one-handed walk (PlateMoveChains) from the
/// goal's or the start's component, each added as a chain of edges from its origin and its end
/// connected; then start and goal retry their K nearest, and fprm's bridge step (QueryBridge)
/// joins the query's components. Repeats until start and goal share a component. The time
/// budget is checked between nodes, walk legs and move steps. docs/planner.md describes the step
/// and its parts.
///
/// Multi-threaded with TBB (the caller bounds the threads with tbb::global_control) and
/// deterministic: every random choice comes from a stream keyed by (seed, purpose, index), work is
/// evaluated in parallel and merged in index order, and edges are tried in a fixed order, so the
/// same seed gives the same roadmap and path for any thread count (when the time budget does not
/// cut a run short). Not itself thread-safe.
class FlexiblePrm {
 public:
  /// The referenced plate, solver and validator must outlive the planner. Throws
  /// std::invalid_argument for bad options (see resolved()).
  FlexiblePrm(const Plate& plate, const ShapeSolver& solver,
              const ConfigurationValidator& validator, const PlannerOptions& options);

  /// Sets start and goal. Each is re-solved warm-started from its shape (or cold if the shape has
  /// no columns) and the result is what the path starts or ends with. Throws InputError (field
  /// "start" or "goal") if that equilibrium is not admissible or the configuration is not valid,
  /// saying why. The two become roadmap nodes (an existing node holding exactly the same
  /// configuration is reused) and stay in the roadmap after clear_query().
  /// Rigid baseline: the goal is the goal's pose with the start's grasp and shape; if that is not
  /// valid, solve() returns goal_infeasible.
  void set_query(const Configuration& start, const Configuration& goal);

  /// Called with the current stats after every basic step and every batch of random walks
  /// (a progress display; it must not call back into the planner).
  using ProgressCallback = std::function<void(const PlannerStats&)>;

  /// Grows the roadmap until the query is solved or `condition` is reached.
  PlannerStatus solve(const TerminationCondition& condition, ProgressCallback progress = {});

  /// Dense path of the last successful solve(): start to goal, consecutive configurations at most
  /// the resolution apart (displacement_bound), every one checked valid and admissible.
  const std::vector<Configuration>& path() const { return path_; }

  /// Forgets start, goal and path; keeps the roadmap for new queries (OMPL PRM::clearQuery).
  void clear_query();
  /// Forgets everything, roadmap included.
  void clear();

  PlannerStats stats() const;

  /// How many grasp samples and random walks have drawn their random streams since clear().
  /// Saved with a roadmap, so that growing it after restore() draws fresh samples, not the same
  /// ones again.
  struct StreamPositions {
    std::uint64_t grasp_samples = 0, walks = 0;
  };
  StreamPositions stream_positions() const { return {next_grasp_sample_, next_walk_}; }

  /// Replaces the roadmap by `roadmap` (typically read back from a file written after an earlier
  /// solve() on the same scene and options) and continues its random streams at `positions`;
  /// forgets the query, the failure memo and the counters. Set a query next.
  void restore(Roadmap roadmap, StreamPositions positions);

  const Roadmap& roadmap() const { return roadmap_; }
  const PlannerOptions& options() const { return options_; }
  const LocalPlanner& local_planner() const { return local_planner_; }

 private:
  struct Query {
    std::size_t start = 0, goal = 0;
    bool goal_infeasible = false;  ///< rigid baseline only
  };
  /// New nodes to connect: `first` (move ends, straight slides), then, if the query is still
  /// unsolved, `later` (circle slides). The first connection between start and goal fixes the
  /// path's route, and straight slides measured shorter paths (see slide_kind()).
  struct ToConnect {
    std::vector<std::size_t> first, later;
  };
  void connect_in_order(const ToConnect& nodes, const TerminationCondition& condition);

  /// The node (other than `exclude`) holding exactly `c`, bit for bit, else a new node: the same
  /// query asked again of a saved roadmap reuses its start and goal instead of piling up copies.
  std::size_t query_node(Configuration c, std::optional<std::size_t> exclude);
  void basic_step(const TerminationCondition& condition);
  std::vector<std::size_t> sample_nodes();
  void enhance(const TerminationCondition& condition);
  /// Rounds of QueryTrees: enhancement_nodes of them in the trees strategy; in the fprm
  /// strategy, as many as keep the trees' work within options_.tree_share of all work.
  void grow_query_trees(const TerminationCondition& condition);
  void tree_round(const TerminationCondition& condition);
  /// A tree step's configuration `reached` from `origin`, added as a tree node; returns it.
  std::size_t add_tree_node(std::size_t origin, Configuration reached);
  /// Collision checks plus equilibria since clear(): the unit of tree_share.
  std::uint64_t work() const;
  /// The node of `root`'s tree nearest to `c`: root or a node a tree step added, in root's
  /// component (root itself if the search finds none). The trees grow from their own nodes only,
  /// so the other parts' nodes in the same components (slides, walks) do not steer them.
  std::size_t nearest_tree_node(const Configuration& c, std::size_t root) const;
  void slide_query_components(const TerminationCondition& condition);
  void turn_query_edges(const TerminationCondition& condition);
  /// Adds `chain` (consumed) as nodes joined by edges from `origin`; returns the last node.
  std::size_t add_chain(std::size_t origin, std::vector<Configuration>& chain);
  /// add_chain() for a slide: marks its nodes slid, counts it, and appends the nodes to connect.
  void add_slide_chain(std::size_t origin, std::vector<Configuration>& chain, SlideLead lead,
                       ToConnect& to_connect);
  /// add_chain() for a move and its slides (add_slide_chain()); returns the move's last node.
  std::size_t add_move_chain(std::size_t origin, MoveChain& move, ToConnect& to_connect);
  void build_path();
  bool solved() const;
  bool paper() const { return options_.strategy == PlannerStrategy::paper; }
  bool trees() const { return options_.strategy == PlannerStrategy::trees; }
  void report_progress() const;

  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  PlannerOptions options_;
  LocalPlanner local_planner_;
  Roadmap roadmap_;
  GraspPoseSampler sampler_;
  EdgeValidator edges_;
  RoadmapConnector connector_;
  QueryBridge bridge_;
  RandomWalk walker_;
  PlateMoveChains moves_;
  QueryTrees trees_;
  std::optional<Query> query_;
  std::vector<Configuration> path_;
  ProgressCallback progress_;  ///< of the running solve()
  std::uint64_t next_grasp_sample_ = 0, next_walk_ = 0;
  /// Nodes slid from, or reached by a slide (sliding again along the same track repeats it).
  std::unordered_set<std::size_t> slid_;
  /// Query nodes whose edges turn_query_edges() has turned.
  std::unordered_set<std::size_t> turned_;
  /// Nodes added by the query trees' steps.
  std::unordered_set<std::size_t> tree_nodes_;
  PlannerStats counters_;  ///< fields the parts and the roadmap do not count
  std::uint64_t solves_at_clear_ = 0, checks_at_clear_ = 0;
  std::uint64_t tree_work_ = 0;  ///< of work(), done by the query trees
};

}  // namespace fprm
