/* mst_cli.h: the subcommands of the `aerocosim` executable; each takes its own argv (argv[0] = command name).
 *
 * Exit status: 0 success, 1 failure (a message on stderr, or the problems found by `check`), 2 usage error.
 */
#ifndef MST_CLI_H
#define MST_CLI_H

int mst_cli_simulate(int argc, char **argv);
void mst_cli_simulate_help(void);
int mst_cli_check(int argc, char **argv);
void mst_cli_check_help(void);

/* The logger the CLI passes to the importer: FMU and importer messages on stderr, prefixed with the
 * instance name and the status; `user` points to an int "verbose" (0: status OK messages are dropped). */
void mst_cli_log(void *user, const char *instance, int status, const char *category, const char *message);

#endif
