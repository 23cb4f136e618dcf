# Fuzz targets, one per parser: modelDescription.xml (fuzz_md), the case files (fuzz_case), FMU state blobs
# (fuzz_state). In the normal suite each runs as a bounded mutation run over its committed corpus
# (corpus/<name>/, fuzz_driver.c): a fixed number of seeded mutants, 0 crashes required, sanitizers in the
# sanitizer build. With clang, -DAEROCOSIM_LIBFUZZER=ON also builds libfuzz_<name> linked with libFuzzer
# (-fsanitize=fuzzer,address): `build/tests/fuzz/libfuzz_md tests/fuzz/corpus/md -max_total_time=600`.
option(AEROCOSIM_LIBFUZZER "Build libFuzzer binaries of the fuzz targets (clang only)" OFF)

add_library(acs_fuzz_util STATIC fuzz_util.c)
target_link_libraries(acs_fuzz_util PUBLIC acs_coupled acs_import)
target_include_directories(acs_fuzz_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fmus/common
                           ${PROJECT_SOURCE_DIR}/tests)

# acs_fuzz(<name> <iterations> [DEFS <definitions>] [LIBS <libraries>] [DEPENDS <targets>])
function(acs_fuzz name iterations)
  cmake_parse_arguments(F "" "" "DEFS;LIBS;DEPENDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.c fuzz_driver.c)
  target_link_libraries(fuzz_${name} acs_fuzz_util ${F_LIBS})
  target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFS})
  if(F_DEPENDS)
    add_dependencies(fuzz_${name} ${F_DEPENDS})
  endif()
  acs_add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${iterations})
  if(AEROCOSIM_LIBFUZZER AND CMAKE_C_COMPILER_ID MATCHES "Clang")
    add_executable(libfuzz_${name} fuzz_${name}.c)
    target_link_libraries(libfuzz_${name} acs_fuzz_util ${F_LIBS})
    target_compile_definitions(libfuzz_${name} PRIVATE ${F_DEFS})
    target_compile_options(libfuzz_${name} PRIVATE -fsanitize=fuzzer,address)
    target_link_options(libfuzz_${name} PRIVATE -fsanitize=fuzzer,address)
  endif()
endfunction()

acs_fuzz(md 1000)
acs_fuzz(case 400 DEFS FUZZ_CASE_DIR="${PROJECT_SOURCE_DIR}/cases/a320")
set(fuzz_units fmu_Trim fmu_Mission fmu_Aerodynamics fmu_Structure)
acs_fuzz(state 1000 DEFS FUZZ_STAGE_DIR="${CMAKE_BINARY_DIR}/fmu_stage" LIBS acs_fmi_common ${CMAKE_DL_LIBS} m
         DEPENDS ${fuzz_units})
# The defect the state fuzzing was written for, swept exhaustively: every 4-byte word of a Mission and a
# Trim state set to -3, 25, 100000 and a NaN pattern (segment indices out of range crashed Mission; Trim
# took a NaN time base).
add_executable(fuzz_state_sweep fuzz_state.c fuzz_state_sweep.c)
target_link_libraries(fuzz_state_sweep acs_fuzz_util acs_fmi_common ${CMAKE_DL_LIBS} m)
target_compile_definitions(fuzz_state_sweep PRIVATE FUZZ_STAGE_DIR="${CMAKE_BINARY_DIR}/fmu_stage")
add_dependencies(fuzz_state_sweep ${fuzz_units})
acs_add_test(NAME fuzz.state_sweep COMMAND fuzz_state_sweep)
