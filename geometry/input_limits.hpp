#pragma once
/// The ranges fprm accepts for the values it reads from files and flags (docs/input-limits.md).
/// Readers refuse anything outside them as bad input, before any work, so that no later
/// computation meets an overflow, a NaN or an allocation the input did not pay for in bytes.

#include <cstddef>

namespace fprm::limits {

/// Largest magnitude of a coordinate, translation or length (m): 1000 km, far beyond any cell a
/// plate is bent in. Squared distances then stay below 1e13 m^2 (no overflow anywhere), and the
/// float copies the ray tracers get keep the position to 6 cm, enough to pick a triangle.
inline constexpr double kMaxCoordinate = 1e6;

/// Largest angle (rad) of a rotation vector or a grasp angle: about 159 turns. The rounding of
/// the angle itself (1.1e-13 rad at 1000 rad) then moves a point 1000 km away by 0.1 um.
inline constexpr double kMaxAngle = 1e3;

/// Deepest nesting of JSON arrays and objects: fprm's formats nest four levels; 64 leaves room
/// for the free `stats` object and keeps every recursive walk of a document shallow.
inline constexpr int kMaxJsonDepth = 64;

/// Longest excerpt of an offending value an error message quotes (characters).
inline constexpr std::size_t kMaxExcerpt = 80;

}  // namespace fprm::limits
