# AcsDecay: the small dynamic test unit of the shared FMI layer, packaged as ${AEROCOSIM_FMU_DIR}/AcsDecay.fmu.
add_library(acs_decay_core STATIC acs_decay.c)
target_include_directories(acs_decay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_decay_core PUBLIC ${MATH_LIBRARY})
if(COMMAND aerocosim_add_fmu)
  aerocosim_add_fmu(NAME AcsDecay SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/acs_decay_fmu.c LIBRARIES acs_decay_core
                    XML ${CMAKE_CURRENT_BINARY_DIR}/AcsDecay.xml)
endif()

# AcsDeps: needs LAPACK (and so libblas, libgfortran, libquadmath) to test that packaging bundles them.
if(COMMAND aerocosim_add_fmu)
  aerocosim_add_fmu(NAME AcsDeps SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/acs_deps_fmu.c LIBRARIES ${LAPACK_LIBRARIES}
                    XML ${CMAKE_CURRENT_BINARY_DIR}/AcsDeps.xml BUNDLED_LIBS)
endif()

# AcsFail: fails on demand, for the error/discard/fatal paths of the layer.
if(COMMAND aerocosim_add_fmu)
  aerocosim_add_fmu(NAME AcsFail SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/acs_fail_fmu.c
                    RESOURCES ${CMAKE_CURRENT_SOURCE_DIR}/acs_fail_gain.txt XML ${CMAKE_CURRENT_BINARY_DIR}/AcsFail.xml)
endif()

# AcsLate: AcsFail built to fail from t = 0.5 s of its 1 s DefaultExperiment with default start values, so
# `aerocosim check` must run the whole experiment to see it (interop.check.late; no check.AcsLate).
if(COMMAND aerocosim_add_fmu)
  aerocosim_add_fmu(NAME AcsLate SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/acs_fail_fmu.c
                    XML ${CMAKE_CURRENT_BINARY_DIR}/AcsLate.xml NO_CHECK_TEST)
  target_compile_definitions(fmuso_AcsLate PRIVATE ACS_FAIL_LATE)
  target_compile_definitions(mdgen_AcsLate PRIVATE ACS_FAIL_LATE)
endif()
