# Tests of the total derivatives ("deriv.*"): every derivative against central differences of the whole
# converged analysis.
set(DERIV_CASE ${PROJECT_SOURCE_DIR}/cases/a320)

add_executable(test_deriv_point test_deriv_point.c)
target_link_libraries(test_deriv_point acs_deriv m)
acs_add_test(NAME deriv.point COMMAND test_deriv_point ${DERIV_CASE} ${AEROCOSIM_FMU_DIR})
# valgrind twin of the short variant (one cruise point, design direction), with tests/coupled/valgrind.supp
# (the ld.so false positive on Structure's bundled libraries, explained there)
acs_add_test(NAME deriv.point_quick COMMAND test_deriv_point ${DERIV_CASE} ${AEROCOSIM_FMU_DIR} quick)
acs_add_valgrind_test(NAME deriv.point_quick SUPPRESSIONS ${PROJECT_SOURCE_DIR}/tests/coupled/valgrind.supp
                      COMMAND test_deriv_point ${DERIV_CASE} ${AEROCOSIM_FMU_DIR} quick)

add_executable(test_deriv_loads test_deriv_loads.c)
target_link_libraries(test_deriv_loads acs_deriv m)
acs_add_test(NAME deriv.loads COMMAND test_deriv_loads ${DERIV_CASE} ${AEROCOSIM_FMU_DIR})

add_executable(test_deriv_samples test_deriv_samples.c)
target_link_libraries(test_deriv_samples acs_deriv m)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)
acs_add_test(NAME deriv.samples COMMAND test_deriv_samples ${DERIV_CASE} ${AEROCOSIM_FMU_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/work/samples)

add_executable(test_deriv_newton test_deriv_newton.c)
target_link_libraries(test_deriv_newton acs_deriv m)
acs_add_test(NAME deriv.newton COMMAND test_deriv_newton ${DERIV_CASE} ${AEROCOSIM_FMU_DIR})

# the mission's reverse accumulation with an analytic drag (Mission.fmu alone)
if(TARGET fmu_Mission)
  add_executable(test_deriv_mission_analytic test_mission_analytic.c)
  target_link_libraries(test_deriv_mission_analytic PRIVATE acs_deriv acs_physics)
  add_dependencies(test_deriv_mission_analytic fmu_Mission)
  acs_add_test(NAME deriv.mission.analytic COMMAND test_deriv_mission_analytic ${AEROCOSIM_FMU_DIR}/Mission.fmu
               LABELS slow)
  acs_add_test(NAME deriv.mission.analytic_quick COMMAND test_deriv_mission_analytic
               ${AEROCOSIM_FMU_DIR}/Mission.fmu quick VALGRIND)
endif()

# the fully coupled mission's derivatives on a short program (the point adjoint at every point)
add_executable(test_deriv_mission_coupled test_mission_coupled.c)
target_link_libraries(test_deriv_mission_coupled PRIVATE acs_deriv m)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)
# (quick: Euler, one direction; the full run with Simpson takes minutes, by hand)
acs_add_test(NAME deriv.mission.coupled COMMAND test_deriv_mission_coupled ${DERIV_CASE} ${AEROCOSIM_FMU_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/work quick LABELS slow)
