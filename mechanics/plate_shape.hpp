#pragma once
/// What a configuration's shape matrix is for each plate model (docs/mechanics.md, "The
/// elastica's shape in geometry"): the Bézier model's control points, or the elastica's polyline
/// vertices at equal arc length (elastica_shape.hpp). Everything that turns a shape into geometry
/// asks here, so both models are meshed, sampled and checked for self-contact by their own rule.

#include <Eigen/Core>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Whether `plate`'s shapes are polylines (the elastica) rather than Bézier control points.
bool shapes_are_polylines(const Plate& plate);

/// m: how far an admissible elastica's polyline of `vertices` (at equal arc length) can be from
/// the curve: kappa_max l^2 / 8 + kElasticaNodeAccuracy L (elastica_shape_segments).
double polyline_shape_error(const Plate& plate, Eigen::Index vertices);

/// The midsurface mesh of `shape` (plate frame): triangulate_plate of the Bézier curve, or
/// triangulate_polyline_plate of the polyline with its vertex normals. Throws InputError as they
/// do.
TriangleMesh shape_mesh(const Plate& plate, const ControlPoints& shape,
                        const PlateMeshOptions& options);

/// `samples` (>= 2) midline points from the first edge to the second: the Bézier curve at
/// uniform parameters, or the polyline at uniform arc length.
Eigen::Matrix2Xd shape_samples(const Plate& plate, const ControlPoints& shape, int samples);

/// A lower bound (m) of the self-distance of `shape` (self_contact_options of the plate): of the
/// Bézier curve (self_distance), or of the polyline within polyline_shape_error of it, which then
/// bounds both the polyline and the elastica it was taken from.
double shape_self_distance(const Plate& plate, const ControlPoints& shape, double cap = 0.0);

}  // namespace fprm
