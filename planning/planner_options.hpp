#pragma once
/// Options of the f-PRM planner with their documented defaults, and the planner's tuning
/// constants (one place, each with where its value comes from).

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Tuning constants of the planner, after OMPL's `magic` namespace in PRM.cpp.
namespace planner_tuning {
/// Default planner.resolution as a fraction of L (docs/scene-format.md: default L/100).
inline constexpr double kResolutionFraction = 0.01;
/// An edge's end shape must match the target node's within this fraction of L
/// (docs/path-format.md's equilibrium tolerance 1e-3 L).
inline constexpr double kShapeMatchFraction = 1e-3;
/// Snap-through test: if a grasp step of this length (metres, as a fraction of the resolution, in
/// the metric of ConfigurationMetric) still moves the plate by more than the resolution, the
/// equilibrium branch is discontinuous there. A continuous branch moves a point
/// by a bounded multiple of the grasp step; 1/64 allows a sixty-fold amplification near a fold.
inline constexpr double kMinGraspStepFraction = 1.0 / 64.0;
/// Adaptive grasp steps: the next step is scaled so that the plate would move this fraction of
/// the resolution if motion were proportional to the step (the margin absorbs the curvature of
/// the branch and the solver's tolerance), growing by at most kGraspStepMaxGrowth per step (the
/// doubling of the original scheme).
inline constexpr double kGraspStepTarget = 0.8;
inline constexpr double kGraspStepMaxGrowth = 2.0;
/// Margins (distances beyond the required clearance, ConfigurationValidator::margins) are asked
/// up to this many resolutions: two margins at the cap certify a rigid motion of up to twice as
/// many resolutions with no check in between (planning/motion_certificate.hpp), and
/// `fprm validate` asks up to the same cap, so that every step the planner certified is certified
/// again.
inline constexpr double kCertificateCapFactor = 8.0;
/// Nearest-neighbour candidates fetched in the R^15 embedding per neighbour wanted before
/// reranking by the true metric (the embedding distorts distances by at most pi/2).
inline constexpr std::size_t kNeighborOversampling = 2;
/// Connection candidates of one other component are at least this many resolutions apart
/// (FlexiblePrm::connection_candidates): a slide's or walk's chain has nodes 1-4 resolutions
/// apart, and on meshes/slot all K candidates of a node were consecutive nodes of one chain.
inline constexpr double kCandidateSpacing = 10.0;
/// Each basic step, up to kBridgeNodes nodes each query component gained try their
/// kBridgeCandidates nearest nodes of the other (FlexiblePrm::bridge_query_components): 64 local
/// plans, about what one fresh node's connection costs.
inline constexpr std::size_t kBridgeNodes = 8;
inline constexpr std::size_t kBridgeCandidates = 4;
/// Local plans evaluated in parallel per node before its candidates are re-filtered by
/// component: two per core on the 2-core target machine. Fixed (not the thread count) so that
/// results do not depend on the number of threads.
inline constexpr std::size_t kConnectionWave = 4;
/// A node's connection candidates are its K nodes of other components found among its
/// K * kConnectionSearchFactor nearest: random-walk chains put a node's own component all around
/// it, so its plain K nearest are mostly its own (measured on meshes/slot).
inline constexpr std::size_t kConnectionSearchFactor = 4;
/// ... widened up to this many times K when fewer than K are found (slide chains are dense).
inline constexpr std::size_t kConnectionSearchLimit = 128;
/// Random walks run in parallel batches of this many, with the time budget checked in between
/// (fixed, not the thread count, so that results do not depend on the number of threads).
inline constexpr std::size_t kWalkBatch = 8;
/// Random-walk step (enhancement), as a fraction of the resolution: a leg of max_walk_steps
/// steps (100, the paper's) is then 20 resolutions long, L/5 at the default resolution, so a walk
/// of 11 legs explores about 2 L around its difficult node. Measured on meshes/slot: legs of L/2
/// spent the whole 60 s budget of the first basic step in the walks.
inline constexpr double kWalkStepFraction = 0.2;
/// Longest step of the trees strategy, in resolutions. Measured: OMPL's RRTConnect through the
/// bridge with its range cut to 10 resolutions (0.05 m for the generated cavities' belt) solved
/// two of six generated cavities, with the default (about 140) none.
inline constexpr double kTreeStepResolutions = 10.0;
/// Every kQueryWalkPeriod-th random walk of a basic step starts from the query's components
/// (goal's and start's alternately) instead of a difficult node: the narrow passages of the
/// bundled scenes lie at the goal, whose component the walks then grow (a quarter of the
/// walks, chosen on meshes/slot; see FlexiblePrm).
inline constexpr std::size_t kQueryWalkPeriod = 4;
/// Follow-the-leader slides (planning/plate_moves.hpp): steps that swing the plate by about
/// kSlideSwingFraction resolutions in the local planner's rigid phase (slide_step_length: 2
/// resolutions for a flat plate, 0.8 for the pipes' quarter circle); measured on the box scene,
/// a bent plate pulled out of its slot in steps of 2 resolutions collides in the rigid phase
/// where steps of 1 pass. Up to kSlideLengthFraction L in each direction: far enough to pull a
/// plate fully out of a channel it lies in.
inline constexpr double kSlideSwingFraction = 2.0;
inline constexpr double kSlideLengthFraction = 1.2;
/// Nodes of each slide's chain connected to their neighbours, evenly spaced, the end included.
/// The end alone made success on meshes/slot and meshes/pipes hinge on where the last step of a
/// slide happened to leave the plate.
inline constexpr std::size_t kSlideConnections = 4;
/// One-handed walks (planning/plate_moves.hpp): legs of kOneHandedLegSteps steps of
/// kOneHandedStepFraction resolutions in the metric (d1, d3, L turn), kOneHandedLegs legs, each up
/// to 150 resolutions (1.5 L at the default resolution: one leg can turn an edge by 90 degrees),
/// in steps small enough (a turn of 3 resolutions / L, 1.7
/// degrees) that each step's rigid-then-grasp local plan stays near the coordinated motion.
inline constexpr double kOneHandedStepFraction = 3.0;
inline constexpr std::size_t kOneHandedLegSteps = 50;
inline constexpr std::size_t kOneHandedLegs = 3;
/// Edge turns from the query's start and goal (FlexiblePrm::turn_query_edges): each edge turns in
/// place by up to 135 degrees each way, in one-handed steps, and the plate slides both ways after
/// every 45 degrees of it. Measured on meshes/box: of turns by 45, 90 and 135 degrees (either
/// edge, either way) with and without a 5 cm shift, only the first edge's 90-degree turn in place
/// and two shifted 45-degree turns let the goal's U slide out of the box.
inline constexpr double kEdgeTurn = 0.75 * 3.141592653589793;
inline constexpr std::size_t kEdgeTurnSlidePoints = 3;
/// Default grasp bounds, x1 in [-L/2, L], |x3| <= L (fractions of L), |theta| <= pi: every
/// grasp an inextensible plate can reach (chord <= L) whose second edge is not more than L/2
/// behind the first, at any tangent angle — U-turns (x1 = 0, x3 = 2L/pi, theta = pi) included.
/// Unreachable samples are rejected by the solver's admissibility check.
inline constexpr double kGraspX1Min = -0.5, kGraspX1Max = 1.0, kGraspX3Abs = 1.0;
inline constexpr double kGraspThetaAbs = 3.141592653589793;
/// Wrench sampling (GraspSampling::wrench): wrenches drawn per grasp sample until one is kept.
/// Measured on the belt in the default grasp bounds (fprm_wrench_sampler_bench): 8.9 % of draws
/// are kept, so 64 draws find none with probability 0.911^64 = 0.3 %, at ~82 µs of CPU a draw
/// (5 ms at most, about one cold Bézier solve of a uniform grasp: 4.1 ms on average).
inline constexpr std::size_t kWrenchDrawsPerGrasp = 64;
}  // namespace planner_tuning

/// Default grasp bounds for a plate of length L (see planner_tuning).
GraspBounds default_grasp_bounds(const Plate& plate);

/// Options of the local planner (paper section 3.1).
struct LocalPlannerOptions {
  double resolution = 0.0;  ///< m; no plate point moves more between consecutive configurations
  double shape_match_tolerance = 0.0;  ///< m; end shape vs target node's shape
  double min_grasp_step = 0.0;         ///< m (metric units); below it a jump is a snap-through
  /// m; margins are asked up to this (CertificateOptions::cap); 0: kCertificateCapFactor times
  /// the resolution.
  double certificate_cap = 0.0;
};

/// The certificate cap of a path of this resolution: kCertificateCapFactor resolutions.
double certificate_cap(double resolution);

/// Which planner FlexiblePrm runs (docs/planner.md).
enum class PlannerStrategy {
  /// fprm's f-PRM: the paper's basic step plus slides, edge turns, one-handed walks, grouped
  /// connection with a failure memo, and bridges between the query's components.
  fprm,
  /// The paper's f-PRM alone (section 3): sampling (step 1), connection of every new node to its
  /// K nearest nodes outside its component (step 2), random walks from difficult nodes (step 3),
  /// and the query's start and goal retried against their K nearest; nothing of fprm's moves.
  paper,
  /// The query's start and goal components grown as two trees, RRT-Connect style: toward random
  /// targets and toward each other by steps of planner_tuning::kTreeStepResolutions
  /// resolutions (QueryTrees); nothing else. For narrow cavities and tubes of free space, where
  /// sampled nodes are all in collision.
  trees,
};

/// "fprm", "paper" or "trees".
std::string_view to_string(PlannerStrategy strategy);

/// How the sampling step (the paper's step 1, docs/planner.md's step 2) draws its grasps
/// (docs/planner.md, "Wrench sampling").
enum class GraspSampling {
  /// Uniform grasps in grasp_bounds, each solved cold (the paper's section 3.1).
  grasp,
  /// Equilibria of the exact elastica drawn in the coordinates of the start wrench
  /// (mechanics/wrench_sampler.hpp), kept if stable and admissible with the grasp in
  /// grasp_bounds; each grasp's equilibrium is then solved warm from the elastica's shape.
  wrench,
};

/// "grasp" or "wrench".
std::string_view to_string(GraspSampling sampling);

/// How a query tree takes the step of a round toward its random target (QueryTrees::explore,
/// docs/planner.md, "Wrench steps").
enum class TreeSteps {
  /// The grasp changes by a random change of the end wrench (WrenchStep), the pose by a random
  /// fraction of a step toward the target's.
  wrench,
  /// Straight toward the target in grasp and pose, a step long (RRT-Connect's extension).
  straight,
};

/// "wrench" or "straight".
std::string_view to_string(TreeSteps steps);

/// Options of FlexiblePrm. Zero-valued lengths mean "derive from the plate" (documented per
/// field); counts default to the paper's experiments (section 4).
struct PlannerOptions {
  PlannerStrategy strategy = PlannerStrategy::fprm;
  std::uint64_t seed = 1;
  /// Grasps sampled per basic step (step 1 of section 3.1); each gets poses_per_grasp poses.
  std::size_t grasps_per_step = 4;
  std::size_t poses_per_grasp = 200;    ///< N (paper: 200)
  std::size_t enhancement_nodes = 100;  ///< M (paper: 100): random walks per basic step
  std::size_t neighbors = 20;           ///< K (paper: 20)
  std::size_t max_reflections = 10;     ///< per random walk (paper and its reference [9])
  std::size_t max_walk_steps = 100;     ///< per straight leg of a random walk
  /// Nodes of the query's components slid from per basic step, both ways along the plate (half
  /// from the goal's component, half from the start's); 0 turns slides and edge turns off (the
  /// paper's f-PRM).
  std::size_t slide_origins = 4;
  /// The fprm strategy's share of the work for the query trees (QueryTrees, as the trees
  /// strategy grows them), in [0, 1). Work is counted as collision checks plus equilibria, the
  /// planner's two costly calls. Each basic step, after the slides and edge turns, the trees take
  /// rounds until their work since clear() is this fraction of all of it: a portfolio in which
  /// neither part can starve the other, decided by counts, not clocks, so the roadmap does not
  /// depend on timing or threads. 0: no trees (the slides, edge turns, sampling, connection and
  /// walks alone).
  double tree_share = 0.5;
  TreeSteps tree_steps = TreeSteps::wrench;  ///< scene key planner.tree_steps
  double resolution = 0.0;                   ///< m; 0: L/100
  double shape_match_tolerance = 0.0;        ///< m; 0: 1e-3 L
  /// Sampled grasps; an empty box (min == max everywhere) means default_grasp_bounds(plate).
  /// set_query() widens the box to contain the start's and goal's grasps.
  GraspBounds grasp_bounds;
  /// The translation of the plate frame is sampled in this box. Required (non-empty).
  Eigen::AlignedBox3d workspace;
  GraspSampling sampler = GraspSampling::grasp;  ///< scene key planner.sampler
  /// Rigid baseline ("can the plate get there without bending?"): every node keeps the start's
  /// grasp and shape, random walks move the pose only, and the goal is the goal's pose with the
  /// start's shape.
  bool rigid = false;
};

/// PlannerOptions with every derived field filled in for `plate`. Throws std::invalid_argument
/// for an empty workspace or non-positive counts.
PlannerOptions resolved(const PlannerOptions& options, const Plate& plate);

/// The local planner's options implied by resolved planner options.
LocalPlannerOptions local_planner_options(const PlannerOptions& resolved_options);

}  // namespace fprm
