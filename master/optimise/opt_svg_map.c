/* opt_svg_map.c: patch values on the planform as filled polygons (plan view, x aft downwards on the page). */
#include "opt_svg_map.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "planform.h"

#define OPT_MAP_W 760.0   /* px, drawing width of one map */
#define OPT_MAP_H 300.0   /* px, height of one map including its title */

/* Chordwise x of the box at span y, chord fraction f of the box width (0 front spar, 1 rear spar). */
static double opt_box_x(const pf_wing *w, double y, double f)
{
    pf_section s;
    pf_wing_at(w, y, &s);
    const double xf = s.x_le + s.front_spar * s.chord, xr = s.x_le + s.rear_spar * s.chord;
    return xf + f * (xr - xf);
}

/* Light grey-blue (t = 0) to dark blue (t = 1). */
static void opt_colour(double t, char *buf, size_t len)
{
    t = fmin(1, fmax(0, t));
    snprintf(buf, len, "rgb(%d,%d,%d)", (int)(235 - 200 * t), (int)(240 - 170 * t), (int)(250 - 110 * t));
}

int opt_svg_map_write(const char *path, const char *title, const opt_map *maps, size_t n, char *err, size_t err_len)
{
    pf_aircraft ac;
    pf_a320(&ac);
    pf_stations st;
    pf_wing_stations(&ac.wing, &st);
    double xmin = 1e30, xmax = -1e30;
    for (int i = 0; i < PF_N_ST; ++i) {
        const double y = st.p[i][1];
        xmin = fmin(xmin, opt_box_x(&ac.wing, y, 0));
        xmax = fmax(xmax, opt_box_x(&ac.wing, y, 1));
    }
    const double span = st.p[PF_N_ST - 1][1] - st.p[0][1];
    const double scale = fmin((OPT_MAP_W - 140) / span, (OPT_MAP_H - 60) / (xmax - xmin)); /* px/m */
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, err_len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" "
               "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
            OPT_MAP_W, 30 + OPT_MAP_H * (double)n);
    fprintf(f, "<text x=\"10\" y=\"20\" font-size=\"15\">%s</text>\n", title);
    for (size_t m = 0; m < n; ++m) {
        const opt_map *mp = &maps[m];
        const int per = mp->kind == OPT_MAP_SPARS ? 2 : 3, nv = (PF_N_ST - 1) * per;
        double vmin = INFINITY, vmax = -INFINITY;
        for (int i = 0; i < nv; ++i) vmin = fmin(vmin, mp->v[i]), vmax = fmax(vmax, mp->v[i]);
        const double oy = 30 + OPT_MAP_H * (double)m; /* top of this map */
        fprintf(f, "<text x=\"10\" y=\"%.1f\" font-size=\"13\">%s: %.4g (light) .. %.4g (dark)</text>\n", oy + 18,
                mp->title, vmin, vmax);
        for (int e = 0; e + 1 < PF_N_ST; ++e)
            for (int p = 0; p < per; ++p) {
                /* chordwise band of the patch as fractions of the box width */
                double f0, f1;
                if (mp->kind == OPT_MAP_SPARS) {
                    f0 = p == 0 ? 0.0 : 0.9;
                    f1 = p == 0 ? 0.1 : 1.0;
                } else {
                    f0 = p / 3.0;
                    f1 = (p + 1) / 3.0;
                }
                const double ya = st.p[e][1], yb = st.p[e + 1][1];
                const double px[4] = {ya, yb, yb, ya};
                const double pxx[4] = {opt_box_x(&ac.wing, ya, f0), opt_box_x(&ac.wing, yb, f0),
                                       opt_box_x(&ac.wing, yb, f1), opt_box_x(&ac.wing, ya, f1)};
                const double val = mp->v[e * per + p];
                char col[40];
                opt_colour(vmax > vmin ? (val - vmin) / (vmax - vmin) : 0.5, col, sizeof col);
                fprintf(f, "<polygon fill=\"%s\" stroke=\"#666\" stroke-width=\"0.5\" points=\"", col);
                for (int q = 0; q < 4; ++q)
                    fprintf(f, "%.1f,%.1f ", 20 + (px[q] - st.p[0][1]) * scale, oy + 35 + (pxx[q] - xmin) * scale);
                fprintf(f, "\"><title>element %d patch %d: %.4g</title></polygon>\n", e, p, val);
            }
        fprintf(f, "<text x=\"20\" y=\"%.1f\">side of body y %.2f m</text><text x=\"%.1f\" y=\"%.1f\" "
                   "text-anchor=\"end\">tip y %.2f m</text>\n",
                oy + OPT_MAP_H - 8, st.p[0][1], 20 + span * scale, oy + OPT_MAP_H - 8, st.p[PF_N_ST - 1][1]);
    }
    fprintf(f, "</svg>\n");
    if (fclose(f)) {
        snprintf(err, err_len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int opt_svg_design_write(const char *path, const double *xs, int n, char *err, size_t err_len)
{
    enum { NE = PF_N_ST - 1 };
    if (n != 266) {
        snprintf(err, err_len, "thickness maps need Structure's 266-variable layout (have %d)", n);
        return -1;
    }
    double up[NE * 3], lo[NE * 3], sp[NE * 2], sup[NE * 3], slo[NE * 3];
    for (int e = 0; e < NE; ++e) {
        for (int q = 0; q < 3; ++q) {
            up[e * 3 + q] = 1e3 * xs[e * 6 + q];
            lo[e * 3 + q] = 1e3 * xs[e * 6 + 3 + q];
            sup[e * 3 + q] = 1e6 * xs[152 + e * 6 + q];
            slo[e * 3 + q] = 1e6 * xs[152 + e * 6 + 3 + q];
        }
        sp[e * 2] = 1e3 * xs[114 + 2 * e];
        sp[e * 2 + 1] = 1e3 * xs[114 + 2 * e + 1];
    }
    const opt_map maps[5] = {{"upper skin thickness (mm)", OPT_MAP_UPPER, up},
                             {"lower skin thickness (mm)", OPT_MAP_LOWER, lo},
                             {"spar web thickness (mm), front and rear", OPT_MAP_SPARS, sp},
                             {"upper stringer area (mm^2)", OPT_MAP_UPPER, sup},
                             {"lower stringer area (mm^2)", OPT_MAP_LOWER, slo}};
    return opt_svg_map_write(path, "Design by patch on the planform (starboard box, plan view)", maps, 5, err, err_len);
}
