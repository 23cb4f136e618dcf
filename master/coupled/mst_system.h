/* mst_system.h: the four units of a case loaded, parameterised and connected, ready for analyses.
 *
 * mst_system_open loads each FMU of the case (from fmu_dir, default the build's fmus/ directory),
 * checks every connection and parameter against the FMUs' model descriptions (existing variable, right
 * causality: output -> input, parameter value inside its declared min/max: each a clear error naming the
 * case file, the entry and the value), instantiates, applies the parameters and initialises. Connections
 * are applied by mst_system_transfer (copy every connected output to its input). Ownership: the caller
 * owns the system (mst_system_close frees the FMUs and sets the pointer to NULL); units returned by
 * mst_system_unit belong to the system.
 */
#ifndef MST_SYSTEM_H
#define MST_SYSTEM_H

#include <stddef.h>

#include "mst_case.h"
#include "mst_fmu.h"

typedef struct mst_system mst_system;

mst_system *mst_system_open(const mst_case *c, const char *fmu_dir, const mst_callbacks *cb, char *err,
                            size_t err_len);
void mst_system_close(mst_system **s);

/* The unit playing a role (MST_ROLE_*), or NULL if the case has none. */
mst_fmu *mst_system_unit(mst_system *s, const char *role);

/* Copies every connected output of unit `from_role` to its connected inputs. Returns an fmi2Status. */
int mst_system_transfer(mst_system *s, const char *from_role);

/* ---- Added (declarations only): ---- */
/* The case the system was opened from (not owned). */
const mst_case *mst_system_case(const mst_system *s);
/* Value reference of a variable of a role's unit by name; 0, or -1 if the role or the name is unknown. */
int mst_system_vr(const mst_system *s, const char *role, const char *name, unsigned *vr);

/* Like mst_system_transfer, but only the connections from unit `from_role` to unit `to_role`. */
int mst_system_transfer_to(mst_system *s, const char *from_role, const char *to_role);

/* One cache another layer keeps with the system (the Newton point's factor, master/deriv): NULL until set;
 * mst_system_close frees it with free_fn. Setting a new one frees the old. */
void *mst_system_cache(const mst_system *s);
void mst_system_set_cache(mst_system *s, void *cache, void (*free_fn)(void *));

/* The expanded connections (wildcards resolved), for exporting the system: link i goes from the output
 * *vr_from of role *from_role to the input *vr_to of role *to_role (role strings are static). Returns 0,
 * or -1 if i is out of range. */
size_t mst_system_n_links(const mst_system *s);
int mst_system_link_at(const mst_system *s, size_t i, const char **from_role, unsigned *vr_from,
                       const char **to_role, unsigned *vr_to);

#endif
