# Structure tests: closed forms, mass, inertia relief, sensitivities, a320 initial design, Structure.fmu.
foreach(t section cantilever mass_loads sensitivity a320)
  add_executable(test_structure_${t} test_${t}.c)
  target_link_libraries(test_structure_${t} acs_structure)
  acs_add_test(NAME structure.${t} COMMAND test_structure_${t})
endforeach()

if(TARGET fmu_Structure AND TARGET acs_import)
  add_executable(test_structure_fmu test_fmu.c)
  target_link_libraries(test_structure_fmu acs_import acs_structure)
  add_dependencies(test_structure_fmu fmu_Structure)
  acs_add_test(NAME structure.fmu COMMAND $<TARGET_FILE:test_structure_fmu> ${AEROCOSIM_FMU_DIR}/Structure.fmu VALGRIND)
endif()
