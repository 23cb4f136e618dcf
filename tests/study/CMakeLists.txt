# Tests of the study ("study.*"): payload-range and the study command on a reduced case.
set(STUDY_CASE ${PROJECT_SOURCE_DIR}/cases/a320)
set(STUDY_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${STUDY_WORK})

add_executable(test_study_payload test_payload.c)
target_link_libraries(test_study_payload PRIVATE acs_study)
acs_add_test(NAME study.payload COMMAND test_study_payload ${STUDY_CASE} ${AEROCOSIM_FMU_DIR} ${STUDY_WORK}/payload)
