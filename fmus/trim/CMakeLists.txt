# Trim unit: physics core (no FMI) as a static library, and Trim.fmu when the packaging function exists.
add_library(acs_trim_core STATIC trim_core.c)
target_include_directories(acs_trim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_trim_core PUBLIC acs_physics m)

if(COMMAND aerocosim_add_fmu AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/trim_fmu.c)
  aerocosim_add_fmu(NAME Trim SOURCES trim_fmu.c LIBRARIES acs_trim_core)
endif()
