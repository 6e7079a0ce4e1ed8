/* A result as JSON: the fields of fm_result_report(). */
#ifndef FM_CLI_JSON_REPORT_H
#define FM_CLI_JSON_REPORT_H

#include <stdio.h>

#include "fmatrix.h"

/* Writes the report of r as one JSON object, without a final newline:
 * each field of the top level on its own line (one_line 0), or all on one
 * line (one_line 1). Non-finite numbers are written as null. Returns 0
 * when out of memory (nothing written). */
int cli_json_report(FILE *out, const fm_result *r, int one_line);
/* The same, with extra(out, context) writing the last top-level member
 * ("name": value, no separator) before the object closes. */
typedef void (*cli_json_extra)(FILE *out, void *context);
int cli_json_report_extra(FILE *out, const fm_result *r, int one_line,
                          cli_json_extra extra, void *context);

#endif /* FM_CLI_JSON_REPORT_H */
