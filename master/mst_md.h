/* mst_md.h: an FMI 2.0 modelDescription.xml parsed into plain C data (libxml2 behind it).
 *
 * Everything the importer, the checker (`aerocosim check`) and the master's case validation need.
 * Attributes the file omits keep the FMI 2.0 defaults (causality local, variability continuous, initial
 * as the standard's table gives for the combination: `initial_given` says whether the file wrote it).
 * Ownership: mst_md_parse returns a tree the caller frees with mst_md_free (which sets it to NULL).
 */
#ifndef MST_MD_H
#define MST_MD_H

#include <stddef.h>

typedef enum { MST_REAL, MST_INTEGER, MST_BOOLEAN, MST_STRING, MST_ENUMERATION } mst_type;
typedef enum {
    MST_PARAMETER,
    MST_CALCULATED_PARAMETER,
    MST_INPUT,
    MST_OUTPUT,
    MST_LOCAL,
    MST_INDEPENDENT
} mst_causality;
typedef enum { MST_CONSTANT, MST_FIXED, MST_TUNABLE, MST_DISCRETE, MST_CONTINUOUS } mst_variability;
typedef enum { MST_INITIAL_NONE, MST_EXACT, MST_APPROX, MST_CALCULATED } mst_initial;

typedef struct mst_var {
    char *name;
    char *description;   /* may be NULL */
    unsigned vr;
    mst_type type;
    mst_causality causality;
    mst_variability variability;
    mst_initial initial; /* effective value (given, or the standard's default; NONE where none applies) */
    int initial_given;
    int has_start;
    double start;        /* Real/Integer/Boolean/Enumeration start as double */
    char *start_string;  /* String start, or NULL */
    char *declared_type; /* may be NULL */
    char *unit;          /* may be NULL */
    char *display_unit;  /* may be NULL */
    int has_min, has_max;
    double min, max;
    int line;            /* line in the XML file, for messages */
} mst_var;

typedef struct mst_unknown {
    size_t index;        /* 1-based index into ModelVariables */
    int has_deps;        /* 0: dependencies attribute absent (depends on all knowns) */
    size_t *deps;        /* 1-based indices */
    size_t n_deps;
    int line;
} mst_unknown;

typedef struct mst_display_unit {
    char *name;
    double factor, offset;
} mst_display_unit;

typedef struct mst_unit_def {
    char *name;
    mst_display_unit *display;
    size_t n_display;
} mst_unit_def;

typedef struct mst_md {
    char *fmi_version, *model_name, *guid, *description, *generation_tool, *naming_convention;
    int has_cs;          /* a CoSimulation element is present */
    char *model_identifier;
    int can_handle_variable_step, can_get_set_state, can_serialize_state, provides_dirder;
    int can_not_use_memory_management;
    int has_default_experiment;
    double default_start, default_stop, default_step, default_tolerance;
    int has_default_start, has_default_stop, has_default_step, has_default_tolerance;
    char **log_categories;
    size_t n_log_categories;
    mst_unit_def *units;
    size_t n_units;
    mst_var *vars;
    size_t n_vars;
    mst_unknown *outputs, *derivatives, *initial_unknowns;
    size_t n_outputs, n_derivatives, n_initial_unknowns;
} mst_md;

/* Parses a modelDescription.xml. Returns NULL on a file that is not well-formed or lacks the
 * fmiModelDescription root, with a message in err naming the file, the line and the problem. Refused as
 * well: a path that is not a regular file, any DOCTYPE or entity declaration (FMI descriptions never need
 * one; entities let a small file expand without bound), attributes of type xs:double that do not have
 * its lexical form (0x10, inf, nan). Linear in the size of the description (lookups by name are binary
 * searches in sorted indexes). */
mst_md *mst_md_parse(const char *xml_path, char *err, size_t err_len);
void mst_md_free(mst_md **md);

/* 1 if s has the lexical form of xs:double (XML Schema part 2, 3.2.5.1; white space collapsed). */
int mst_md_xsd_double_lexical(const char *s);

/* Index (0-based) of the first variable with this name, or -1 (a binary search). */
long mst_md_find(const mst_md *md, const char *name);

const char *mst_causality_name(mst_causality c);
const char *mst_variability_name(mst_variability v);
const char *mst_initial_name(mst_initial i);
const char *mst_type_name(mst_type t);

#endif
