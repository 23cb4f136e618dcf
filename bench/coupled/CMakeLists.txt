# Benchmarks of the coupled master (target `bench`); part 2 appends its mission benchmark lines.
add_executable(bench_coupled_point bench_point.c)
target_link_libraries(bench_coupled_point acs_coupled m)
target_compile_definitions(bench_coupled_point PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_coupled_point)
# part 2: the fully coupled mission (Euler and Heun at several step counts)
add_executable(bench_coupled_mission bench_mission.c)
target_link_libraries(bench_coupled_mission acs_coupled m)
target_compile_definitions(bench_coupled_mission PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_coupled_mission)
# the coupled mission's gradient against one analysis (mst_deriv_mission_coupled.h)
add_executable(bench_mission_deriv bench_mission_deriv.c)
target_link_libraries(bench_mission_deriv acs_deriv m)
target_compile_definitions(bench_mission_deriv PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_mission_deriv)
# the discrete mission's smoothness along one mission design variable (value, derivative, jumps)
add_executable(bench_mission_scan bench_mission_scan.c)
target_link_libraries(bench_mission_scan acs_deriv m)
target_compile_definitions(bench_mission_scan PRIVATE BENCH_CASE="${PROJECT_SOURCE_DIR}/cases/a320"
                           BENCH_FMU_DIR="${AEROCOSIM_FMU_DIR}")
add_dependencies(bench bench_mission_scan)
