# SSP export and import (ssp.*): schema validity, exact round trip, refused archives, identical loads.
set(SSP_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(SSP_XSD ${PROJECT_SOURCE_DIR}/third_party/ssp-schema)
set(SSP_CASE ${PROJECT_SOURCE_DIR}/cases/a320)
file(MAKE_DIRECTORY ${SSP_WORK})
add_executable(test_ssp test_ssp.c)
target_link_libraries(test_ssp acs_coupled LibXml2::LibXml2)
acs_add_test(NAME ssp.export COMMAND test_ssp ${SSP_CASE} ${AEROCOSIM_FMU_DIR} ${SSP_XSD} ${SSP_WORK}/export quick)
acs_add_test(NAME ssp.loads COMMAND test_ssp ${SSP_CASE} ${AEROCOSIM_FMU_DIR} ${SSP_XSD} ${SSP_WORK}/loads full)
acs_add_valgrind_test(NAME ssp.export SUPPRESSIONS ${PROJECT_SOURCE_DIR}/tests/coupled/valgrind.supp
                      COMMAND test_ssp ${SSP_CASE} ${AEROCOSIM_FMU_DIR} ${SSP_XSD} ${SSP_WORK}/vg_export quick)
