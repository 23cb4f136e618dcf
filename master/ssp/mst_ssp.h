/* mst_ssp.h: a case's coupled system as an SSP 1.0 archive (System Structure and Parameterization), and
 * such an archive read back as a case.
 *
 * The archive (validated against the SSP 1.0 XSD, ../shared/ssp-schema, vendored in third_party/):
 *   SystemStructure.ssd    the system: one ssd:Component per role (aero, structure, trim, mission), each
 *                          referencing its FMU in resources/, with a connector for every connected
 *                          variable and every bound parameter; one ssd:Connection per expanded connection
 *                          (wildcards resolved); a parameter binding per component to its .ssv file;
 *                          an ssc:Annotation of type "org.aerocosim.master" naming the master's files.
 *   resources/<FMU>.fmu    the four units as built;
 *   resources/<role>.ssv   the case's parameter values of that role (SI; the case file's source of each
 *                          value as its description), plus Aerodynamics' jig_twist[k] from jig.json;
 *   resources/aerocosim/   what SSP cannot carry: the master algorithm's own data, the case's JSON files
 *                          as they are (settings of the FSI and trim solvers, load cases, the mission
 *                          program, the jig state). Other SSP tools ignore it; our master needs it.
 * Reading it back (every coupled command accepts FILE.ssp in place of a case folder): the FMUs, the
 * connections and the parameter values come from the .ssd and the .ssv files; the rest from
 * resources/aerocosim/case.json. A jig twist edited in the .ssv that disagrees with jig.json is refused
 * (the master applies jig.json).
 */
#ifndef MST_SSP_H
#define MST_SSP_H

#include <stddef.h>

#include "mst_case.h"
#include "mst_system.h"

/* Writes the archive of case c, whose system s is open with the FMUs of fmu_dir, to out_path: complete
 * or not at all (a temporary sibling renamed at the end). Returns 0, or -1 with err. */
int mst_ssp_export(const mst_case *c, mst_system *s, const char *fmu_dir, const char *out_path, char *err,
                   size_t err_len);

/* 1 if path names an SSP archive to read as a case (a regular file whose name ends in ".ssp"). */
int mst_ssp_is_archive(const char *path);

/* Extracts the archive into a fresh private temporary folder and rebuilds a case folder from it.
 * Returns the malloc'd temporary root (the caller removes it with mst_rmtree and frees it), and sets
 * case_dir and fmu_dir (malloc'd, caller frees) to the rebuilt case folder and the folder of the FMUs.
 * NULL on failure with err naming the archive, the file inside it, the element and the value. */
char *mst_ssp_unpack(const char *ssp_path, char **case_dir, char **fmu_dir, char *err, size_t err_len);

#endif
