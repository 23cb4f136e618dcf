# The coupled master (acs_coupled): case files, the coupled system, the trimmed aeroelastic point, load
# cases, jig twist, SVG pictures; part 2 appends the mission sources to this plain list.
add_library(acs_coupled STATIC
  mst_json.c
  mst_case.c
  mst_system.c
  mst_point.c
  mst_svg.c
  mst_cmd_common.c
  mst_design.c
  mst_cmd_loads.c
  mst_cmd_jig.c
  # part 2: the coupled mission
  mst_mission.c
  mst_mission_program.c
  mst_mission_design.c
  mst_mission_coupled.c
  mst_mission_samples.c
  mst_mission_out.c
  mst_cli_mission.c
  mst_cmd_reserve.c
  mst_validate.c
  mst_cmd_validate.c
)
target_include_directories(acs_coupled PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# acs_deriv: the Newton point option (mst_point.c); acs_deriv uses this library too (a cycle of static
# libraries, which CMake links by repeating them)
target_link_libraries(acs_coupled PUBLIC acs_import acs_physics acs_mission acs_cjson acs_deriv m)
# Commands find the FMUs here unless --fmu-dir or $AEROCOSIM_FMU_DIR says otherwise.
set_property(SOURCE mst_cmd_common.c APPEND PROPERTY COMPILE_DEFINITIONS MST_DEFAULT_FMU_DIR="${AEROCOSIM_FMU_DIR}")
set_property(SOURCE mst_cli_mission.c APPEND PROPERTY COMPILE_DEFINITIONS MST_DEFAULT_FMU_DIR="${AEROCOSIM_FMU_DIR}")
