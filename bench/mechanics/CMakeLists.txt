fprm_add_benchmark(fprm_mechanics_bench
  SOURCES equilibrium_bench.cpp
  LIBS fprm::mechanics)
# The Bézier model's accuracy table against the exact elastica (plain CSV rows, not timed).
fprm_add_benchmark(fprm_bezier_accuracy SOURCES bezier_accuracy.cpp LIBS fprm::validation)
# The wrench sampler's equilibria per second beside grasp-then-solve (CSV rows, CPU time).
fprm_add_benchmark(fprm_wrench_sampler_bench
  SOURCES wrench_sampler_bench.cpp
  LIBS fprm::planning fprm::io)
# Both mechanical models on the grasps of planned paths: equilibria per second, cold and warm, and
# how far their shapes are apart (CSV rows, CPU time).
fprm_add_benchmark(fprm_model_path_bench
  SOURCES model_path_bench.cpp
  LIBS fprm::planning fprm::io)
