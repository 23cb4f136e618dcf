# Tests of the master: model-description parser, importer, checker and the aerocosim CLI ("master.*").

# A hand-written fixture FMU (own XML, own fmi2 functions, not our FMI layer): proves the importer is
# generic. MstNoSym is the same code without fmi2CancelStep and fmi2GetStringStatus, for the checker;
# MstFixed declares canHandleVariableCommunicationStepSize="false".
function(mst_fixture_fmu id varstep)
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/fixture/${id})
  add_library(fixture_${id}_so SHARED fixture/mst_fixture_decay.c)
  target_include_directories(fixture_${id}_so PRIVATE ${PROJECT_SOURCE_DIR}/fmus/common)
  target_link_libraries(fixture_${id}_so PRIVATE m)
  target_compile_definitions(fixture_${id}_so PRIVATE ${ARGN})
  set_target_properties(fixture_${id}_so PROPERTIES PREFIX "" OUTPUT_NAME ${id} C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64)
  set(MST_FIXTURE_ID ${id})
  set(MST_FIXTURE_VARSTEP ${varstep})
  configure_file(fixture/modelDescription.xml.in ${stage}/modelDescription.xml @ONLY)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu
                     COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu --format=zip
                             modelDescription.xml binaries
                     WORKING_DIRECTORY ${stage}
                     DEPENDS fixture_${id}_so ${stage}/modelDescription.xml
                     COMMENT "Zipping fixture ${id}.fmu")
  add_custom_target(fixture_${id} ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu)
endfunction()
mst_fixture_fmu(MstDecay true)
mst_fixture_fmu(MstNoSym true MST_FIXTURE_OMIT_SYMBOLS)
mst_fixture_fmu(MstFixed false)
# NoCs.fmu: only a modelDescription.xml without CoSimulation element (data/broken/no_cosimulation.xml).
set(nocs_stage ${CMAKE_CURRENT_BINARY_DIR}/fixture/NoCs)
configure_file(data/broken/no_cosimulation.xml ${nocs_stage}/modelDescription.xml COPYONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/NoCs.fmu
                   COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/NoCs.fmu --format=zip modelDescription.xml
                   WORKING_DIRECTORY ${nocs_stage} DEPENDS ${nocs_stage}/modelDescription.xml)
add_custom_target(fixture_NoCs ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/NoCs.fmu)
set(MST_FIXTURE ${CMAKE_CURRENT_BINARY_DIR}/MstDecay.fmu)
set(MST_NOSYM ${CMAKE_CURRENT_BINARY_DIR}/MstNoSym.fmu)
set(MST_FIXED ${CMAKE_CURRENT_BINARY_DIR}/MstFixed.fmu)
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

add_executable(test_mst_cli test_cli.c)
target_link_libraries(test_mst_cli acs_import)
add_dependencies(test_mst_cli aerocosim fixture_MstDecay fixture_MstNoSym fixture_MstFixed fixture_NoCs)
add_executable(test_mst_simulate test_simulate.c)
target_link_libraries(test_mst_simulate m)
add_dependencies(test_mst_simulate aerocosim fixture_MstDecay)
set(MST_CLI $<TARGET_FILE:test_mst_cli>)
set(MST_EXE $<TARGET_FILE:aerocosim>)

# A test that drives the aerocosim executable. With VALGRIND it also adds valgrind.<name>, where the
# driver runs aerocosim itself under valgrind (MST_TEST_VALGRIND): valgrind on the driver alone would
# not see the child process. Skipped in the sanitizer build, like acs_add_test.
function(mst_cli_test)
  cmake_parse_arguments(T "VALGRIND" "NAME" "COMMAND" ${ARGN})
  add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  if(T_VALGRIND AND VALGRIND_EXECUTABLE AND NOT AEROCOSIM_SANITIZE)
    add_test(NAME valgrind.${T_NAME} COMMAND ${T_COMMAND})
    set_tests_properties(valgrind.${T_NAME} PROPERTIES LABELS valgrind
                         ENVIRONMENT MST_TEST_VALGRIND=${VALGRIND_EXECUTABLE})
  endif()
endfunction()

# aerocosim simulate: closed form on the fixture; error paths leave no output and no temporary directory.
mst_cli_test(NAME master.simulate.fixture COMMAND $<TARGET_FILE:test_mst_simulate> ${MST_EXE} ${MST_FIXTURE}
             ${MST_WORK}/sim_fixture fixture VALGRIND)
mst_cli_test(NAME master.simulate.errors COMMAND ${MST_CLI} errors ${MST_EXE} ${MST_FIXTURE} ${MST_WORK}/sim_errors VALGRIND)
# A fixed-step FMU: an integer number of steps runs, a fractional one is refused.
mst_cli_test(NAME master.simulate.fixed_step_ok COMMAND ${MST_CLI} expect ok "time,x,y,n_steps,positive"
             ${MST_WORK}/sim_fixed_ok ${MST_EXE} simulate ${MST_FIXED} --stop-time 1 --step 0.1)
mst_cli_test(NAME master.simulate.fixed_step_fraction COMMAND ${MST_CLI} expect fail
             "is not an integer and the FMU cannot handle variable communication step sizes"
             ${MST_WORK}/sim_fixed_fraction ${MST_EXE} simulate ${MST_FIXED} --stop-time 1.05 --step 0.1)
mst_cli_test(NAME master.simulate.log COMMAND ${MST_CLI} expect ok "[MstDecay] OK: logAll: initialised: x = 3, k = 1"
             ${MST_WORK}/sim_log ${MST_EXE} simulate ${MST_FIXTURE} --log --start x0=3)
mst_cli_test(NAME master.simulate.fmu_error_logged COMMAND ${MST_CLI} expect fail
             "[MstDecay] Error: logAll: k = -1 must be >= 0" ${MST_WORK}/sim_fmu_error
             ${MST_EXE} simulate ${MST_FIXTURE} --start k=-1)
# The FMI layer's own test FMU, once it exists.
if(TARGET fmu_AcsDecay)
  add_dependencies(test_mst_simulate fmu_AcsDecay)
  mst_cli_test(NAME master.simulate.AcsDecay COMMAND $<TARGET_FILE:test_mst_simulate> ${MST_EXE}
               ${AEROCOSIM_FMU_DIR}/AcsDecay.fmu ${MST_WORK}/sim_acsdecay VALGRIND)
  mst_cli_test(NAME master.check.AcsDecay COMMAND ${MST_CLI} expect ok "AcsDecay.fmu: OK" ${MST_WORK}/check_acsdecay
               ${MST_EXE} check ${AEROCOSIM_FMU_DIR}/AcsDecay.fmu VALGRIND)
endif()

# aerocosim check: a correct description, the fixture, the fixture without two symbols.
mst_cli_test(NAME master.check.xml_ok COMMAND ${MST_CLI} expect ok "check_ok.xml: OK" ${MST_WORK}/check_xml_ok
             ${MST_EXE} check --xml ${MST_DATA}/check_ok.xml VALGRIND)
mst_cli_test(NAME master.check.fixture COMMAND ${MST_CLI} expect ok "MstDecay.fmu: OK" ${MST_WORK}/check_fixture
             ${MST_EXE} check ${MST_FIXTURE} VALGRIND)
foreach(sym fmi2CancelStep fmi2GetStringStatus)
  mst_cli_test(NAME master.check.missing_${sym} COMMAND ${MST_CLI} expect fail "MstNoSym.fmu: ${sym}: not exported"
               ${MST_WORK}/check_missing_${sym} ${MST_EXE} check ${MST_NOSYM} VALGRIND)
endforeach()
# An FMU that cannot be loaded still gets its description's rules checked, then the load error.
mst_cli_test(NAME master.check.fmu_unloadable_rules COMMAND ${MST_CLI} expect fail
             "NoCs.fmu: CoSimulation: the model description has no CoSimulation element"
             ${MST_WORK}/check_nocs_rules ${MST_EXE} check ${CMAKE_CURRENT_BINARY_DIR}/NoCs.fmu VALGRIND)
mst_cli_test(NAME master.check.fmu_unloadable_load COMMAND ${MST_CLI} expect fail
             "NoCs.fmu: load: " ${MST_WORK}/check_nocs_load ${MST_EXE} check ${CMAKE_CURRENT_BINARY_DIR}/NoCs.fmu)
mst_cli_test(NAME master.check.not_well_formed COMMAND ${MST_CLI} expect fail "malformed.xml:5: not well-formed"
             ${MST_WORK}/check_not_well_formed ${MST_EXE} check --xml ${MST_DATA}/malformed.xml)

# One deliberately broken description per rule: the checker must fail and name the offending variable
# (or element) in the form "<file>: <name>: ".
set(MST_BROKEN
    alias_two_starts q  alias_variability w  boolean_continuous flag  causality_variability p
    constant_input u  declared_type_undefined len  deps_not_input y  deps_out_of_range y
    display_unit_undefined d  duplicate_name y  independent_discrete time  initial_calculated_parameter_exact cp
    initial_deps_calculated y  initial_on_input u  initial_parameter_approx p
    initial_unknowns_calculated_parameter cp  initial_unknowns_extra u  initial_unknowns_missing y
    integer_continuous n  min_above_max u  no_cosimulation CoSimulation  outputs_extra z  outputs_missing y2
    outputs_order y1  start_above_max p  start_below_min p  start_forbidden_calculated y  start_independent time
    start_missing_input u  start_missing_parameter p  structured_name wing..span  structured_name_digit 2x
    typedef_unit_undefined Force  unit_undefined f  vr_type_clash e)
list(LENGTH MST_BROKEN n_broken)
math(EXPR last "${n_broken} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET MST_BROKEN ${i} rule)
  list(GET MST_BROKEN ${j} var)
  mst_cli_test(NAME master.check.broken.${rule} COMMAND ${MST_CLI} expect fail "${rule}.xml: ${var}: "
               ${MST_WORK}/broken_${rule} ${MST_EXE} check --xml ${MST_DATA}/broken/${rule}.xml)
endforeach()

add_executable(test_mst_check test_check.c)
target_link_libraries(test_mst_check acs_import)
acs_add_test(NAME master.check.api COMMAND $<TARGET_FILE:test_mst_check> ${MST_DATA})

# Every description in data/ is valid against the FMI 2.0 XSD: the broken ones break only rules that the
# XSD cannot express, which is what the checker is for.
file(GLOB MST_XML_FILES ${MST_DATA}/check_ok.xml ${MST_DATA}/defaults.xml ${MST_DATA}/full.xml ${MST_DATA}/broken/*.xml)
if(EXISTS ${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd)
  add_test(NAME master.data.xsd COMMAND ${XMLLINT_EXECUTABLE} --noout --schema
           ${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd ${MST_XML_FILES})
endif()

# Result folders and files: refusals, atomic replacement, SIGINT/SIGTERM leave nothing, SIGKILL at random
# moments leaves a complete result.
add_executable(test_mst_result_dir test_result_dir.c)
target_link_libraries(test_mst_result_dir acs_import)
acs_add_test(NAME master.result_dir COMMAND $<TARGET_FILE:test_mst_result_dir> ${MST_WORK}/result_dir)
