# Writing and reading fprm-roadmap files of 1e3 to 1e5 nodes: the numbers behind the choice of
# JSON text (docs/roadmap-format.md).
fprm_add_benchmark(fprm_roadmap_file_bench
  SOURCES
    roadmap_file_bench.cpp
  LIBS fprm::io)
