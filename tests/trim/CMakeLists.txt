# Trim unit tests: the core directly, and Trim.fmu through the importer when both exist.
add_executable(test_trim_core test_trim_core.c)
target_link_libraries(test_trim_core acs_trim_core)
acs_add_test(NAME trim.core COMMAND test_trim_core)

if(TARGET fmu_Trim AND TARGET acs_import)
  add_executable(test_trim_fmu test_trim_fmu.c)
  target_link_libraries(test_trim_fmu acs_import acs_trim_core)
  add_dependencies(test_trim_fmu fmu_Trim)
  foreach(mode structure importer raw)
    acs_add_test(NAME trim.fmu.${mode} COMMAND $<TARGET_FILE:test_trim_fmu> ${AEROCOSIM_FMU_DIR}/Trim.fmu ${mode} VALGRIND)
  endforeach()
endif()
