# The OMPL bridge (bridges/ompl) and the commands that use it; built only with the bridge.
if(NOT TARGET fprm_ompl)
  return()
endif()
find_program(FPRM_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics REQUIRED)
# Debian's Python (the one ompl_benchmark_statistics runs with) before any other on PATH.
find_program(FPRM_PYTHON3 python3 HINTS /usr/bin REQUIRED)
fprm_add_test_suite(fprm_ompl_tests
  SOURCES
    bench_command_test.cpp
    ompl_planner_test.cpp
    plan_ompl_command_test.cpp
    plate_state_space_test.cpp
  LIBS fprm::ompl nlohmann_json::nlohmann_json)
target_compile_definitions(fprm_ompl_tests PRIVATE
  FPRM_EXECUTABLE="$<TARGET_FILE:fprm>"
  FPRM_OMPL_BENCHMARK_STATISTICS="${FPRM_OMPL_BENCHMARK_STATISTICS}"
  FPRM_PYTHON3="${FPRM_PYTHON3}")
add_dependencies(fprm_ompl_tests fprm)
