# Mission unit: physics core (engine, segments, CVODES flight) as a static library, and Mission.fmu.
add_library(acs_mission STATIC msn_engine.c msn_segment.c msn_jac.c msn_flight.c)
target_include_directories(acs_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# SUNDIALS as static archives, so inside Mission.fmu no host copy can be interposed (cmake/Dependencies.cmake)
target_link_libraries(acs_mission PUBLIC acs_physics acs_sundials_static m)

if(COMMAND aerocosim_add_fmu AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mission_fmu.c)
  aerocosim_add_fmu(NAME Mission SOURCES mission_fmu.c LIBRARIES acs_mission)
endif()
