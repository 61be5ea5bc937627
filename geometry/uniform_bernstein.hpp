#pragma once
/// Bernstein values at uniform parameters, tabulated once for the curve sampling that runs on
/// every equilibrium the planner solves (self-contact, elastic limits, step measures).

#include <Eigen/Core>

namespace fprm {

/// Bernstein values B_degree^i(u_j) at `samples` uniform parameters u_j = j/(samples-1) (u = 0
/// for a single sample): row j, column i. Built from running powers of u and 1 - u (accurate to
/// a few units in the last place, exact at the ends) and kept in a small per-thread cache of
/// recent (degree, samples) tables, so the reference is valid until the calling thread's next
/// call. Throws std::invalid_argument for a negative degree or count.
const Eigen::MatrixXd& uniform_bernstein_values(int degree, int samples);

}  // namespace fprm
