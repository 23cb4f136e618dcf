# Tests of the master: model-description parser, importer, checker and the aerocosim CLI ("master.*").

# A hand-written fixture FMU (own XML, own fmi2 functions, not our FMI layer): proves the importer is
# generic. MstNoSym is the same code without fmi2CancelStep and fmi2GetStringStatus, for the checker.
function(mst_fixture_fmu id)
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/fixture/${id})
  add_library(fixture_${id}_so SHARED fixture/mst_fixture_decay.c)
  target_include_directories(fixture_${id}_so PRIVATE ${PROJECT_SOURCE_DIR}/fmus/common)
  target_link_libraries(fixture_${id}_so PRIVATE m)
  target_compile_definitions(fixture_${id}_so PRIVATE ${ARGN})
  set_target_properties(fixture_${id}_so PROPERTIES PREFIX "" OUTPUT_NAME ${id} C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64)
  set(MST_FIXTURE_ID ${id})
  configure_file(fixture/modelDescription.xml.in ${stage}/modelDescription.xml @ONLY)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu
                     COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu --format=zip
                             modelDescription.xml binaries
                     WORKING_DIRECTORY ${stage}
                     DEPENDS fixture_${id}_so ${stage}/modelDescription.xml
                     COMMENT "Zipping fixture ${id}.fmu")
  add_custom_target(fixture_${id} ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu)
endfunction()
mst_fixture_fmu(MstDecay)
mst_fixture_fmu(MstNoSym MST_FIXTURE_OMIT_SYMBOLS)
set(MST_FIXTURE ${CMAKE_CURRENT_BINARY_DIR}/MstDecay.fmu)
set(MST_NOSYM ${CMAKE_CURRENT_BINARY_DIR}/MstNoSym.fmu)
set(MST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MST_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${MST_WORK})

add_executable(test_mst_md test_md.c)
target_link_libraries(test_mst_md acs_import)
acs_add_test(NAME master.md COMMAND $<TARGET_FILE:test_mst_md> ${MST_DATA})

add_executable(test_mst_fmu test_fmu.c)
target_link_libraries(test_mst_fmu acs_import m)
add_dependencies(test_mst_fmu fixture_MstDecay fixture_MstNoSym)
acs_add_test(NAME master.fmu COMMAND $<TARGET_FILE:test_mst_fmu> ${MST_FIXTURE} ${MST_NOSYM} ${MST_WORK}/fmu VALGRIND)
