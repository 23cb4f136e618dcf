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

# The libraries linked INTO the FMUs, as static archives (issue 13): behind each FMU's version script
# (exports fmi2* only) their symbols are local and bound at link time, so a copy of SUNDIALS, KLU or
# LAPACK/BLAS that the host process has loaded can never be interposed, and the FMU needs nothing but glibc.
# Debian's archives are position-independent: OpenBLAS's and the SUNDIALS ones are -fPIC (GOT-relative
# relocations), KLU, AMD, COLAMD and BTF are gcc's default -fPIE (PC-relative, no absolute 32-bit
# relocations), which links into a shared object because the version script makes their symbols local;
# the FMU link uses -z text, so a non-PIC object would be an error, never a text relocation. Not the Fortran
# runtime: libgfortran.a is not PIC (local-exec TLS), so it is kept out altogether. LAPACK and BLAS are
# OpenBLAS's single-threaded build (libopenblas-serial-dev): its dgetrf/dgetrs are C (no Fortran object is
# pulled in), it starts no threads in the host, and at the lattice's size (492 unknowns) it is 5.5 x
# reference LAPACK's LU, 3.5 x its 60 back-substitutions and 3.3 x its dgemv on this machine (bench_aero
# and docs/STATUS.md). XERBLA, which would print on stdout, is replaced (fmus/common/fmu_xerbla.c). The
# price: DYNAMIC_ARCH keeps kernels for every x86-64 CPU, so Aerodynamics.fmu grows to about 6.6 MB.
# The SUNDIALS::*_static targets are not used: Debian's sunlinsoldense_static links sunmatrixdense_shared.
macro(acs_find_archive var file package)
  find_library(${var} NAMES ${file} PATH_SUFFIXES blas lapack)
  acs_require(${var} "${file}" "${package}")
endmacro()
acs_find_archive(ACS_CVODES_A libsundials_cvodes.a libsundials-dev)
acs_find_archive(ACS_SUNLINSOLDENSE_A libsundials_sunlinsoldense.a libsundials-dev)
acs_find_archive(ACS_SUNMATRIXDENSE_A libsundials_sunmatrixdense.a libsundials-dev)
acs_find_archive(ACS_NVECSERIAL_A libsundials_nvecserial.a libsundials-dev)
acs_find_archive(ACS_SUNDIALS_GENERIC_A libsundials_generic.a libsundials-dev)
acs_find_archive(ACS_KLU_A libklu.a libsuitesparse-dev)
acs_find_archive(ACS_AMD_A libamd.a libsuitesparse-dev)
acs_find_archive(ACS_COLAMD_A libcolamd.a libsuitesparse-dev)
acs_find_archive(ACS_BTF_A libbtf.a libsuitesparse-dev)
acs_find_archive(ACS_SUITESPARSECONFIG_A libsuitesparseconfig.a libsuitesparse-dev)
macro(acs_find_archive_in var file dir package)
  find_library(${var} NAMES ${file} PATH_SUFFIXES ${dir} NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
  acs_require(${var} "${dir}/${file}" "${package}")
endmacro()
acs_find_archive_in(ACS_OPENBLAS_A libopenblas.a openblas-serial libopenblas-serial-dev)

# CVODES with the serial vector and the dense matrix and solver (the generic part last: the dense modules
# call it).
get_target_property(ACS_SUNDIALS_INCLUDE_DIRS SUNDIALS::cvodes_static INTERFACE_INCLUDE_DIRECTORIES)
add_library(acs_sundials_static INTERFACE)
target_include_directories(acs_sundials_static INTERFACE ${ACS_SUNDIALS_INCLUDE_DIRS})
target_link_libraries(acs_sundials_static INTERFACE ${ACS_CVODES_A} ${ACS_SUNLINSOLDENSE_A} ${ACS_SUNMATRIXDENSE_A}
                      ${ACS_NVECSERIAL_A} ${ACS_SUNDIALS_GENERIC_A} m)
# KLU with its orderings (AMD, COLAMD, BTF).
add_library(acs_klu_static INTERFACE)
target_include_directories(acs_klu_static INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(acs_klu_static INTERFACE ${ACS_KLU_A} ${ACS_AMD_A} ${ACS_COLAMD_A} ${ACS_BTF_A}
                      ${ACS_SUITESPARSECONFIG_A} m)
# OpenBLAS (LAPACK and BLAS); the XERBLA replacement is acs_lapack (fmus/common).
set(ACS_LAPACK_STATIC_LIBRARIES ${ACS_OPENBLAS_A} m CACHE INTERNAL "static LAPACK and BLAS")
