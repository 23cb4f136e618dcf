/* mst_study_out.h: the study commands' output folders, written completely or not at all, and the
 * payload-range tables and diagram (CSV, SVG) they share.
 *
 * A folder is written into a temporary sibling and swapped in by mst_result_dir (master/mst_result_dir.h:
 * refuses the case folder and foreign folders, atomic replace, nothing left behind on signals); these
 * wrappers add opening and closing named files inside it.
 */
#ifndef MST_STUDY_OUT_H
#define MST_STUDY_OUT_H

#include <stddef.h>
#include <stdio.h>

#include "mst_payload.h"

typedef struct mst_study_out mst_study_out;

/* Starts a result folder at dir (case_dir: the input folder it must not replace, may be NULL). NULL with
 * err naming dir and why. */
mst_study_out *mst_study_out_begin(const char *dir, const char *case_dir, const char *command, char *err,
                                   size_t err_len);
/* Opens name for writing inside the folder being written (NULL with err). */
FILE *mst_study_out_open(mst_study_out *o, const char *name, char *err, size_t err_len);
/* Closes a stream opened by mst_study_out_open; -1 with err if anything failed writing it. */
int mst_study_out_close(FILE *f, const char *name, char *err, size_t err_len);
/* Swaps the folder in (frees *o); on failure nothing changes at dir. */
int mst_study_out_commit(mst_study_out **o, char *err, size_t err_len);
void mst_study_out_abort(mst_study_out **o);

/* payload_range.csv rows: one per corner plus the zero-range point of the envelope. */
int mst_payload_write_csv(FILE *f, const mst_payload_result *r);
/* The envelope drawn as payload against range at path; several designs may share a diagram (labels[i]
 * each). 0, or -1 with err. */
int mst_payload_write_svg(const char *path, const mst_payload_result *const *r, const char *const *labels, size_t n,
                          char *err, size_t err_len);
/* Path of name inside the folder being written (for writers that take a path). */
int mst_study_out_path(const mst_study_out *o, const char *name, char *path, size_t len);
/* payload_range.csv, payload_range.svg (one envelope labelled label) and summary.txt as the folder dir,
 * complete or not at all. 0, or -1 with err. */
int mst_payload_write_folder(const char *dir, const char *case_dir, const mst_payload_result *r, const char *label,
                             char *err, size_t err_len);
/* Reads payload_range.csv back (the corners and the header's masses). 0, or -1 with err. */
int mst_payload_read_csv(const char *path, mst_payload_result *r, char *err, size_t err_len);
/* The table for people. */
void mst_payload_print(FILE *f, const mst_payload_result *r);

#endif
