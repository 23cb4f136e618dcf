/* mst_commands.h: the coupled master's subcommands of `aerocosim` (loads, jig, mission, reserve).
 *
 * Each takes its own argv (argv[0] = the command name). Exit status: 0 success, 1 failure (message on
 * stderr), 2 usage error. Results go to files and a short table on stdout; progress lines on stderr.
 */
#ifndef MST_COMMANDS_H
#define MST_COMMANDS_H

/* aerocosim loads <case dir> [--out DIR] [--fmu-dir DIR]: the case's load cases trimmed and aeroelastic. */
int mst_cmd_loads(int argc, char **argv);
void mst_cmd_loads_help(void);

/* aerocosim jig <case dir> [--fmu-dir DIR]: sets the case's jig twist (writes <case>/jig.json). */
int mst_cmd_jig(int argc, char **argv);
void mst_cmd_jig_help(void);

/* aerocosim mission <case dir> ...: the coupled reference mission (mst_cli_mission.c). */
int mst_cmd_mission(int argc, char **argv);
void mst_cmd_mission_help(void);

/* aerocosim export-ssp <case dir> --out FILE.ssp: the coupled system as an SSP 1.0 archive (master/ssp). */
int mst_cmd_export_ssp(int argc, char **argv);
void mst_cmd_export_ssp_help(void);

/* aerocosim reserve <case dir> [--fmu-dir DIR]: the fixed initial fuel and the default minimum landing
 * fuel of the case's mission (rewrites mission.json's "start"). */
int mst_cmd_reserve(int argc, char **argv);
void mst_cmd_reserve_help(void);

/* aerocosim validate <case dir> [--fmu-dir DIR]: the cruise point and stability against public A320 data. */
int mst_cmd_validate(int argc, char **argv);
void mst_cmd_validate_help(void);

#endif
