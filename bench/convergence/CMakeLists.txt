# Convergence study of the Bézier model against the exact elastica and the high-resolution
# reference (docs/mechanics.md): the table program (plain CSV rows, not timed) and the reference
# solve's cost.
fprm_add_benchmark(fprm_convergence_table SOURCES convergence_table.cpp LIBS fprm::validation)
fprm_add_benchmark(fprm_reference_bench SOURCES reference_solve_bench.cpp LIBS fprm::validation)
