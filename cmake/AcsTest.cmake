# acs_add_test(NAME <name> COMMAND <exe> [args...] [VALGRIND] [LABELS <labels>])
# Adds a ctest test. With VALGRIND (for tests that exercise FMUs) it also adds "valgrind.<name>", the same
# command under valgrind memcheck failing on any error or definite/indirect leak; skipped in the
# sanitizer build (ASan and valgrind do not mix) and when valgrind is not installed.
find_program(VALGRIND_EXECUTABLE valgrind)
function(acs_add_test)
  cmake_parse_arguments(T "VALGRIND" "NAME" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${T_NAME} COMMAND ${T_COMMAND})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_VALGRIND AND VALGRIND_EXECUTABLE AND NOT AEROCOSIM_SANITIZE)
    # add_test resolves a target name only as the first word: do it here for the valgrind command line.
    list(GET T_COMMAND 0 exe)
    if(TARGET ${exe})
      list(REMOVE_AT T_COMMAND 0)
      list(INSERT T_COMMAND 0 $<TARGET_FILE:${exe}>)
    endif()
    add_test(NAME valgrind.${T_NAME}
             COMMAND ${VALGRIND_EXECUTABLE} --quiet --error-exitcode=97 --leak-check=full
                     --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
                     ${T_COMMAND})
    set_tests_properties(valgrind.${T_NAME} PROPERTIES LABELS "valgrind;${T_LABELS}")
  endif()
endfunction()
