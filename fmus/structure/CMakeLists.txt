# Structure unit: wing-box beam FEM core (fem_*, no FMI) and the Structure.fmu adapter.
add_library(acs_structure STATIC fem_section.c fem_beam.c fem_wing.c fem_a320.c)
target_include_directories(acs_structure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# KLU only (not the whole acs_suitesparse, which also brings CHOLMOD and, through it, OpenMP, BLAS, LAPACK
# and gfortran into the FMU; see fem_wing.c).
# Static archives, so inside Structure.fmu no host copy of KLU can be interposed (cmake/Dependencies.cmake).
target_link_libraries(acs_structure PUBLIC acs_physics acs_klu_static m)

if(COMMAND aerocosim_add_fmu AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/structure_fmu.c)
  aerocosim_add_fmu(NAME Structure SOURCES structure_fmu.c LIBRARIES acs_structure)
endif()
