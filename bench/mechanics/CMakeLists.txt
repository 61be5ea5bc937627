fprm_add_benchmark(fprm_mechanics_bench
  SOURCES equilibrium_bench.cpp
  LIBS fprm::mechanics)
