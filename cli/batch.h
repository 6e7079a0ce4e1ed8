/* fmatrix --batch: many pairs, one JSON line each, in the order of the
 * list, estimated on several threads. */
#ifndef FM_CLI_BATCH_H
#define FM_CLI_BATCH_H

#include "fmatrix.h"

/* Reads the list at path ("-": standard input), one pair a line: a matches
 * file, then optionally estimator options (--NAME VALUE or --NAME=VALUE)
 * that override those of base for that pair; blank lines and lines that
 * start with '#' are skipped. Prints one JSON line per pair, in list
 * order: {"file": ..., "exit_status": 0, then the fields of --json} or
 * {"file": ..., "exit_status": CODE, "error": ...} for a pair that failed
 * (CODE as fmatrix's: 1 estimation, 2 options, 3 input). The pairs are
 * estimated on base's option threads (0: every core), each on one thread.
 * given flags the options set on the command line (for the check that the
 * method reads them). A progress line goes to standard error when it is a
 * terminal. Returns the exit status: the largest of the pairs', 3 for an
 * unreadable list, 4 when standard output fails. */
int batch_run(const char *prog, const char *path, const fm_estimator *base,
              const unsigned char *given);

#endif /* FM_CLI_BATCH_H */
