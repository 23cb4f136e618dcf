# The coupled master (acs_coupled): case files, the coupled system, the trimmed aeroelastic point, load
# cases, jig twist, SVG pictures; part 2 appends the mission sources to this plain list.
add_library(acs_coupled STATIC
  mst_case.c
  mst_system.c
  mst_point.c
  mst_mission.c
)
target_include_directories(acs_coupled PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_coupled PUBLIC acs_import acs_physics acs_cjson m)
