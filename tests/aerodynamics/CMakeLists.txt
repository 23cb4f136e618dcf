# Aerodynamics tests: the vortex-lattice core against closed-form and published results, and the FMU.
foreach(t flat_plate elliptic compressibility symmetry transfer body a320 tangent assembly drag)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c)
    add_executable(test_aero_${t} test_${t}.c)
    target_link_libraries(test_aero_${t} acs_aero)
    acs_add_test(NAME aero.${t} COMMAND test_aero_${t})
  endif()
endforeach()
# instances in concurrent threads (the unit's BLAS is single-threaded OpenBLAS behind a lock)
find_package(Threads REQUIRED)
add_executable(test_aero_threads test_threads.c)
target_link_libraries(test_aero_threads acs_aero Threads::Threads)
acs_add_test(NAME aero.threads COMMAND test_aero_threads)

if(TARGET fmu_Aerodynamics AND TARGET acs_import)
  add_executable(test_aero_fmu test_aero_fmu.c)
  target_link_libraries(test_aero_fmu acs_import acs_aero)
  add_dependencies(test_aero_fmu fmu_Aerodynamics)
  acs_add_test(NAME aero.fmu COMMAND $<TARGET_FILE:test_aero_fmu> ${AEROCOSIM_FMU_DIR}/Aerodynamics.fmu)
  acs_add_test(NAME aero.fmu.memory COMMAND $<TARGET_FILE:test_aero_fmu> ${AEROCOSIM_FMU_DIR}/Aerodynamics.fmu memory
               VALGRIND)
  if(TARGET aerocosim)
    # the FMU runs in the master's stand-alone simulator (as in any FMI tool) and writes its CSV
    acs_add_test(NAME aero.simulate COMMAND $<TARGET_FILE:aerocosim> simulate ${AEROCOSIM_FMU_DIR}/Aerodynamics.fmu
                 --start alpha=0.03 --output ${CMAKE_CURRENT_BINARY_DIR}/aero_simulate.csv)
  endif()
endif()
