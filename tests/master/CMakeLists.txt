# Tests of the master: model-description parser, importer, checker and the aerocosim CLI ("master.*").

# Hand-written fixture FMUs (own XML, own fmi2 functions, not our FMI layer): prove the importer is
# generic. MstNoSym is the decay code without fmi2CancelStep and fmi2GetStringStatus, for the checker;
# MstFixed declares canHandleVariableCommunicationStepSize="false"; MstV3 says fmiVersion="3.0" (check and
# simulate refuse it); MstStair ends the simulation itself (fmi2Discard + fmi2Terminated) and has an
# output with initial="exact" and String variables.
# mst_fixture_fmu(<id> <varstep> [SOURCE <c file>] [XML <template>] [FMI_VERSION <v>] [DEFS <definitions>])
function(mst_fixture_fmu id varstep)
  cmake_parse_arguments(X "" "SOURCE;XML;FMI_VERSION" "DEFS" ${ARGN})
  if(NOT X_SOURCE)
    set(X_SOURCE fixture/mst_fixture_decay.c)
  endif()
  if(NOT X_XML)
    set(X_XML fixture/modelDescription.xml.in)
  endif()
  if(NOT X_FMI_VERSION)
    set(X_FMI_VERSION 2.0)
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/fixture/${id})
  add_library(fixture_${id}_so SHARED ${X_SOURCE})
  target_include_directories(fixture_${id}_so PRIVATE ${PROJECT_SOURCE_DIR}/fmus/common)
  target_link_libraries(fixture_${id}_so PRIVATE m)
  target_compile_definitions(fixture_${id}_so PRIVATE ${X_DEFS})
  set_target_properties(fixture_${id}_so PROPERTIES PREFIX "" OUTPUT_NAME ${id} C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64)
  set(MST_FIXTURE_ID ${id})
  set(MST_FIXTURE_VARSTEP ${varstep})
  set(MST_FIXTURE_FMI_VERSION ${X_FMI_VERSION})
  configure_file(${X_XML} ${stage}/modelDescription.xml @ONLY)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu
                     COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu --format=zip
                             modelDescription.xml binaries
                     WORKING_DIRECTORY ${stage}
                     DEPENDS fixture_${id}_so ${stage}/modelDescription.xml
                     COMMENT "Zipping fixture ${id}.fmu")
  add_custom_target(fixture_${id} ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/${id}.fmu)
endfunction()
mst_fixture_fmu(MstDecay true)
mst_fixture_fmu(MstNoSym true DEFS MST_FIXTURE_OMIT_SYMBOLS)
mst_fixture_fmu(MstV3 true FMI_VERSION 3.0)
mst_fixture_fmu(MstStair true SOURCE fixture/mst_fixture_stair.c XML fixture/stair.xml.in)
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
    # the twin runs the same command on the same work folder (and TMPDIR): never both at once
    set_tests_properties(${T_NAME} valgrind.${T_NAME} PROPERTIES RESOURCE_LOCK twin.${T_NAME})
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
  # aerocosim check's built-in XSD validation names the same violations as xmllint: none on these files, and
  # the same (line, message) pairs on descriptions that break the XSD (data/xsd_invalid/, one rule each)
  file(GLOB MST_XSD_INVALID ${MST_DATA}/xsd_invalid/*.xml)
  string(REPLACE ";" "\\;" MST_XML_LIST "${MST_XML_FILES}")
  string(REPLACE ";" "\\;" MST_XSD_INVALID_LIST "${MST_XSD_INVALID}")
  add_test(NAME master.check.xsd.valid
           COMMAND ${CMAKE_COMMAND} -DACS_EXE=${MST_EXE} -DACS_XMLLINT=${XMLLINT_EXECUTABLE}
                   -DACS_XSD=${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd -DACS_FILES=${MST_XML_LIST}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/xsd_compare.cmake)
  add_test(NAME master.check.xsd.invalid
           COMMAND ${CMAKE_COMMAND} -DACS_EXE=${MST_EXE} -DACS_XMLLINT=${XMLLINT_EXECUTABLE}
                   -DACS_XSD=${AEROCOSIM_SCHEMA_DIR}/fmi2ModelDescription.xsd -DACS_FILES=${MST_XSD_INVALID_LIST}
                   -DACS_EXPECT_INVALID=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/xsd_compare.cmake)
endif()

# Result folders and files: refusals, atomic replacement, SIGINT/SIGTERM leave nothing, SIGKILL at random
# moments leaves a complete result.
add_executable(test_mst_result_dir test_result_dir.c)
target_link_libraries(test_mst_result_dir acs_import)
acs_add_test(NAME master.result_dir COMMAND $<TARGET_FILE:test_mst_result_dir> ${MST_WORK}/result_dir)

# Hostile and careless inputs to the archive, description and case parsers (issue 14 regressions).
add_executable(test_mst_hardening test_hardening.c)
target_link_libraries(test_mst_hardening acs_coupled acs_import)
acs_add_test(NAME master.hardening COMMAND $<TARGET_FILE:test_mst_hardening> ${MST_WORK}/hardening
             ${PROJECT_SOURCE_DIR}/cases/a320)

# --out/--output refusals through the executable, and SIGINT to a running mission (issue 14 regressions).
add_executable(test_mst_cli_output test_cli_output.c)
add_dependencies(test_mst_cli_output aerocosim fixture_MstDecay)
mst_cli_test(NAME master.cli.output COMMAND $<TARGET_FILE:test_mst_cli_output> ${MST_EXE}
             ${PROJECT_SOURCE_DIR}/cases/a320 ${AEROCOSIM_FMU_DIR} ${MST_FIXTURE} ${MST_WORK}/cli_output VALGRIND)

# Issue 13 item 4: the importer behaves like fmusim on an FMU that ends the simulation (fmi2Discard with
# fmi2Terminated: results kept, last row at fmi2LastSuccessfulTime), --start sets an output with
# initial="exact" and a String, String outputs are in the CSV (quoted), a name given twice is refused, and
# simulate refuses a description that check refuses.
set(MST_STAIR ${CMAKE_CURRENT_BINARY_DIR}/MstStair.fmu)
add_dependencies(test_mst_cli fixture_MstStair fixture_MstV3)
mst_cli_test(NAME master.simulate.terminated COMMAND ${MST_CLI} expect ok "8,9,stair\n9,10,stair\n"
             ${MST_WORK}/sim_terminated ${MST_EXE} simulate ${MST_STAIR} VALGRIND)
mst_cli_test(NAME master.simulate.terminated_mid_step COMMAND ${MST_CLI} expect ok "8,18,\"x,y\"\n8.5,18,\"x,y\"\n"
             ${MST_WORK}/sim_terminated_mid ${MST_EXE} simulate ${MST_STAIR} --start t_end=8.5 --start counter=10
             --start label=x,y VALGRIND)
mst_cli_test(NAME master.simulate.start_twice COMMAND ${MST_CLI} expect fail "\"t_end\" is already set by --start t_end=1"
             ${MST_WORK}/sim_start_twice ${MST_EXE} simulate ${MST_STAIR} --start t_end=1 --start t_end=2)
mst_cli_test(NAME master.simulate.check_refused COMMAND ${MST_CLI} expect fail "fmiVersion is \"3.0\", not \"2.0\""
             ${MST_WORK}/sim_v3 ${MST_EXE} simulate ${CMAKE_CURRENT_BINARY_DIR}/MstV3.fmu)
mst_cli_test(NAME master.check.v3 COMMAND ${MST_CLI} expect fail "fmiVersion is \"3.0\", not \"2.0\""
             ${MST_WORK}/check_v3 ${MST_EXE} check ${CMAKE_CURRENT_BINARY_DIR}/MstV3.fmu)

# The units refuse nonsense (Trim's g, Aerodynamics' fineness, NaN seeds) and recompute outputs read after
# fmi2Terminate (issue 14 item 4 regressions).
add_executable(test_mst_unit_guards test_unit_guards.c)
target_link_libraries(test_mst_unit_guards acs_import m)
add_dependencies(test_mst_unit_guards fmu_Trim fmu_Mission fmu_Aerodynamics fmu_Structure)
acs_add_test(NAME master.unit_guards COMMAND $<TARGET_FILE:test_mst_unit_guards> ${AEROCOSIM_FMU_DIR} VALGRIND)
