# f-PRM on the analytic slot world (toy equilibria, box obstacles): the planner's own cost, apart
# from the mechanics and collision backends; flexible and rigid baseline side by side.
fprm_add_benchmark(fprm_planning_bench
  SOURCES
    planner_bench.cpp
  LIBS fprm::planning TBB::tbb)
target_include_directories(fprm_planning_bench PRIVATE ${PROJECT_SOURCE_DIR})
