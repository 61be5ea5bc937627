#pragma once
/// A bounding-volume hierarchy of axis-aligned boxes over triangles: the broad phase of
/// CollisionWorld (a static tree over the obstacles, and a per-shape tree over the plate in its
/// own frame, moved with each pose) and of the assembly's self-intersection check.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

namespace fprm {

/// One node. A leaf (count > 0) holds the triangles [first, first + count) of the tree's order;
/// an inner node (count == 0) has its children at index (own index + 1) and `first`. Children
/// always come after their parent, so iterating nodes backwards visits children first.
struct TreeNode {
  Eigen::AlignedBox3d box;
  int first = 0;
  int count = 0;
};

/// Builds a tree over boxes by median splits of the box centres along the axis of largest
/// spread, with at most `leaf_size` triangles per leaf; a range of a few triangles whose box
/// is much larger than theirs (far apart) is split down to single triangles. On return `order[k]`
/// is the input index of the k-th triangle in tree order (leaves refer to positions k). O(N log N).
std::vector<TreeNode> build_median_tree(const std::vector<Eigen::AlignedBox3d>& boxes,
                                        int leaf_size, std::vector<int>& order);

/// Builds the topology of a tree over triangles 0..count-1 in their given order, splitting index
/// ranges in halves (leaves of at most `leaf_size`); boxes are left empty (see refit_boxes). O(N),
/// tight when consecutive triangles are close in space (as in triangulate_plate's grid).
std::vector<TreeNode> build_range_tree(int count, int leaf_size);

/// The boxes of the nodes of `topology` for new triangle positions, bottom-up from
/// `leaf_boxes[k]`, the box of the k-th triangle in tree order, into `node_boxes` (resized to
/// the node count; the topology's own boxes are ignored). O(nodes + triangles).
void refit_boxes(const std::vector<TreeNode>& topology,
                 const std::vector<Eigen::AlignedBox3d>& leaf_boxes,
                 std::vector<Eigen::AlignedBox3d>& node_boxes);

/// The range [begin, end) of tree positions under each node (a subtree's triangles are
/// contiguous in tree order). O(nodes).
std::vector<std::pair<int, int>> node_ranges(const std::vector<TreeNode>& tree);

/// Squared distance between two boxes (0 when they overlap).
inline double box_squared_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap =
      (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(Eigen::Vector3d::Zero());
  return gap.squaredNorm();
}

}  // namespace fprm
