/* mst_study_mpi.c: OpenMPI through dlopen/dlsym (RTLD_DEEPBIND), kept apart from MUMPS's MPI stubs. */
#define _GNU_SOURCE /* RTLD_DEEPBIND */
#include "mst_study_mpi.h"

#include <stdio.h>
#include <stdlib.h>

#ifdef MST_MPI_LIBRARY
#include <dlfcn.h>

/* OpenMPI's handles are addresses of these predefined objects (mpi.h: MPI_COMM_WORLD is
 * &ompi_mpi_comm_world, MPI_INT &ompi_mpi_int, MPI_MAX &ompi_mpi_op_max); opaque here. */
typedef void *mpi_handle;

static void *lib = NULL;
static mpi_handle comm_world, type_int, op_max;
static int (*p_barrier)(mpi_handle);
static int (*p_allreduce)(const void *, void *, int, mpi_handle, mpi_handle, mpi_handle);
static int (*p_finalize)(void);

int mst_study_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    *rank = 0;
    *size = 1;
    if (!getenv("OMPI_COMM_WORLD_SIZE"))
        return 0;
    lib = dlopen(MST_MPI_LIBRARY, RTLD_NOW | RTLD_GLOBAL | RTLD_DEEPBIND);
    int (*p_init)(int *, char ***) = NULL;
    int (*p_rank)(mpi_handle, int *) = NULL, (*p_size)(mpi_handle, int *) = NULL;
    if (lib) {
        *(void **)&p_init = dlsym(lib, "MPI_Init");
        *(void **)&p_rank = dlsym(lib, "MPI_Comm_rank");
        *(void **)&p_size = dlsym(lib, "MPI_Comm_size");
        *(void **)&p_barrier = dlsym(lib, "MPI_Barrier");
        *(void **)&p_allreduce = dlsym(lib, "MPI_Allreduce");
        *(void **)&p_finalize = dlsym(lib, "MPI_Finalize");
        comm_world = dlsym(lib, "ompi_mpi_comm_world");
        type_int = dlsym(lib, "ompi_mpi_int");
        op_max = dlsym(lib, "ompi_mpi_op_max");
    }
    if (!lib || !p_init || !p_rank || !p_size || !p_barrier || !p_allreduce || !p_finalize || !comm_world ||
        !type_int || !op_max || p_init(argc, argv) != 0) {
        fprintf(stderr, "study: launched by mpirun, but %s did not load or initialise (%s): running as one rank\n",
                MST_MPI_LIBRARY, lib ? "missing symbols or MPI_Init failed" : dlerror());
        lib = NULL;
        return 0;
    }
    p_rank(comm_world, rank);
    p_size(comm_world, size);
    return 1;
}

void mst_study_mpi_barrier(void)
{
    if (lib)
        p_barrier(comm_world);
}

int mst_study_mpi_max(int v)
{
    int m = v;
    if (lib)
        p_allreduce(&v, &m, 1, type_int, op_max, comm_world);
    return m;
}

void mst_study_mpi_finalize(void)
{
    if (lib)
        p_finalize();
    lib = NULL;
}
#else
int mst_study_mpi_init(int *argc, char ***argv, int *rank, int *size)
{
    (void)argc;
    (void)argv;
    *rank = 0;
    *size = 1;
    if (getenv("OMPI_COMM_WORLD_SIZE"))
        fprintf(stderr, "study: launched by mpirun, but built without MPI: running as one rank\n");
    return 0;
}
void mst_study_mpi_barrier(void) {}
int mst_study_mpi_max(int v) { return v; }
void mst_study_mpi_finalize(void) {}
#endif
