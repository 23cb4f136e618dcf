# Tests: each area adds its own subdirectory (every folder here with a CMakeLists.txt); every test program
# prints "N passed, N failed".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB test_areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_areas)
foreach(dir ${test_areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
