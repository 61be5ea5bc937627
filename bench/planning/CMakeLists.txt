# f-PRM on the analytic slot world (toy equilibria, box obstacles): the planner's own cost, apart
# from the mechanics and collision backends; flexible and rigid baseline side by side.
fprm_add_benchmark(fprm_planning_bench
  SOURCES
    planner_bench.cpp
  LIBS fprm::planning TBB::tbb)

# f-PRM on the bundled scenes pipes, box, slot with the real backends (the issue's table).
fprm_add_benchmark(fprm_planning_scene_bench
  SOURCES
    scene_bench.cpp
  LIBS fprm::planning fprm::io)

# The roadmap's nearest-neighbour index at the planner's roadmap sizes and neighbour counts.
fprm_add_benchmark(fprm_nearest_neighbors_bench
  SOURCES
    nearest_neighbors_bench.cpp
  LIBS fprm::planning)
