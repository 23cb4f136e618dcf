# The master: FMU importer (acs_import) and the `aerocosim` command line (simulate, check).
# the FMI 2.0 XSD built into the binary (aerocosim check validates against it on any machine)
include(EmbedFiles)
file(GLOB ACS_FMI2_XSD_FILES ${AEROCOSIM_SCHEMA_DIR}/*.xsd)
acs_embed_files(${CMAKE_CURRENT_BINARY_DIR}/mst_fmi2_xsd.c mst_fmi2_xsd ${ACS_FMI2_XSD_FILES})
add_library(acs_import STATIC mst_md.c mst_unzip.c mst_fmu.c mst_check.c mst_cleanup.c mst_result_dir.c mst_xsd.c
            ${CMAKE_CURRENT_BINARY_DIR}/mst_fmi2_xsd.c)
target_include_directories(acs_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fmus/common)
target_link_libraries(acs_import PUBLIC LibXml2::LibXml2 PkgConfig::MINIZIP ${CMAKE_DL_LIBS} m)

add_executable(aerocosim main.c mst_cli_simulate.c mst_cli_check.c)
target_link_libraries(aerocosim PRIVATE acs_import)

# The coupled master (case files, trimmed aeroelastic points, load cases, jig, mission).
add_subdirectory(coupled)
add_subdirectory(ssp)
target_link_libraries(aerocosim PRIVATE acs_coupled)

# Total derivatives of the coupled analysis (interface Jacobian, point adjoint, load cases, samples, mission).
add_subdirectory(deriv)
target_link_libraries(aerocosim PRIVATE acs_deriv)
# `aerocosim mission --convergence` (acs_coupled) tabulates the mission's derivatives (acs_deriv, which
# builds on acs_coupled): a cycle of two static libraries, which CMake repeats on the link line.
target_link_libraries(acs_coupled PUBLIC acs_deriv)

# The optimiser (Ipopt driver, `aerocosim optimise`), on top of the derivatives.
add_subdirectory(optimise)
target_link_libraries(aerocosim PRIVATE acs_optimise)

# The study (payload-range, study).
add_subdirectory(study)
target_link_libraries(aerocosim PRIVATE acs_study)
