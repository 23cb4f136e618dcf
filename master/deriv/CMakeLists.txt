# Total derivatives (acs_deriv): the coupled mission's reverse accumulation (mst_deriv_mission*).
add_library(acs_deriv STATIC mst_deriv_mission.c)
target_include_directories(acs_deriv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_deriv PUBLIC acs_coupled m)
