# aerocosim: aerostructural and mission physics as FMI 2.0 Co-Simulation units, and the C master that drives them.
cmake_minimum_required(VERSION 3.18)
project(aerocosim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(AEROCOSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
add_compile_definitions(_XOPEN_SOURCE=700)
if(AEROCOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(AcsTest)
include(AddFmu OPTIONAL)

enable_testing()

# Where built FMUs are collected (tests and the CLI find them here).
set(AEROCOSIM_FMU_DIR ${CMAKE_BINARY_DIR}/fmus)
set(AEROCOSIM_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/third_party/fmi2-schema CACHE PATH "FMI 2.0 XSD directory")

foreach(dir fmus/physics fmus/common fmus/trim fmus/mission fmus/aerodynamics fmus/structure master tests bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
