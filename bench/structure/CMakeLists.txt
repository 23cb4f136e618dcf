# Structure benchmark: factorisation, solve and sensitivity times (target `bench`).
add_executable(bench_structure bench_structure.c)
target_link_libraries(bench_structure acs_structure)
add_dependencies(bench bench_structure)
