/* fmu_xerbla.h: XERBLA, LAPACK's error handler, replaced by one that returns (see fmu_xerbla.c). */
#ifndef FMU_XERBLA_H
#define FMU_XERBLA_H

/* Fortran calling convention of reference LAPACK built by gfortran: the routine name's length is passed
 * by value after the arguments. */
void xerbla_(const char *srname, const int *info, int srname_len);

#endif
