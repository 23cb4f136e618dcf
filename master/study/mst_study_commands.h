/* mst_study_commands.h: the study's subcommands of `aerocosim`: payload-range and study.
 *
 * Each takes its own argv (argv[0] = the command name). Exit status: 0 success, 1 failure (message on
 * stderr), 2 usage error. Results go to a folder written completely or not at all; progress on stderr.
 */
#ifndef MST_STUDY_COMMANDS_H
#define MST_STUDY_COMMANDS_H

/* aerocosim payload-range <case dir> [--design FILE] [--out DIR] [--scheme S] [--steps N] [--fmu-dir DIR] */
int mst_cmd_payload_range(int argc, char **argv);
void mst_cmd_payload_range_help(void);

/* aerocosim study <case dir> [--out DIR] [--jobs N] [--resume] [--objectives LIST] [--max-iter N] ... */
int mst_cmd_study(int argc, char **argv);
void mst_cmd_study_help(void);

/* aerocosim study-design <case dir> --out DIR [--design FILE] [--label L]: one design of a study (the
 * study's worker: OWE, load-case criteria, 2.5 g span shape, fixed-profile mission). */
int mst_cmd_study_design(int argc, char **argv);
void mst_cmd_study_design_help(void);

#endif
