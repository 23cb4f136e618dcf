# Tests of the optimiser ("optimise.*"): the Ipopt driver on problems with known optima, checkpoint, resume.
set(OPT_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${OPT_WORK})

add_executable(test_opt_driver test_opt_driver.c)
target_link_libraries(test_opt_driver acs_optimise m)
foreach(t hs71 quadratic evalerror stopped kill sigint badcheckpoint)
  acs_add_test(NAME optimise.driver.${t} COMMAND test_opt_driver ${OPT_WORK} ${t})
endforeach()

# `aerocosim optimise` on the a320 case, reduced (one load case, a few iterations; the full run is bench_optimise).
if(TARGET fmu_Structure AND TARGET fmu_Aerodynamics AND TARGET fmu_Trim)
  add_executable(test_opt_cmd test_opt_cmd.c)
  target_link_libraries(test_opt_cmd acs_optimise acs_coupled acs_cjson m)
  # label "slow": the runs of a minute or more (CI's Release stage leaves them to the other two builds)
  foreach(t design owe converge drag2 fuel range resume sigint)
    set(label "")
    if(t MATCHES "^(converge|drag2|fuel|range)$")
      set(label slow)
    endif()
    acs_add_test(NAME optimise.cmd.${t} COMMAND test_opt_cmd ${PROJECT_SOURCE_DIR}/cases/a320 ${AEROCOSIM_FMU_DIR}
                 ${OPT_WORK}/cmd_${t} ${t} LABELS ${label})
  endforeach()
endif()

# Valgrind twin of the command test that opens the FMUs and applies a design (the optimisation runs take
# minutes of CPU and are left out under valgrind); the coupled tests' suppression file (one ld.so report).
if(TARGET test_opt_cmd)
  acs_add_valgrind_test(NAME optimise.cmd.design SUPPRESSIONS ${PROJECT_SOURCE_DIR}/tests/coupled/valgrind.supp
                        COMMAND test_opt_cmd ${PROJECT_SOURCE_DIR}/cases/a320 ${AEROCOSIM_FMU_DIR}
                                ${OPT_WORK}/vg_cmd_design design)
endif()

# The profile optimisations (fuel+profile, profile), reduced: the mission rows' Jacobian against central
# differences, a few iterations of each, the optimised profile re-flown by `aerocosim mission --design`.
if(TARGET test_opt_cmd)
  add_executable(test_opt_profile test_opt_profile.c)
  target_link_libraries(test_opt_profile acs_optimise acs_coupled acs_cjson m)
  # the design file's mission section (no FMU) with its valgrind twin; the optimisation runs take a minute
  # of CPU each and are left out under valgrind, as optimise.cmd.*
  acs_add_test(NAME optimise.profile.designfile VALGRIND COMMAND test_opt_profile ${PROJECT_SOURCE_DIR}/cases/a320
               ${AEROCOSIM_FMU_DIR} ${OPT_WORK}/profile_designfile designfile)
  foreach(t jacobian profile fuelprofile)
    acs_add_test(NAME optimise.profile.${t} COMMAND test_opt_profile ${PROJECT_SOURCE_DIR}/cases/a320
                 ${AEROCOSIM_FMU_DIR} ${OPT_WORK}/profile_${t} ${t} LABELS slow)
  endforeach()
endif()

# The KS aggregates and the rotation validity row: closed forms and central differences (no FMU).
add_executable(test_opt_aggregate test_opt_aggregate.c)
target_link_libraries(test_opt_aggregate acs_optimise m)
acs_add_test(NAME optimise.aggregate COMMAND test_opt_aggregate)

# The assembled problem's rows (KS over load cases, rotation validity, trim residuals) and its declared
# sparsity against central differences of its own values (two load cases, both trim formulations).
if(TARGET fmu_Structure AND TARGET fmu_Aerodynamics AND TARGET fmu_Trim)
  add_executable(test_opt_rows test_opt_rows.c)
  target_include_directories(test_opt_rows PRIVATE ${PROJECT_SOURCE_DIR}/tests/deriv)
  target_link_libraries(test_opt_rows acs_optimise m)
  acs_add_test(NAME optimise.rows COMMAND test_opt_rows ${PROJECT_SOURCE_DIR}/cases/a320 ${AEROCOSIM_FMU_DIR})
endif()
