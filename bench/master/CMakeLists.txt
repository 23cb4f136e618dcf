# The importer's description parser and checker against the variable count.
add_executable(bench_check bench_check.c)
target_link_libraries(bench_check acs_import)
add_dependencies(bench bench_check)
