#pragma once
// Tests under sanitizers (docs/testing.md, "Sanitizers"). An instrumented build runs the same
// computation several times slower, so a plan that the normal build finishes well within a
// scene's budget may stop at it. Tests that plan against the clock multiply their budgets by
// FPRM_TEST_TIME_SCALE (1 in a normal build). The planner stops at its first path and counts
// nodes, not seconds, so a larger budget changes no result: only a run that would otherwise have
// been cut short. Brute-force cross-checks, quadratic in triangles, run fewer random cases when
// FPRM_TEST_SANITIZED is 1.

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fprm::test {

/// `normal` random cases in a normal build, `sanitized` under sanitizers, for cross-checks against
/// brute force that run some 250 times slower there (the first cases are the same in both).
inline int case_count(int normal, int sanitized) {
  return FPRM_TEST_SANITIZED ? sanitized : normal;
}

/// `seconds` of planning budget in this build.
inline double time_budget(double seconds) { return seconds * FPRM_TEST_TIME_SCALE; }

/// " --max-time S" with the scene file's own planner.max_time (60 s when it has none) scaled by
/// FPRM_TEST_TIME_SCALE; empty in a normal build, where the scene's budget applies unchanged.
inline std::string scaled_max_time_flag(const std::string& scene_file) {
  if (FPRM_TEST_TIME_SCALE == 1) return "";
  std::ifstream in(scene_file);
  const nlohmann::json scene = nlohmann::json::parse(in);
  const double seconds = scene.value("planner", nlohmann::json::object()).value("max_time", 60.0);
  std::ostringstream flag;
  flag << " --max-time " << time_budget(seconds);
  return flag.str();
}

}  // namespace fprm::test
