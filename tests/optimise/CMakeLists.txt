# Tests of the optimiser ("optimise.*"): the Ipopt driver on problems with known optima, checkpoint, resume.
set(OPT_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${OPT_WORK})

add_executable(test_opt_driver test_opt_driver.c)
target_link_libraries(test_opt_driver acs_optimise m)
foreach(t hs71 quadratic evalerror kill sigint badcheckpoint)
  acs_add_test(NAME optimise.driver.${t} COMMAND test_opt_driver ${OPT_WORK} ${t})
endforeach()
