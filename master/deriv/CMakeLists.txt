# Total derivatives (acs_deriv): the station interface Jacobian of a converged point, the point adjoint,
# the load cases' criteria Jacobians (both trim formulations), OWE, the sampled objectives; the coupled
# mission's reverse accumulation (mst_deriv_mission*).
add_library(acs_deriv STATIC
  mst_deriv_jac.c
  mst_deriv_point.c
  mst_deriv_loads.c
  mst_deriv_samples.c
  mst_deriv_newton.c
  mst_deriv_mission.c
  mst_deriv_mission_coupled.c
)
target_include_directories(acs_deriv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_deriv PUBLIC acs_coupled acs_cjson ${LAPACK_LIBRARIES} m)
