/* mst_cmd_ssp.c: `aerocosim export-ssp CASE --out FILE.ssp`: the case's coupled system as SSP 1.0. */
#include <stdio.h>
#include <string.h>

#include "mst_cmd_common.h"
#include "mst_commands.h"
#include "mst_ssp.h"

void mst_cmd_export_ssp_help(void)
{
    printf("usage: aerocosim export-ssp CASE --out FILE.ssp [--fmu-dir DIR] [--verbose]\n\n"
           "Writes the case's coupled system as an SSP 1.0 archive (System Structure and Parameterization,\n"
           "valid against the SSP 1.0 XSD): SystemStructure.ssd with the four units as components, a connector\n"
           "for every connected variable and bound parameter, every connection of the case (wildcards\n"
           "expanded); the FMUs and one .ssv of parameter values per unit in resources/; and the master's own\n"
           "data, which SSP cannot express (solver settings, load cases, mission program, jig), as the case's\n"
           "JSON files in resources/aerocosim/. Every coupled command (loads, mission, ...) accepts FILE.ssp in\n"
           "place of the case folder with the same results. The archive is written completely or not at all.\n");
}

int mst_cmd_export_ssp(int argc, char **argv)
{
    mst_cmd_opts o;
    int rc = mst_cmd_parse(argc, argv, &o, mst_cmd_export_ssp_help);
    if (rc) return rc;
    size_t n = o.out_dir ? strlen(o.out_dir) : 0;
    if (n < 5 || strcmp(o.out_dir + n - 4, ".ssp") != 0) {
        fprintf(stderr, "aerocosim export-ssp: --out FILE.ssp is required (a file name ending in .ssp)\n");
        return 2;
    }
    mst_case *c = NULL;
    mst_system *s = NULL;
    if (mst_cmd_open(&o, &c, &s)) return 1;
    char err[4096];
    rc = mst_ssp_export(c, s, mst_cmd_fmu_dir(&o), o.out_dir, err, sizeof err);
    if (rc)
        fprintf(stderr, "aerocosim %s\n", err);
    else
        printf("export-ssp: wrote %s (%zu connections)\n", o.out_dir, mst_system_n_links(s));
    mst_system_close(&s);
    mst_case_free(&c);
    return rc ? 1 : 0;
}
