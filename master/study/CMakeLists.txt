# The study (acs_study): payload-range envelopes, the study of every objective (optimisations run as
# processes, re-flown designs, tables, figures, report.html).
add_library(acs_study STATIC
  mst_study_opts.c
  mst_design_file.c
  mst_payload.c
  mst_study_out.c
  mst_cmd_payload.c
)
target_include_directories(acs_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_study PUBLIC acs_coupled acs_cjson m)
set_property(SOURCE mst_study_opts.c APPEND PROPERTY COMPILE_DEFINITIONS MST_DEFAULT_FMU_DIR="${AEROCOSIM_FMU_DIR}")
