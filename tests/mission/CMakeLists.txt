# Mission tests: core (engine, closed-form segments, events, reference mission, errors) and Mission.fmu.
foreach(t engine cruise climb jac events reference errors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c)
    add_executable(test_mission_${t} test_${t}.c)
    target_link_libraries(test_mission_${t} PRIVATE acs_mission)
    acs_add_test(NAME mission.${t} COMMAND test_mission_${t})
  endif()
endforeach()
