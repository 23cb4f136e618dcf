# Aerodynamics benchmark: factorisation, new flight state, all directional derivatives (prints times).
add_executable(bench_aero bench_aero.c)
target_link_libraries(bench_aero acs_aero)
add_dependencies(bench bench_aero)
