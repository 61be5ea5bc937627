#pragma once
/// Oriented bounding boxes for the distance queries of CollisionWorld: a box turned to the
/// patch it bounds is thin across a nearly planar patch whatever the patch's orientation in the
/// world, where an axis-aligned box is as thick as the patch is wide.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "fprm/geometry/triangle_mesh.hpp"
#include "fprm/geometry/triangle_tree.hpp"

namespace fprm {

/// The points c + A (s1, s2, s3) with |s_k| <= half_k: A orthonormal (its columns the axes).
/// Left uninitialised by default: the builders fill every field, and clearing the plate's,
/// which are built per shape, would add about 5 % to the cost of a plate's collision model.
struct OrientedBox {
  Eigen::Matrix3d axes;
  Eigen::Vector3d centre;
  Eigen::Vector3d half;
};

/// A lower bound of the distance between any point of `a` and any point of `b`: the largest gap
/// between the two boxes' projections on one of their six axes (0 when none separates them).
double oriented_box_gap(const OrientedBox& a, const OrientedBox& b);

/// One box per node of an obstacle tree, along the principal axes of the vertices of the node's
/// triangles (`triangles` in tree order: the k-th is the tree's k-th triangle) and tight around
/// them. Built once per assembly: O(T log T) for T triangles.
std::vector<OrientedBox> principal_node_boxes(
    const std::vector<TreeNode>& tree,
    const std::vector<std::array<Eigen::Vector3d, 3>>& triangles);

/// One box per node of a plate's tree (built over the faces of `mesh` in their order, as
/// build_range_tree does), in the plate frame, each turned about the frame's y axis (the plate's
/// width): a leaf's to its longest chord in (x, z), so that a grid quad of triangulate_plate
/// (planar, ruled along y) gets a box without thickness, an inner node's to its children's
/// averaged. O(F) for F faces, no eigensolver: cheap enough to build per shape.
std::vector<OrientedBox> plate_node_boxes(const std::vector<TreeNode>& tree,
                                          const TriangleMesh& mesh);

}  // namespace fprm
