/* opt_commands.h: the optimiser's subcommand of `aerocosim` (same conventions as mst_commands.h).
 *
 * Exit status: 0 success, 1 failure (message on stderr), 2 usage error, 130 interrupted (checkpoint
 * written). Progress lines on stderr, the summary on stdout.
 */
#ifndef OPT_COMMANDS_H
#define OPT_COMMANDS_H

/* aerocosim optimise <case dir> --objective ... (opt_cmd.c). */
int opt_cmd_optimise(int argc, char **argv);
void opt_cmd_optimise_help(void);

#endif
