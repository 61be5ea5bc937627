#pragma once
// Flags as values for the library facade: the range checks are the facade's (api/value_checks.hpp),
// here applied under the flags' names.

#include <cstdint>
#include <string>
#include <vector>

#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm::cli {

/// --grasp X1 X3 THETA (checked_grasp).
Grasp grasp_flag(const std::vector<double>& values);

/// --translation X Y Z and --rotation RX RY RZ as a pose (checked_pose).
Pose pose_flags(const std::vector<double>& translation, const std::vector<double>& rotation);

/// --seed: decimal digits only, 0 to 2^64 - 1 (a sign or anything larger is refused rather
/// than wrapped or saturated).
std::uint64_t seed_flag(const std::string& text);

/// The flag for a facade request's field: "max_time" -> "--max-time".
std::string flag_name(const std::string& field);

/// Runs `call`; an InputError about a request field (one without a source file) is thrown again
/// naming the flag the field came from, so that messages speak the command line's words.
template <class Call>
auto as_flags(Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const InputError& error) {
    if (!error.source().empty()) throw;
    throw InputError("", flag_name(error.field()), error.value(), error.reason());
  }
}

}  // namespace fprm::cli
