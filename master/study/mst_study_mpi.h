/* mst_study_mpi.h: the few MPI calls of the study (init, rank and size, barrier, max-reduce, finalize),
 * with OpenMPI's libmpi loaded at run time, only when the study was launched by mpirun.
 *
 * Why not linked: aerocosim links Ipopt, whose Debian build pulls in sequential MUMPS (libdmumps_seq),
 * which defines stub MPI_Init, MPI_Comm_size, ... for itself. Linked together, one set of MPI symbols
 * would shadow the other for the whole process (MUMPS calling real MPI without an init, or the study
 * calling MUMPS's stubs: "MPI_Comm_size() called before MPI_INIT"). Loading libmpi with RTLD_DEEPBIND and
 * calling it through dlsym keeps the two apart. Without MPI at configure time these report one rank.
 */
#ifndef MST_STUDY_MPI_H
#define MST_STUDY_MPI_H

/* Under mpirun (OMPI_COMM_WORLD_SIZE set): loads libmpi, MPI_Init, fills rank and size, returns 1.
 * Otherwise (or if libmpi cannot be loaded: a message on stderr) rank 0 of 1, returns 0. */
int mst_study_mpi_init(int *argc, char ***argv, int *rank, int *size);
/* MPI_Barrier on MPI_COMM_WORLD (nothing without MPI). */
void mst_study_mpi_barrier(void);
/* The maximum of v over the ranks (v without MPI). */
int mst_study_mpi_max(int v);
/* MPI_Finalize (nothing without MPI). */
void mst_study_mpi_finalize(void);

#endif
