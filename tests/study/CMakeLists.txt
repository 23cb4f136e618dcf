# Tests of the study ("study.*"): payload-range and the study command on a reduced case.
set(STUDY_CASE ${PROJECT_SOURCE_DIR}/cases/a320)
set(STUDY_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${STUDY_WORK})

add_executable(test_study_payload test_payload.c)
target_link_libraries(test_study_payload PRIVATE acs_study)
acs_add_test(NAME study.payload COMMAND test_study_payload ${STUDY_CASE} ${AEROCOSIM_FMU_DIR} ${STUDY_WORK}/payload
             LABELS slow)

# The scheduler of the study's tasks (mst_study_run.h) on fake tasks (the test program re-executes itself):
# dependencies instead of phase barriers, the order, a failed dependency, resume, the MPI level scheme with
# two processes. Seconds; no FMUs.
add_executable(test_study_run test_study_run.c)
target_link_libraries(test_study_run PRIVATE acs_study)
acs_add_test(NAME study.run COMMAND test_study_run ${STUDY_WORK}/run)

# study-design on a design whose fixed-profile mission cannot be flown: a result row, not a failure.
add_executable(test_study_design test_study_design.c)
target_link_libraries(test_study_design PRIVATE acs_study m)
acs_add_test(NAME study.design.unflyable VALGRIND COMMAND test_study_design ${STUDY_CASE} ${AEROCOSIM_FMU_DIR}
             ${PROJECT_SOURCE_DIR}/modelDescriptions/Structure.xml ${STUDY_WORK}/design)

# The reduced study end to end (one objective, two Ipopt iterations on LC01, Euler at 8 steps): a plain run,
# --resume, two MPI ranks, kill -9 and resume. It runs `aerocosim` itself (the study starts its tasks as
# processes of that binary). Minutes on the shared 2-core machine: the optimiser's iterations dominate.
add_executable(test_study_reduced test_study.c)
target_link_libraries(test_study_reduced PRIVATE m)
add_dependencies(test_study_reduced aerocosim)
if(AEROCOSIM_STUDY_MPI)
  acs_add_test(NAME study.reduced COMMAND test_study_reduced $<TARGET_FILE:aerocosim> ${STUDY_CASE}
               ${AEROCOSIM_FMU_DIR} ${STUDY_WORK}/reduced LABELS slow)
  set_tests_properties(study.reduced PROPERTIES TIMEOUT 3000)
endif()
