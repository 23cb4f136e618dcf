# Mission benchmarks: standalone reference mission and per-step cost with and without step sensitivities.
add_executable(bench_mission bench_mission.c)
target_link_libraries(bench_mission PRIVATE acs_mission)
add_dependencies(bench bench_mission)
