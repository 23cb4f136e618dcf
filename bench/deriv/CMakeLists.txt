# Benchmarks of the total derivatives and the Newton point (target `bench`).
add_executable(bench_deriv bench_deriv.c)
target_link_libraries(bench_deriv acs_deriv m)
target_compile_definitions(bench_deriv PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_deriv)
