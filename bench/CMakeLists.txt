# Benchmarks: a separate target `bench` that prints times and ratios; never part of ctest.
add_custom_target(bench)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
foreach(dir trim mission aerodynamics structure coupled deriv optimise study master)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
