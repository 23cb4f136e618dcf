/* mst_svg.c: stacked-panel SVG line plots; axes with 1-2-5 ticks, a colour cycle and a legend per panel. */
#include "mst_svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define MST_SVG_W 800.0
#define MST_SVG_PH 300.0  /* panel height */
#define MST_SVG_ML 80.0   /* margins */
#define MST_SVG_MR 160.0
#define MST_SVG_MT 40.0
#define MST_SVG_MB 50.0

static const char *const mst_svg_colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/* Tick step of about n intervals over [lo, hi]: 1, 2 or 5 times a power of ten. */
static double mst_svg_step(double lo, double hi, int n)
{
    double raw = (hi - lo) / n, p = pow(10.0, floor(log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

static void mst_svg_range(const mst_svg_series *s, size_t n, int use_x, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t k = 0; k < n; ++k)
        for (size_t i = 0; i < s[k].n; ++i) {
            const double v = use_x ? s[k].x[i] : s[k].y[i];
            if (!isfinite(v)) continue;
            if (v < *lo) *lo = v;
            if (v > *hi) *hi = v;
        }
    if (!(*lo <= *hi)) *lo = 0, *hi = 1;
    if (*hi - *lo < 1e-12 * (fabs(*lo) + 1)) *lo -= 0.5 * (fabs(*lo) + 1e-3), *hi += 0.5 * (fabs(*hi) + 1e-3);
    const double st = mst_svg_step(*lo, *hi, 6);
    *lo = floor(*lo / st) * st;
    *hi = ceil(*hi / st) * st;
}

static void mst_svg_text(FILE *f, const char *s)
{
    for (; s && *s; ++s) {
        if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '&') fputs("&amp;", f);
        else fputc(*s, f);
    }
}

int mst_svg_write(const char *path, const char *title, const char *xlabel, const mst_svg_panel *panels,
                  size_t n_panels, char *err, size_t err_len)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, err_len, "%s: cannot write: %s", path, strerror(errno));
        return -1;
    }
    const double H = MST_SVG_MT + n_panels * (MST_SVG_PH + MST_SVG_MB);
    const double pw = MST_SVG_W - MST_SVG_ML - MST_SVG_MR;
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" "
               "font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
            MST_SVG_W, H);
    fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"16\" text-anchor=\"middle\">", MST_SVG_W / 2);
    mst_svg_text(f, title);
    fputs("</text>\n", f);
    /* one x range over all panels so they line up */
    double xlo = INFINITY, xhi = -INFINITY;
    for (size_t p = 0; p < n_panels; ++p) {
        double a, b;
        mst_svg_range(panels[p].series, panels[p].n_series, 1, &a, &b);
        xlo = fmin(xlo, a);
        xhi = fmax(xhi, b);
    }
    const double xst = mst_svg_step(xlo, xhi, 8);
    for (size_t p = 0; p < n_panels; ++p) {
        const mst_svg_panel *pn = &panels[p];
        const double top = MST_SVG_MT + p * (MST_SVG_PH + MST_SVG_MB), bot = top + MST_SVG_PH;
        double ylo, yhi;
        mst_svg_range(pn->series, pn->n_series, 0, &ylo, &yhi);
        const double yst = mst_svg_step(ylo, yhi, 6);
#define MST_SX(v) (MST_SVG_ML + ((v) - xlo) / (xhi - xlo) * pw)
#define MST_SY(v) (bot - ((v) - ylo) / (yhi - ylo) * MST_SVG_PH)
        fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"black\"/>\n",
                MST_SVG_ML, top, pw, MST_SVG_PH);
        for (double v = xlo; v <= xhi + 0.5 * xst; v += xst) {
            const double X = MST_SX(v);
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", X, top, X, bot);
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%g</text>\n", X, bot + 16,
                    fabs(v) < 1e-9 * xst ? 0.0 : v);
        }
        for (double v = ylo; v <= yhi + 0.5 * yst; v += yst) {
            const double Y = MST_SY(v);
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", MST_SVG_ML, Y,
                    MST_SVG_ML + pw, Y);
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", MST_SVG_ML - 6, Y + 4,
                    fabs(v) < 1e-9 * yst ? 0.0 : v);
        }
        fprintf(f, "<text transform=\"translate(18,%.1f) rotate(-90)\" text-anchor=\"middle\">", (top + bot) / 2);
        mst_svg_text(f, pn->ylabel);
        fputs("</text>\n", f);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", MST_SVG_ML + pw / 2, bot + 36);
        mst_svg_text(f, xlabel);
        fputs("</text>\n", f);
        for (size_t k = 0; k < pn->n_series; ++k) {
            const mst_svg_series *s = &pn->series[k];
            const char *col = mst_svg_colours[k % (sizeof mst_svg_colours / sizeof *mst_svg_colours)];
            fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"", col);
            for (size_t i = 0; i < s->n; ++i)
                if (isfinite(s->x[i]) && isfinite(s->y[i])) fprintf(f, "%.2f,%.2f ", MST_SX(s->x[i]), MST_SY(s->y[i]));
            fputs("\"/>\n", f);
            if (s->label) {
                const double ly = top + 14 + 16 * k;
                fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
                        MST_SVG_ML + pw + 10, ly - 4, MST_SVG_ML + pw + 30, ly - 4, col);
                fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">", MST_SVG_ML + pw + 34, ly);
                mst_svg_text(f, s->label);
                fputs("</text>\n", f);
            }
        }
#undef MST_SX
#undef MST_SY
    }
    fputs("</svg>\n", f);
    if (fclose(f) != 0) {
        snprintf(err, err_len, "%s: write failed", path);
        return -1;
    }
    return 0;
}
