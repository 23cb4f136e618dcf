# Shared physics linked statically by every unit and the master: ISA atmosphere, speeds, planform.
add_library(acs_physics STATIC planform.c)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/atm.c)
  target_sources(acs_physics PRIVATE atm.c)
endif()
target_include_directories(acs_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_physics PUBLIC m)
