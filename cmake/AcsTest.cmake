# acs_add_test(NAME <name> COMMAND <exe> [args...] [VALGRIND] [SUPPRESSIONS <file>] [LABELS <labels>])
# Adds a ctest test. With VALGRIND (for tests that exercise FMUs) it also adds "valgrind.<name>", the same
# command under valgrind memcheck failing on any error or definite/indirect leak; skipped in the
# sanitizer build (ASan and valgrind do not mix) and when valgrind is not installed. A test and its twin
# run the same command on the same work folder, so they hold one lock and never run at the same time.
find_program(VALGRIND_EXECUTABLE valgrind)

# acs_add_valgrind_test(NAME <name> [SUPPRESSIONS <file>] COMMAND <exe> [args...]): valgrind.<name> alone.
function(acs_add_valgrind_test)
  cmake_parse_arguments(T "" "NAME;SUPPRESSIONS" "COMMAND" ${ARGN})
  if(NOT VALGRIND_EXECUTABLE OR AEROCOSIM_SANITIZE)
    return()
  endif()
  # add_test resolves a target name only as the first word: do it here for the valgrind command line.
  list(GET T_COMMAND 0 exe)
  if(TARGET ${exe})
    list(REMOVE_AT T_COMMAND 0)
    list(INSERT T_COMMAND 0 $<TARGET_FILE:${exe}>)
  endif()
  set(supp)
  if(T_SUPPRESSIONS)
    set(supp --suppressions=${T_SUPPRESSIONS})
  endif()
  add_test(NAME valgrind.${T_NAME}
           COMMAND ${VALGRIND_EXECUTABLE} --quiet --error-exitcode=97 --leak-check=full
                   --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
                   ${supp} ${T_COMMAND})
  set_tests_properties(valgrind.${T_NAME} PROPERTIES LABELS "valgrind")
endfunction()

function(acs_add_test)
  cmake_parse_arguments(T "VALGRIND" "NAME;SUPPRESSIONS" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_VALGRIND AND VALGRIND_EXECUTABLE AND NOT AEROCOSIM_SANITIZE)
    acs_add_valgrind_test(NAME ${T_NAME} SUPPRESSIONS "${T_SUPPRESSIONS}" COMMAND ${T_COMMAND})
    set_tests_properties(valgrind.${T_NAME} PROPERTIES LABELS "valgrind;${T_LABELS}")
    set_tests_properties(${T_NAME} valgrind.${T_NAME} PROPERTIES RESOURCE_LOCK twin.${T_NAME})
  endif()
endfunction()
