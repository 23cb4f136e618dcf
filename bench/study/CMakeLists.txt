# Benchmark of the whole study (target `bench`): wall time of `aerocosim study`, per task.
add_executable(bench_study bench_study.c)
target_compile_definitions(bench_study PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}" BENCH_AEROCOSIM="$<TARGET_FILE:aerocosim>")
add_dependencies(bench_study aerocosim)
add_dependencies(bench bench_study)
