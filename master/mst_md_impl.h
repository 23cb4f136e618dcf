/* mst_md_impl.h: private extension of mst_md (type definitions, presence flags) for the parser and checker.
 *
 * mst_md_parse allocates an mst_md_impl whose first member is the public mst_md, so a const mst_md *
 * from mst_md_parse converts to its mst_md_impl with mst_md_impl_of. Never use it on an mst_md that
 * did not come from mst_md_parse.
 */
#ifndef MST_MD_IMPL_H
#define MST_MD_IMPL_H

#include "mst_md.h"

typedef struct mst_md_type_def {
    char *name;
    int type;           /* mst_type, or -1 if the SimpleType has no known type element */
    char *unit;         /* may be NULL */
    char *display_unit; /* may be NULL */
    int line;
} mst_md_type_def;

/* A name and the position of its owner (variable, unit or type definition), sorted by (name, position):
 * lookups by name are binary searches, so parsing and checking stay O(n log n) in the variable count. */
typedef struct mst_md_name_ix {
    const char *name;
    size_t i;
} mst_md_name_ix;

typedef struct mst_md_impl {
    mst_md md; /* first member: the public part */
    mst_md_type_def *type_defs;
    size_t n_type_defs;
    int has_model_structure;
    mst_md_name_ix *var_ix, *unit_ix, *type_ix; /* sorted; entries with a NULL name are left out */
    size_t n_var_ix, n_unit_ix, n_type_ix;
    size_t *var_first;  /* per variable: the first variable with its name (itself when unique) */
    size_t *unit_first; /* per unit: the first unit with its name */
    size_t *type_first; /* per type definition: the first one with its name */
    size_t *alias_base; /* per variable: the first variable of its value-reference space with its vr */
} mst_md_impl;

const mst_md_impl *mst_md_impl_of(const mst_md *md);

/* Position of the first entry named name in a sorted index, or -1. */
long mst_md_ix_find(const mst_md_name_ix *ix, size_t n, const char *name);

/* The value-reference space of a type: an Enumeration is accessed with fmi2Get/SetInteger. */
int mst_md_vr_space(mst_type t);
/* The FMI 2.0 default of `initial` for a causality x variability pair; MST_INITIAL_NONE where the
 * standard allows no initial (input, independent) or forbids the combination. */
mst_initial mst_md_default_initial(mst_causality c, mst_variability v);

#endif
