# Trim unit tests: the core directly, and Trim.fmu through the importer when both exist.
add_executable(test_trim_core test_trim_core.c)
target_link_libraries(test_trim_core acs_trim_core)
acs_add_test(NAME trim.core COMMAND test_trim_core)
