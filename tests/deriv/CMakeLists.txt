# Tests of the total derivatives ("deriv.*"): the mission's reverse accumulation.
if(TARGET fmu_Mission)
  add_executable(test_deriv_mission_analytic test_mission_analytic.c)
  target_link_libraries(test_deriv_mission_analytic PRIVATE acs_deriv acs_physics)
  add_dependencies(test_deriv_mission_analytic fmu_Mission)
  acs_add_test(NAME deriv.mission.analytic COMMAND test_deriv_mission_analytic ${AEROCOSIM_FMU_DIR}/Mission.fmu)
  acs_add_test(NAME deriv.mission.analytic_quick COMMAND test_deriv_mission_analytic
               ${AEROCOSIM_FMU_DIR}/Mission.fmu quick VALGRIND)
endif()
