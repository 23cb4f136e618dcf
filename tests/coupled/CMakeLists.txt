# Tests of the coupled master ("coupled.*"): case validation, the trimmed aeroelastic point, load cases,
# jig twist. Part 2 appends its test_mission* lines at the end.
set(COUPLED_CASE ${PROJECT_SOURCE_DIR}/cases/a320)
set(COUPLED_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${COUPLED_WORK})

add_executable(test_coupled_point test_point.c)
target_link_libraries(test_coupled_point acs_coupled m)
acs_add_test(NAME coupled.point COMMAND test_coupled_point ${COUPLED_CASE} ${AEROCOSIM_FMU_DIR} VALGRIND)

add_executable(test_coupled_case test_case.c)
target_link_libraries(test_coupled_case acs_coupled)
acs_add_test(NAME coupled.case COMMAND test_coupled_case ${COUPLED_CASE} ${AEROCOSIM_FMU_DIR} ${COUPLED_WORK}/case VALGRIND)
file(MAKE_DIRECTORY ${COUPLED_WORK}/case)
