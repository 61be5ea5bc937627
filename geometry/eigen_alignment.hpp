#pragma once
/// fprm and the code that uses it must agree on how Eigen aligns and frees: Eigen objects
/// (ControlPoints, vectors, matrices) cross between them. fprm is built, whatever instruction set
/// it targets, with the 16-byte alignment of an SSE2 build and of Debian's FCL and OMPL, and with
/// Eigen's own aligned allocation, whose free does not depend on the alignment
/// (docs/library.md, "Building"); its CMake targets pass both definitions on to their users.

#include <Eigen/Core>

static_assert(EIGEN_MAX_ALIGN_BYTES == 16 && EIGEN_MALLOC_ALREADY_ALIGNED == 0,
              "fprm needs EIGEN_MAX_ALIGN_BYTES=16 and EIGEN_MALLOC_ALREADY_ALIGNED=0 (link "
              "fprm's CMake targets, or define both)");
