#include "fprm/geometry/triangle_tree.hpp"

#include <algorithm>
#include <numeric>

namespace fprm {

namespace {

// A range of at most leaf_size triangles is a leaf only if its box is at most this many times
// the summed volume of its triangles' boxes: triangles of different walls (large and far apart,
// as in meshes/box) otherwise share a box that spans the cavity between them and bounds no
// distance. Measured with bench/geometry (fprm_geometry_bench): meshes/box margins 106 -> 8 us,
// the pipes and 50k-tube clearance and closer-than queries as fast or faster (2.0 against no
// such split).
constexpr double kLeafVolumeRatio = 2.0;

void build_median(const std::vector<Eigen::AlignedBox3d>& boxes, int leaf_size,
                  std::vector<int>& order, int begin, int end, std::vector<TreeNode>& nodes) {
  const int self = static_cast<int>(nodes.size());
  nodes.emplace_back();
  Eigen::AlignedBox3d box, centres;
  for (int k = begin; k < end; ++k) {
    box.extend(boxes[order[k]]);
    centres.extend(boxes[order[k]].center());
  }
  nodes[self].box = box;
  double spread = 0.0;  // the triangles' own box volumes
  for (int k = begin; k < end; ++k) spread += boxes[order[k]].volume();
  if (end - begin == 1 || (end - begin <= leaf_size && box.volume() <= kLeafVolumeRatio * spread)) {
    nodes[self].first = begin;
    nodes[self].count = end - begin;
    return;
  }
  Eigen::Index axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](int a, int b) { return boxes[a].center()[axis] < boxes[b].center()[axis]; });
  build_median(boxes, leaf_size, order, begin, middle, nodes);
  nodes[self].first = static_cast<int>(nodes.size());
  build_median(boxes, leaf_size, order, middle, end, nodes);
}

void build_range(int begin, int end, int leaf_size, std::vector<TreeNode>& nodes) {
  const int self = static_cast<int>(nodes.size());
  nodes.emplace_back();
  if (end - begin <= leaf_size) {
    nodes[self].first = begin;
    nodes[self].count = end - begin;
    return;
  }
  const int middle = begin + (end - begin) / 2;
  build_range(begin, middle, leaf_size, nodes);
  nodes[self].first = static_cast<int>(nodes.size());
  build_range(middle, end, leaf_size, nodes);
}

}  // namespace

std::vector<TreeNode> build_median_tree(const std::vector<Eigen::AlignedBox3d>& boxes,
                                        int leaf_size, std::vector<int>& order) {
  order.resize(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<TreeNode> nodes;
  if (boxes.empty()) return nodes;
  nodes.reserve(2 * boxes.size() / leaf_size + 2);
  build_median(boxes, leaf_size, order, 0, static_cast<int>(boxes.size()), nodes);
  return nodes;
}

std::vector<TreeNode> build_range_tree(int count, int leaf_size) {
  std::vector<TreeNode> nodes;
  if (count <= 0) return nodes;
  nodes.reserve(2 * count / leaf_size + 2);
  build_range(0, count, leaf_size, nodes);
  return nodes;
}

std::vector<std::pair<int, int>> node_ranges(const std::vector<TreeNode>& tree) {
  // Children come after their parent, so a backward pass sees them first.
  std::vector<std::pair<int, int>> ranges(tree.size());
  for (int n = static_cast<int>(tree.size()) - 1; n >= 0; --n) {
    const TreeNode& node = tree[n];
    ranges[n] = node.count > 0 ? std::pair{node.first, node.first + node.count}
                               : std::pair{ranges[n + 1].first, ranges[node.first].second};
  }
  return ranges;
}

void refit_boxes(const std::vector<TreeNode>& topology,
                 const std::vector<Eigen::AlignedBox3d>& leaf_boxes,
                 std::vector<Eigen::AlignedBox3d>& node_boxes) {
  node_boxes.resize(topology.size());
  for (int i = static_cast<int>(topology.size()) - 1; i >= 0; --i) {
    const TreeNode& node = topology[i];
    Eigen::AlignedBox3d& box = node_boxes[i];
    if (node.count > 0) {
      box = leaf_boxes[node.first];
      for (int k = node.first + 1; k < node.first + node.count; ++k) box.extend(leaf_boxes[k]);
    } else {
      box = node_boxes[i + 1].merged(node_boxes[node.first]);
    }
  }
}

}  // namespace fprm
