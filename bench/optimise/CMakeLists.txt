# Benchmark of `aerocosim optimise` (target `bench`): time per iteration and to convergence.
add_executable(bench_optimise bench_optimise.c)
target_link_libraries(bench_optimise acs_optimise m)
target_compile_definitions(bench_optimise PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_optimise)
