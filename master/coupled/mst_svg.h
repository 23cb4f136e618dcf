/* mst_svg.h: a very small SVG line-plot writer (no dependency): stacked panels sharing one x axis.
 *
 * Each panel has its own y axis (label, automatic "nice" ticks) and any number of series (polylines with
 * a legend entry). Ownership: nothing is kept; the arrays are read during the call.
 */
#ifndef MST_SVG_H
#define MST_SVG_H

#include <stddef.h>

typedef struct mst_svg_series {
    const double *x, *y;
    size_t n;
    const char *label;   /* legend text, may be NULL */
} mst_svg_series;

typedef struct mst_svg_panel {
    const char *ylabel;
    const mst_svg_series *series;
    size_t n_series;
} mst_svg_panel;

/* Writes an SVG file of n_panels stacked panels. Returns 0, or -1 with a message naming the file. */
int mst_svg_write(const char *path, const char *title, const char *xlabel, const mst_svg_panel *panels,
                  size_t n_panels, char *err, size_t err_len);

#endif
