/* fmu_xerbla.c: LAPACK's error handler XERBLA replaced for code that runs inside an FMU host.
 *
 * Reference LAPACK's XERBLA prints with a formatted Fortran WRITE and then executes STOP, which would end
 * the host process; it is also the only part of LAPACK and BLAS that needs the Fortran runtime, whose
 * static archive cannot go into a shared object (cmake/Dependencies.cmake). LAPACK documents XERBLA as
 * the routine an installer may replace (xerbla.f: "Installers may consider modifying the STOP statement
 * in order to call system-specific exception-handling facilities"). This one returns: every LAPACK
 * routine then returns INFO = -(number of the bad argument) to its caller, which reports it (for example
 * vlm_solve.c: "dgetrf info -4"). The linker is told to take this definition first (-u xerbla_, in
 * fmus/common/CMakeLists.txt), so the library's own xerbla.o is never pulled in. The units now link
 * OpenBLAS, whose XERBLA prints on stdout (a unit logs through the host's callback only) and which calls
 * it with the same arguments; this one serves both.
 */
#include "fmu_xerbla.h"

void xerbla_(const char *srname, const int *info, int srname_len)
{
    (void)srname;
    (void)info;
    (void)srname_len;
}
