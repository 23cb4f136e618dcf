/* mst_mission_out.c: CSV, summary and SVG profile of a coupled mission, written atomically into a folder. */
#include <stdio.h>

#include "mst_mission_out.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MST_RAD2DEG 57.29577951308232
#define MST_M2FT (1.0 / 0.3048)

/* a CSV number: empty for NAN (the end row has no analysis) */
static void num(FILE *f, double v, const char *fmt)
{
    if (isfinite(v))
        fprintf(f, fmt, v);
}

static int write_history(FILE *f, const mst_mission_result *res)
{
    fprintf(f, "time_s,distance_m,altitude_m,mach,tas_m_s,mass_kg,fuel_kg,drag_N,thrust_loss_N,l_over_d,alpha_deg,"
               "delta_e_deg,thrust_N,fuel_flow_kg_s,gamma_deg,segment\n");
    for (size_t i = 0; i < res->n_rows; ++i) {
        const mst_mission_row *r = &res->rows[i];
        const double drag = r->drag - r->thrust_loss; /* aerodynamic: the row holds Mission's drag input */
        fprintf(f, "%.6f,%.4f,%.4f,%.6f,%.6f,%.5f,%.5f,", r->time, r->distance, r->altitude, r->mach, r->tas, r->mass,
                r->fuel);
        num(f, drag, "%.4f");
        fputc(',', f);
        num(f, r->thrust_loss, "%.4f");
        fputc(',', f);
        num(f, r->lift / drag, "%.6f");
        fputc(',', f);
        num(f, r->alpha * MST_RAD2DEG, "%.6f");
        fputc(',', f);
        num(f, r->delta_e * MST_RAD2DEG, "%.6f");
        fprintf(f, ",%.4f,%.7f,%.6f,%s\n", r->thrust, r->fuel_flow, r->gamma * MST_RAD2DEG,
                r->segment >= 1 && r->segment <= res->n_seg ? res->seg[r->segment - 1].id : "?");
    }
    return ferror(f) ? -1 : 0;
}

static int write_segments(FILE *f, const mst_mission_result *res)
{
    fprintf(f, "id,time_s,distance_m,fuel_kg\n");
    for (int j = 0; j < res->n_seg; ++j)
        fprintf(f, "%s,%.4f,%.4f,%.5f\n", res->seg[j].id, res->seg[j].time, res->seg[j].distance, res->seg[j].fuel);
    return ferror(f) ? -1 : 0;
}

static int write_samples(FILE *f, const mst_mission_report *r, int k)
{
    const mst_mission_breguet *b = &r->breguet[k];
    fprintf(f, "# %d sample points over the cruise window [%.3f, %.3f] s; Breguet range %.3f m (V %.4f m/s, "
               "L/D %.5f, TSFC %.6e kg/(N s), m1 %.3f kg, m2 %.3f kg); sum D dt %.6e N s, sum L/D dt %.6e s\n",
            b->n, b->t_a, b->t_b, b->range, b->v, b->ld, b->tsfc, b->m1, b->m2, b->psi_drag, b->psi_ld);
    fprintf(f, "t_s,dt_s,segment,mass_kg,fuel_kg,altitude_m,mach,tas_m_s,drag_N,lift_N,l_over_d,tsfc_kg_N_s,"
               "alpha_deg,delta_e_deg\n");
    for (int i = 0; i < b->n; ++i) {
        const mst_mission_sample *s = &r->samples[k][i];
        fprintf(f, "%.4f,%.4f,%s,%.4f,%.4f,%.4f,%.6f,%.5f,%.4f,%.4f,%.6f,%.6e,%.6f,%.6f\n", s->t, s->dt,
                s->segment >= 1 && s->segment <= r->res->n_seg ? r->res->seg[s->segment - 1].id : "?", s->mass,
                s->fuel, s->altitude, s->mach, s->tas, s->drag, s->lift, s->ld, s->tsfc, s->alpha * MST_RAD2DEG,
                s->delta_e * MST_RAD2DEG);
    }
    return ferror(f) ? -1 : 0;
}

void mst_mission_print_summary(FILE *out, const mst_mission_report *r)
{
    const mst_mission_result *res = r->res;
    fprintf(out, "coupled mission (%s, %d communication steps of %.2f s, %ld trimmed aeroelastic analyses, "
                 "%ld trim and %ld FSI iterations, %.3f s)\n",
            r->scheme, res->n_steps, res->h, res->n_aero_evals, res->trim_iterations, res->fsi_iterations, r->seconds);
    fprintf(out, "  OEM %.2f kg, payload %.1f kg, initial fuel %.2f kg, minimum landing fuel (reserve) %.1f kg\n",
            res->m_oem, res->m_payload, res->m_fuel0, res->m_reserve);
    if (r->m_tow_limit > 0.0)
        fprintf(out, "  take-off mass %.2f kg: %s the MTOW %.1f kg by %.2f kg\n", res->mass_start,
                res->mass_start <= r->m_tow_limit ? "within" : "ABOVE", r->m_tow_limit,
                fabs(r->m_tow_limit - res->mass_start));
    fprintf(out, "  trip fuel  %.3f kg\n  block time %.2f s (%.0f min)\n  range      %.3f km\n", res->trip_fuel,
            res->block_time, res->block_time / 60.0, res->range / 1000.0);
    double landing_fuel = res->m_fuel0 - res->trip_fuel;
    fprintf(out, "  landing fuel %.2f kg, landing-fuel margin %+.2f kg (%s the minimum landing fuel)\n", landing_fuel,
            landing_fuel - res->m_reserve, landing_fuel >= res->m_reserve ? "above" : "BELOW");
    fprintf(out, "  segment     time [s]  distance [km]   fuel [kg]\n");
    for (int j = 0; j < res->n_seg; ++j)
        fprintf(out, "  %-7s %12.2f %14.3f %11.3f\n", res->seg[j].id, res->seg[j].time, res->seg[j].distance / 1000.0,
                res->seg[j].fuel);
    for (int k = 0; k < r->n_sets; ++k) {
        const mst_mission_breguet *b = &r->breguet[k];
        fprintf(out, "  sample points n = %d (cruise %.0f..%.0f s, dt %.1f s):\n", b->n, b->t_a, b->t_b,
                (b->t_b - b->t_a) / b->n);
        fprintf(out, "      t [s]   drag [N]      L/D   TAS [m/s]  TSFC [lb/(lbf h)]\n");
        for (int i = 0; i < b->n; ++i) {
            const mst_mission_sample *s = &r->samples[k][i];
            /* kg/(N s) to lb/(lbf h): x 9.80665 x 3600 */
            fprintf(out, "  %9.1f %10.2f %8.4f %11.3f %18.5f\n", s->t, s->drag, s->ld, s->tas, s->tsfc * 9.80665 * 3600.0);
        }
        fprintf(out, "    Breguet range %.3f km (mean V %.3f m/s, L/D %.4f, TSFC %.5f lb/(lbf h); m1 %.1f kg, m2 %.1f kg)\n",
                b->range / 1000.0, b->v, b->ld, b->tsfc * 9.80665 * 3600.0, b->m1, b->m2);
        fprintf(out, "    sum D dt %.6e N s, sum L/D dt %.6e s\n", b->psi_drag, b->psi_ld);
    }
    if (r->convergence_text)
        fputs(r->convergence_text, out);
}

/* ---- the profile picture: two panels over distance (altitude in ft, Mach) ---- */

static void svg_panel(FILE *f, const mst_mission_result *res, int which, double y0, double hgt, const char *label)
{
    const double x0 = 70.0, w = 640.0;
    double xmax = res->rows[res->n_rows - 1].distance / 1000.0, ymax = 0.0;
    for (size_t i = 0; i < res->n_rows; ++i) {
        double v = which ? res->rows[i].mach : res->rows[i].altitude * MST_M2FT;
        if (v > ymax)
            ymax = v;
    }
    /* round the axis up to a tidy value */
    double step = which ? 0.2 : 10000.0;
    ymax = ceil(ymax / step + 1e-9) * step;
    if (!(xmax > 0.0))
        xmax = 1.0;
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#444\"/>\n", x0, y0, w,
            hgt);
    for (double v = 0.0; v <= ymax + 1e-9; v += step) {
        double y = y0 + hgt - v / ymax * hgt;
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", x0, y, x0 + w, y);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"end\">%g</text>\n", x0 - 4, y + 4, v);
    }
    double xstep = xmax > 2000 ? 500.0 : xmax > 400 ? 100.0 : xmax > 40 ? 10.0 : 1.0;
    for (double v = 0.0; v <= xmax + 1e-9; v += xstep) {
        double x = x0 + v / xmax * w;
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", x, y0, x, y0 + hgt);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">%g</text>\n", x, y0 + hgt + 14,
                v);
    }
    fprintf(f, "<text x=\"16\" y=\"%.1f\" font-size=\"12\" transform=\"rotate(-90 16 %.1f)\" text-anchor=\"middle\">%s"
               "</text>\n",
            y0 + hgt / 2, y0 + hgt / 2, label);
    fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"", which ? "#c0392b" : "#1f5fa8");
    for (size_t i = 0; i < res->n_rows; ++i) {
        double v = which ? res->rows[i].mach : res->rows[i].altitude * MST_M2FT;
        fprintf(f, "%.2f,%.2f ", x0 + res->rows[i].distance / 1000.0 / xmax * w, y0 + hgt - v / ymax * hgt);
    }
    fprintf(f, "\"/>\n");
}

static int write_svg(FILE *f, const mst_mission_report *r)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"740\" "
               "height=\"520\" font-family=\"sans-serif\">\n<rect width=\"740\" height=\"520\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"390\" y=\"22\" font-size=\"14\" text-anchor=\"middle\">Coupled mission (%s, %d steps): trip "
               "fuel %.1f kg, range %.1f km</text>\n",
            r->scheme, r->res->n_steps, r->res->trip_fuel, r->res->range / 1000.0);
    svg_panel(f, r->res, 0, 40.0, 190.0, "altitude [ft]");
    svg_panel(f, r->res, 1, 270.0, 190.0, "Mach");
    fprintf(f, "<text x=\"390\" y=\"505\" font-size=\"12\" text-anchor=\"middle\">distance [km]</text>\n</svg>\n");
    return ferror(f) ? -1 : 0;
}

/* ---- the result folder (mst_result_dir) ---- */

typedef int (*writer_fn)(FILE *f, const mst_mission_report *r, int k);

static int w_history(FILE *f, const mst_mission_report *r, int k) { (void)k; return write_history(f, r->res); }
static int w_segments(FILE *f, const mst_mission_report *r, int k) { (void)k; return write_segments(f, r->res); }
static int w_svg(FILE *f, const mst_mission_report *r, int k) { (void)k; return write_svg(f, r); }
static int w_summary(FILE *f, const mst_mission_report *r, int k)
{
    (void)k;
    mst_mission_print_summary(f, r);
    return ferror(f) ? -1 : 0;
}
static int w_conv(FILE *f, const mst_mission_report *r, int k)
{
    (void)k;
    fputs(r->convergence_csv, f);
    return ferror(f) ? -1 : 0;
}

static int w_conv_deriv(FILE *f, const mst_mission_report *r, int k)
{
    (void)k;
    fputs(r->convergence_deriv_csv, f);
    return ferror(f) ? -1 : 0;
}

static int write_one(const mst_result_dir *out, const char *name, writer_fn w, const mst_mission_report *r, int k,
                     char *err, size_t err_len)
{
    char path[4200];
    if (mst_result_file_path(out, name, path, sizeof path)) {
        snprintf(err, err_len, "mission: output path too long for %s", name);
        return -1;
    }
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, err_len, "mission: cannot create %s: %s", path, strerror(errno));
        return -1;
    }
    int rc = w(f, r, k);
    if (fclose(f) != 0 || rc != 0) {
        snprintf(err, err_len, "mission: writing %s failed", path);
        return -1;
    }
    return 0;
}

int mst_mission_write(mst_result_dir **out, const mst_mission_report *r, char *err, size_t err_len)
{
    if (!r->res || r->res->n_rows < 2) {
        snprintf(err, err_len, "mission: no result to write");
        mst_result_abort(out);
        return -1;
    }
    int rc = write_one(*out, "history.csv", w_history, r, 0, err, err_len);
    if (rc == 0)
        rc = write_one(*out, "segments.csv", w_segments, r, 0, err, err_len);
    for (int k = 0; k < r->n_sets && rc == 0; ++k) {
        char name[64];
        snprintf(name, sizeof name, "samples_n%d.csv", r->n[k]);
        rc = write_one(*out, name, write_samples, r, k, err, err_len);
    }
    if (rc == 0 && r->convergence_csv)
        rc = write_one(*out, "convergence.csv", w_conv, r, 0, err, err_len);
    if (rc == 0 && r->convergence_deriv_csv)
        rc = write_one(*out, "convergence_derivatives.csv", w_conv_deriv, r, 0, err, err_len);
    if (rc == 0)
        rc = write_one(*out, "profile.svg", w_svg, r, 0, err, err_len);
    if (rc == 0)
        rc = write_one(*out, "summary.txt", w_summary, r, 0, err, err_len);
    if (rc != 0) {
        mst_result_abort(out);
        return -1;
    }
    return mst_result_commit(out, err, err_len);
}
