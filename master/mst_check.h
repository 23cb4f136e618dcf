/* mst_check.h: the FMI 2.0 rules an XSD cannot express, checked on a parsed model description and on a loaded FMU.
 *
 * Each problem is passed to `report` as (where, rule): `where` is the variable name (or the element or
 * function concerned), `rule` says which rule is broken and the values involved. The CLI prints them as
 * "<file>: <where>: <rule>". Both functions return the number of problems found (0: all rules hold).
 */
#ifndef MST_CHECK_H
#define MST_CHECK_H

#include <stddef.h>

#include "mst_fmu.h"
#include "mst_md.h"

typedef void (*mst_check_report)(void *user, const char *where, const char *rule);

/* Rules of the description alone (causality/variability/initial table, start values, types, names,
 * value references and aliases, units, structured names, ModelStructure, CoSimulation, min/start/max). */
size_t mst_check_md(const mst_md *md, mst_check_report report, void *user);

/* Rules of the binary: every fmi2 function exported, fmi2GetTypesPlatform "default", fmi2GetVersion "2.0",
 * and a simulation with default start values (instantiate, setup with the DefaultExperiment's stopTime,
 * initialise, steps of the default step size, every output finite after every step, terminate): the whole
 * DefaultExperiment when n_steps <= 0, else its first n_steps steps. `f` comes from mst_fmu_load_lenient and
 * must not be instantiated yet; the caller frees it. */
size_t mst_check_binary(mst_fmu *f, int n_steps, mst_check_report report, void *user);

/* 1 if `name` follows variableNamingConvention="structured" (FMI 2.0 section 2.2.9), else 0. */
int mst_check_structured_name(const char *name);

#endif
