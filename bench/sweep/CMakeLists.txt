# fprm sweep's cost: time and triangle count of the certified swept volume of a planned path
# (the small open scene of tests/apps/plan_command_test.cpp, planned once by the fprm binary).
fprm_add_benchmark(fprm_sweep_bench
  SOURCES
    sweep_bench.cpp
  LIBS fprm::io nlohmann_json::nlohmann_json)
target_compile_definitions(fprm_sweep_bench PRIVATE FPRM_EXECUTABLE="$<TARGET_FILE:fprm>")
add_dependencies(fprm_sweep_bench fprm)
