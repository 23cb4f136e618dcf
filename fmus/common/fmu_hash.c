/* fmu_hash.c: FNV-1a 64-bit hash (public-domain algorithm by Fowler, Noll and Vo). */
#include "fmu_hash.h"

uint64_t fmu_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ULL; /* FNV 64-bit prime */
    }
    return h;
}
