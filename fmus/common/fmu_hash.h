/* fmu_hash.h: FNV-1a 64-bit hashing, used for the GUID of a variable table and the FMU-state checksum. */
#ifndef FMU_HASH_H
#define FMU_HASH_H

#include <stddef.h>
#include <stdint.h>

#define FMU_FNV_BASIS 14695981039346656037ULL /* FNV-1a 64 offset basis (Fowler, Noll, Vo) */

/* Continues the hash `h` over `n` bytes; start with FMU_FNV_BASIS. */
uint64_t fmu_fnv1a(uint64_t h, const void *data, size_t n);

#endif
