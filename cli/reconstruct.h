/* fmatrix --reconstruct: the projective reconstruction of the matches from
 * the estimated F (Appendix A of the review), and its output. */
#ifndef FM_CLI_RECONSTRUCT_H
#define FM_CLI_RECONSTRUCT_H

#include <stdio.h>

#include "fmatrix.h"

typedef struct cli_reconstruction {
  fm_triangulation method;
  double P1[12], P2[12];
  size_t n;
  double *X;            /* n x 4 homogeneous points */
  double *errors;       /* n x 2 reprojection errors, pixels */
  unsigned char *flags; /* n FM_POINT_* bits */
} cli_reconstruction;

/* The canonical cameras of r's F, oriented so that its inliers lie in
 * front of both, and every match x1[i] <-> x2[i] triangulated by method.
 * Returns 1, or 0 after printing the error (about the matches of name). */
int cli_reconstruct(const char *prog, const char *name, const fm_result *r,
                    const double *x1, const double *x2,
                    fm_triangulation method, cli_reconstruction *out);
void cli_reconstruction_free(cli_reconstruction *rec);

/* The "reconstruction" member of fmatrix's JSON (name and value, no
 * separator). */
void cli_reconstruction_json(FILE *out, const cli_reconstruction *rec);
/* Text: the cameras as comment lines, then one line per match
 * "X Y Z W e1 e2 flags". */
void cli_reconstruction_text(FILE *out, const cli_reconstruction *rec);
/* One line of fmatrix --verbose. */
void cli_reconstruction_summary(FILE *out, const cli_reconstruction *rec);

#endif /* FM_CLI_RECONSTRUCT_H */
