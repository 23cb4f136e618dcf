# Structure tests: closed forms, mass, inertia relief, sensitivities, a320 initial design, Structure.fmu.
foreach(t cantilever mass_loads sensitivity)
  add_executable(test_structure_${t} test_${t}.c)
  target_link_libraries(test_structure_${t} acs_structure)
  acs_add_test(NAME structure.${t} COMMAND test_structure_${t})
endforeach()
