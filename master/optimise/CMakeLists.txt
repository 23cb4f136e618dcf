# The optimiser (acs_optimise): the Ipopt driver with checkpoint and resume, the study's problems on a case,
# and the `aerocosim optimise` command.
add_library(acs_optimise STATIC
  opt_ipopt.c
  opt_checkpoint.c
  opt_journal.c
  opt_study.c
  opt_aggregate.c
  opt_svg_map.c
  opt_cmd.c
)
target_include_directories(acs_optimise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_optimise PUBLIC acs_deriv acs_coupled acs_physics PkgConfig::IPOPT acs_cjson acs_hash m)
