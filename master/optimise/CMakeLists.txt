# The optimiser (acs_optimise): the Ipopt driver with checkpoint and resume, and `aerocosim optimise`.
add_library(acs_optimise STATIC
  opt_ipopt.c
  opt_checkpoint.c
)
target_include_directories(acs_optimise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_optimise PUBLIC acs_coupled PkgConfig::IPOPT acs_cjson m)
