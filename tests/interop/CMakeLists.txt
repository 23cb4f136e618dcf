# Interoperability (issue 13): every unit's DefaultExperiment in a plain host and in a host that has loaded its
# own shared SUNDIALS (CVODE), LAPACK and KLU; the two must write identical numbers.
if(TARGET fmu_Mission AND TARGET fmu_Aerodynamics AND TARGET fmu_Structure AND TARGET fmu_Trim)
  set(units ${AEROCOSIM_FMU_DIR}/Trim.fmu ${AEROCOSIM_FMU_DIR}/Aerodynamics.fmu ${AEROCOSIM_FMU_DIR}/Structure.fmu
            ${AEROCOSIM_FMU_DIR}/Mission.fmu)
  add_executable(test_host_plain test_host.c)
  target_link_libraries(test_host_plain PRIVATE acs_import m)
  # Debian's shared libraries, on purpose (not the static archives the units link): the host's copies
  add_executable(test_host_libs test_host.c)
  target_compile_definitions(test_host_libs PRIVATE ACS_HOST_LIBS)
  target_include_directories(test_host_libs PRIVATE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(test_host_libs PRIVATE acs_import SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                        ${LAPACK_LIBRARIES} ${KLU_LIBRARY} ${CMAKE_DL_LIBS} m)
  foreach(exe test_host_plain test_host_libs)
    add_dependencies(${exe} fmu_Trim fmu_Aerodynamics fmu_Structure fmu_Mission)
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  # valgrind on the host with the libraries only (the standalone run is what check.<Id> does; each costs ~40 s)
  acs_add_test(NAME interop.host.standalone COMMAND test_host_plain ${out}/host_plain.txt ${units})
  acs_add_test(NAME interop.host.libs COMMAND test_host_libs ${out}/host_libs.txt ${units} VALGRIND)
  add_test(NAME interop.host.same COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/host_plain.txt ${out}/host_libs.txt)
  set_tests_properties(interop.host.standalone PROPERTIES FIXTURES_SETUP acs_host_plain)
  set_tests_properties(interop.host.libs PROPERTIES FIXTURES_SETUP acs_host_libs)
  set_tests_properties(interop.host.same PROPERTIES FIXTURES_REQUIRED "acs_host_plain;acs_host_libs")
  # the valgrind twins write the same files: never at the same time as the others or the comparison
  foreach(t interop.host.standalone interop.host.libs valgrind.interop.host.standalone valgrind.interop.host.libs
            interop.host.same)
    if(TEST ${t})
      set_tests_properties(${t} PROPERTIES RESOURCE_LOCK acs_host_out)
    endif()
  endforeach()
endif()

# The classic flat-wing case (lift slope, span efficiency, zero-lift angle) through Aerodynamics.fmu alone.
if(TARGET fmu_Aerodynamics)
  add_executable(test_aero_standalone test_aero_standalone.c)
  target_link_libraries(test_aero_standalone PRIVATE acs_import acs_physics m)
  add_dependencies(test_aero_standalone fmu_Aerodynamics)
  acs_add_test(NAME interop.aero.flat_wing COMMAND test_aero_standalone ${AEROCOSIM_FMU_DIR}/Aerodynamics.fmu VALGRIND)
endif()

# `aerocosim check` runs the whole DefaultExperiment: AcsLate fails at t = 0.5 s, its sixth of ten steps (the
# old checker's three steps passed it). The exit status is 1 there; the output names the step.
if(TARGET fmu_AcsLate AND TARGET aerocosim)
  add_test(NAME interop.check.late COMMAND $<TARGET_FILE:aerocosim> check ${AEROCOSIM_FMU_DIR}/AcsLate.fmu)
  set_tests_properties(interop.check.late PROPERTIES
                       PASS_REGULAR_EXPRESSION "AcsLate.fmu: fmi2DoStep: returned status 3 at t=0.5, h=0.1")
endif()
