add_executable(test_planform test_planform.c)
target_link_libraries(test_planform acs_physics)
acs_add_test(NAME physics.planform COMMAND test_planform)
