# Tests: each area adds its own subdirectory; every test program prints "N passed, N failed".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
foreach(dir schema physics common master trim mission aerodynamics structure coupled fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
