#pragma once
// Spectral tools shared by the minimizers: the eigenvalue floor and a deterministic direction of
// negative curvature (internal header, not installed).

#include <Eigen/Eigenvalues>
#include <optional>

#include "fprm/mechanics/elastic_energy.hpp"

namespace fprm {

using HessianSpectrum = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>;

/// Eigenvalues below this (>= 0) count as zero: kEigenvalueFloor times the largest |eigenvalue|.
double eigenvalue_floor(const HessianSpectrum& spectrum);

/// A direction of negative curvature scaled so its largest component is kEscapeStepLength * L,
/// or nothing when no eigenvalue is below -eigenvalue_floor. Deterministic sign ("buckle
/// towards +x3"): the projection onto the negative-curvature eigenspace of the vector that lifts
/// the midpoint B(1/2) along +x3, so the midpoint moves up; if that projection vanishes (only
/// antisymmetric modes are unstable) the most negative eigenvector with its largest component
/// made positive. The sign is flipped only if the gradient clearly points along it (so the
/// direction never ascends).
std::optional<Eigen::VectorXd> negative_curvature_direction(const ElasticEnergy& energy,
                                                            const HessianSpectrum& spectrum,
                                                            const Eigen::VectorXd& gradient);

}  // namespace fprm
