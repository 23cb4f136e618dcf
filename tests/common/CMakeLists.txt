# Tests of the shared FMI layer (fmus/common) and of FMU packaging, driving AcsDecay.so through dlopen.
add_subdirectory(units)

if(TARGET fmu_AcsDecay)
  set(decay_so ${CMAKE_BINARY_DIR}/fmu_stage/AcsDecay/binaries/linux64/AcsDecay.so)
  set(decay_xml ${CMAKE_BINARY_DIR}/fmu_stage/AcsDecay/modelDescription.xml)
  foreach(t fmi2_sequence fmi2_decay)
    add_executable(test_${t} test_${t}.c)
    target_include_directories(test_${t} PRIVATE ${CMAKE_SOURCE_DIR}/fmus/common ${CMAKE_SOURCE_DIR}/tests)
    target_link_libraries(test_${t} PRIVATE ${CMAKE_DL_LIBS} ${MATH_LIBRARY})
    add_dependencies(test_${t} fmu_AcsDecay)
    string(REPLACE "fmi2_" "" short ${t})
    acs_add_test(NAME common.${short} COMMAND $<TARGET_FILE:test_${t}> ${decay_so} ${decay_xml} VALGRIND)
  endforeach()
endif()

if(TARGET fmu_AcsFail)
  add_executable(test_fmi2_failures test_fmi2_failures.c)
  target_include_directories(test_fmi2_failures PRIVATE ${CMAKE_SOURCE_DIR}/fmus/common ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(test_fmi2_failures PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(test_fmi2_failures fmu_AcsFail)
  acs_add_test(NAME common.failures COMMAND $<TARGET_FILE:test_fmi2_failures>
               ${CMAKE_BINARY_DIR}/fmu_stage/AcsFail/binaries/linux64/AcsFail.so
               ${CMAKE_BINARY_DIR}/fmu_stage/AcsFail/modelDescription.xml
               ${CMAKE_BINARY_DIR}/fmu_stage/AcsFail/resources VALGRIND)
endif()

# AcsDeps.fmu unzipped (fixture) and run from there: bundled non-system libraries are the ones loaded.
if(TARGET fmu_AcsDeps)
  set(deps_dir ${CMAKE_CURRENT_BINARY_DIR}/AcsDeps_unzipped)
  add_test(NAME common.unzip_AcsDeps
           COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
                   sh -c "rm -rf AcsDeps_unzipped && mkdir AcsDeps_unzipped && cd AcsDeps_unzipped && ${CMAKE_COMMAND} -E tar xf ${AEROCOSIM_FMU_DIR}/AcsDeps.fmu")
  set_tests_properties(common.unzip_AcsDeps PROPERTIES FIXTURES_SETUP acs_deps_unzipped)
  add_executable(test_fmi2_bundled test_fmi2_bundled.c)
  target_include_directories(test_fmi2_bundled PRIVATE ${CMAKE_SOURCE_DIR}/fmus/common ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(test_fmi2_bundled PRIVATE ${CMAKE_DL_LIBS} ${MATH_LIBRARY})
  add_dependencies(test_fmi2_bundled fmu_AcsDeps)
  acs_add_test(NAME common.bundled COMMAND $<TARGET_FILE:test_fmi2_bundled> ${deps_dir} VALGRIND)
  set_tests_properties(common.bundled PROPERTIES FIXTURES_REQUIRED acs_deps_unzipped)
  if(TEST valgrind.common.bundled)
    set_tests_properties(valgrind.common.bundled PROPERTIES FIXTURES_REQUIRED acs_deps_unzipped)
  endif()
endif()

# The XML writer and the variable-table rules, called directly; the rich unit's XML is then XSD-validated.
add_executable(test_md_write test_md_write.c)
target_include_directories(test_md_write PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(test_md_write PRIVATE acs_fmi_common)
acs_add_test(NAME common.md_write COMMAND $<TARGET_FILE:test_md_write> ${CMAKE_CURRENT_BINARY_DIR}/rich.xml)
set_tests_properties(common.md_write PROPERTIES FIXTURES_SETUP acs_rich_xml)
add_test(NAME common.md_rich.xsd
         COMMAND ${XMLLINT_EXECUTABLE} --noout --schema ${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd
                 ${CMAKE_CURRENT_BINARY_DIR}/rich.xml)
set_tests_properties(common.md_rich.xsd PROPERTIES FIXTURES_REQUIRED acs_rich_xml)
