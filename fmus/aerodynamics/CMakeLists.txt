# Aerodynamics unit: vortex-lattice core (no FMI header) and the Aerodynamics.fmu adapter.
add_library(acs_aero STATIC vlm_geom.c vlm_solve.c vlm_transfer.c vlm_drag.c vlm_body.c vlm_model.c)
target_include_directories(acs_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# static LAPACK and BLAS (acs_lapack, fmus/common), so inside Aerodynamics.fmu no host copy can be interposed
target_link_libraries(acs_aero PUBLIC acs_physics acs_lapack m)
# The influence kernels (vlm_solve.c) are written for the vectoriser: sqrt without errno (the lattice never
# reads errno), and GCC's -O2 "very cheap" cost model, which declines the matrix-vector loops, replaced by
# its dynamic model (Clang vectorises them at -O2).
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(vlm_solve.c PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fvect-cost-model=dynamic")
elseif(CMAKE_C_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(vlm_solve.c PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()

if(COMMAND aerocosim_add_fmu AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/aero_fmu.c)
  aerocosim_add_fmu(NAME Aerodynamics SOURCES aero_fmu.c LIBRARIES acs_aero)
endif()
