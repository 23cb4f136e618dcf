# Finds every third-party dependency from Debian 12 packages; a missing one stops configure naming its package.
find_package(PkgConfig)

macro(acs_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "aerocosim: ${what} not found. Install the Debian package '${package}' "
                        "(apt-get install ${package}), or run: apt-get install $(cat tools/debian-packages.txt)")
  endif()
endmacro()

acs_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")

# SUNDIALS (CVODES, KINSOL): Debian ships its CMake package config.
find_package(SUNDIALS CONFIG QUIET)
acs_require(SUNDIALS_FOUND "SUNDIALS" "libsundials-dev")

# SuiteSparse 5 on Debian 12 has no CMake config: find CHOLMOD and KLU by header and library.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(KLU_LIBRARY klu)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(SUITESPARSE_INCLUDE_DIR AND CHOLMOD_LIBRARY AND KLU_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
  set(SUITESPARSE_FOUND TRUE)
endif()
acs_require(SUITESPARSE_FOUND "SuiteSparse (CHOLMOD, KLU)" "libsuitesparse-dev")
add_library(acs_suitesparse INTERFACE)
target_include_directories(acs_suitesparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(acs_suitesparse INTERFACE ${CHOLMOD_LIBRARY} ${KLU_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

# Ipopt: pkg-config module 'ipopt'.
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
acs_require(IPOPT_FOUND "Ipopt" "coinor-libipopt-dev")

# LAPACK (and BLAS).
find_package(LAPACK QUIET)
acs_require(LAPACK_FOUND "LAPACK" "liblapack-dev")

find_package(LibXml2 QUIET)
acs_require(LibXml2_FOUND "libxml2" "libxml2-dev")

pkg_check_modules(MINIZIP QUIET IMPORTED_TARGET minizip)
acs_require(MINIZIP_FOUND "minizip" "libminizip-dev")

find_package(cJSON CONFIG QUIET)
if(NOT cJSON_FOUND)
  pkg_check_modules(CJSON QUIET IMPORTED_TARGET libcjson)
  set(cJSON_FOUND ${CJSON_FOUND})
endif()
acs_require(cJSON_FOUND "cJSON" "libcjson-dev")
add_library(acs_cjson INTERFACE)
if(TARGET cjson)
  target_link_libraries(acs_cjson INTERFACE cjson)
else()
  target_link_libraries(acs_cjson INTERFACE PkgConfig::CJSON)
endif()

find_program(XMLLINT_EXECUTABLE xmllint)
acs_require(XMLLINT_EXECUTABLE "xmllint" "libxml2-utils")

find_library(MATH_LIBRARY m REQUIRED)
