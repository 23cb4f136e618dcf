# The shared FMI 2.0 CS layer every unit links (fmi2* entry points, state machine, logging, FMU state, XML).
# FNV-1a on its own: the units' GUIDs and state checksums, and the optimiser's journal
add_library(acs_hash STATIC fmu_hash.c)
target_include_directories(acs_hash PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(acs_hash PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
add_library(acs_fmi_common STATIC
  fmu_fmi2.c fmu_state.c fmu_log.c fmu_categories.c fmu_uri.c fmu_vars.c fmu_units.c fmu_md_write.c)
target_include_directories(acs_fmi_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# hidden: inside an FMU only the fmi2* functions (FMI2_Export) are visible
set_target_properties(acs_fmi_common PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_link_libraries(acs_fmi_common PUBLIC acs_hash ${MATH_LIBRARY})
# the generator main linked into every mdgen_<Id> (cmake/AddFmu.cmake)
set(ACS_FMI_MDGEN_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/fmu_mdgen_main.c CACHE INTERNAL "mdgen main source")

# Static LAPACK and BLAS (OpenBLAS, single-threaded) for the units (cmake/Dependencies.cmake), with the
# XERBLA that returns silently instead of printing (or, in reference LAPACK, stopping the host); -u makes the
# linker take it before the library's own xerbla.o.
add_library(acs_lapack STATIC fmu_xerbla.c)
set_target_properties(acs_lapack PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(acs_lapack PUBLIC ${ACS_LAPACK_STATIC_LIBRARIES})
target_link_options(acs_lapack INTERFACE "LINKER:-u,xerbla_")
