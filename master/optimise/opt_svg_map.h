/* opt_svg_map.h: values by structural patch drawn on the wing planform (SVG), one map per quantity.
 *
 * The starboard box from the side of body to the tip in plan view (x aft, y outboard, from the shared
 * planform), element e between stations e and e+1; a map shows either the six skin panels per element
 * split chordwise into thirds (upper skin panels 0..2 or lower 3..5, or their stringer areas) or the two
 * spar webs as strips along the front and rear spar lines. Colour: linear from light (the map's minimum)
 * to dark (its maximum), with the range written beside the map. The study's Figs. 15 to 18 show the same.
 */
#ifndef OPT_SVG_MAP_H
#define OPT_SVG_MAP_H

#include <stddef.h>

typedef enum { OPT_MAP_UPPER, OPT_MAP_LOWER, OPT_MAP_SPARS } opt_map_kind;

typedef struct opt_map {
    const char *title;      /* e.g. "upper skin thickness (mm)" */
    opt_map_kind kind;
    const double *v;        /* UPPER/LOWER: 19 x 3 (element-major, front to rear); SPARS: 19 x 2 (front, rear) */
} opt_map;

/* Writes n maps stacked into one SVG. 0, or -1 with a message naming the file. */
int opt_svg_map_write(const char *path, const char *title, const opt_map *maps, size_t n, char *err, size_t err_len);

/* The five maps of a structural design (Structure's 266 variables x[0..265], SI): upper skin, lower skin and
 * spar web thicknesses (mm), upper and lower stringer areas (mm^2), by patch. 0, or -1 with err (also for
 * another variable layout). */
int opt_svg_design_write(const char *path, const double *xs, int n, char *err, size_t err_len);

#endif
