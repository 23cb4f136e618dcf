/* main.c: the `aerocosim` command line: a small table of subcommands (simulate, check; more to come). */
#include <stdio.h>
#include <string.h>

#include "mst_cli.h"
#include "mst_commands.h"
#include "mst_study_commands.h"
#include "opt_commands.h"

typedef struct mst_command {
    const char *name;
    int (*run)(int argc, char **argv);
    void (*help)(void);
    const char *summary;
} mst_command;

static const mst_command mst_commands[] = {
    {"simulate", mst_cli_simulate, mst_cli_simulate_help, "run one FMI 2.0 Co-Simulation FMU and write a CSV"},
    {"check", mst_cli_check, mst_cli_check_help, "check an FMU (or a modelDescription.xml) against FMI 2.0 rules"},
    {"loads", mst_cmd_loads, mst_cmd_loads_help, "trim the case's load cases aeroelastically; criteria, deflections, SVG"},
    {"jig", mst_cmd_jig, mst_cmd_jig_help, "set the case's jig twist from the target 1 g cruise twist"},
    {"mission", mst_cmd_mission, mst_cmd_mission_help, "the fully coupled mission: trip fuel, block time, range, sample points"},
    {"validate", mst_cmd_validate, mst_cmd_validate_help, "the cruise point, Oswald factor and neutral point against public A320 data"},
    {"reserve", mst_cmd_reserve, mst_cmd_reserve_help, "store the mission's fixed initial fuel and default minimum landing fuel"},
    {"export-ssp", mst_cmd_export_ssp, mst_cmd_export_ssp_help, "the case's coupled system as an SSP 1.0 archive (.ssp)"},
    {"payload-range", mst_cmd_payload_range, mst_cmd_payload_range_help, "the payload-range envelope of a design (three corners, coupled missions)"},
    {"study", mst_cmd_study, mst_cmd_study_help, "every objective optimised, re-flown, compared: tables, figures, report.html"},
    {"study-design", mst_cmd_study_design, mst_cmd_study_design_help, "one design of a study (the study's worker)"},
    {"optimise", opt_cmd_optimise, opt_cmd_optimise_help, "Ipopt over the wing-box design for one of the study's objectives"},
};
static const size_t mst_n_commands = sizeof mst_commands / sizeof mst_commands[0];

static void usage(FILE *out)
{
    fprintf(out, "usage: aerocosim <command> [options]\n\ncommands:\n");
    for (size_t i = 0; i < mst_n_commands; ++i)
        fprintf(out, "  %-14s %s\n", mst_commands[i].name, mst_commands[i].summary);
    fprintf(out, "\n'aerocosim <command> --help' describes a command's options.\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        if (argc > 2)
            for (size_t i = 0; i < mst_n_commands; ++i)
                if (strcmp(argv[2], mst_commands[i].name) == 0) {
                    mst_commands[i].help();
                    return 0;
                }
        usage(stdout);
        return 0;
    }
    for (size_t i = 0; i < mst_n_commands; ++i)
        if (strcmp(argv[1], mst_commands[i].name) == 0)
            return mst_commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "aerocosim: unknown command \"%s\"\n", argv[1]);
    usage(stderr);
    return 2;
}
