# Trim benchmarks (target `bench`): cost of a core evaluation with and without the Jacobian.
add_executable(bench_trim bench_trim.c)
target_link_libraries(bench_trim acs_trim_core)
add_dependencies(bench bench_trim)
