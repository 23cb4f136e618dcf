/* mst_deriv_mission.c: the reverse sweep over a recorded mission (mst_deriv_mission.h). */
#include "mst_deriv_mission.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const mst_dms_name[MST_DMS_N] = {"trip_fuel", "range", "landing_fuel", "take_off_mass",
                                             "highest_altitude"};

const char *const mst_dms_design_name[MST_DMS_N_DESIGN] = {
    "initial_fuel", "thrust_setting_2.4", "thrust_setting_2.5", "thrust_setting_2.6", "thrust_setting_2.7",
    "thrust_setting_2.8", "thrust_setting_2.9", "climb_rate_3.2", "end_of_climb_level_2.8", "fuel_ratio_3.1",
    "step_climb_height_3.2", "cruise_length_3.3"};

int mst_dms_design_index(const char (*ids)[16], int n_seg, int idx[MST_DMS_N_DESIGN], char *err, size_t err_len)
{
    static const char *const seg[MST_DMS_N_DESIGN] = {"", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9",
                                                      "3.2", "2.8", "3.1", "3.2", "3.3"};
    static const int field[MST_DMS_N_DESIGN] = {0, 1, 1, 1, 1, 1, 1, 0, 2, 2, 2, 2}; /* c1, c2, end_value */
    idx[0] = MST_MISSION_P_FUEL0;
    for (int v = 1; v < MST_DMS_N_DESIGN; ++v) {
        idx[v] = -1;
        for (int j = 0; j < n_seg && idx[v] < 0; ++j)
            if (strcmp(ids[j], seg[v]) == 0)
                idx[v] = MST_MISSION_P_SEG(j, field[v]);
        if (idx[v] < 0) {
            snprintf(err, err_len, "mission derivatives: the program has no segment %s (design variable %s)", seg[v],
                     mst_dms_design_name[v]);
            return -1;
        }
    }
    return 0;
}

/* The row of the highest altitude (the first where several share it). */
static size_t row_max_altitude(const mst_mission_result *res)
{
    size_t i_max = 0;
    for (size_t i = 1; i < res->n_rows; ++i)
        if (res->rows[i].altitude > res->rows[i_max].altitude)
            i_max = i;
    return i_max;
}

void mst_deriv_mission_values(const mst_mission_result *res, double f[MST_DMS_N])
{
    f[MST_DMS_TRIP_FUEL] = res->trip_fuel;
    f[MST_DMS_RANGE] = res->range;
    f[MST_DMS_LANDING_FUEL] = res->n_rows ? res->rows[res->n_rows - 1].fuel : NAN;
    f[MST_DMS_TOW] = res->mass_start;
    f[MST_DMS_MAX_ALTITUDE] = res->n_rows ? res->rows[row_max_altitude(res)].altitude : NAN;
}

void mst_deriv_mission_free(mst_deriv_mission *d)
{
    if (!d)
        return;
    free(d->d_x);
    memset(d, 0, sizeof *d);
}

/* Adds w * b to the adjoints of the drags in combination k (idx -1: the start step's drag, a function of
 * OEM and initial fuel). bd: n_points x MST_DMS_N; f: the function. */
static void add_combo(const mst_mission_tape *t, const mst_mission_combo *k, double b, double *bd,
                      double bp[MST_DMS_N][MST_MISSION_NP], int f)
{
    for (int i = 0; i < k->n; ++i) {
        double v = k->w[i] * b;
        if (k->idx[i] >= 0) {
            bd[(size_t)k->idx[i] * MST_DMS_N + (size_t)f] += v;
        } else {
            bp[f][MST_MISSION_P_OEM] += v * t->start_drag_per_mass;
            bp[f][MST_MISSION_P_FUEL0] += v * t->start_drag_per_mass;
        }
    }
}

/* Adds w * b to the adjoints of the time nodes in k (bt: n_tau x MST_DMS_N). */
static void add_tcombo(const mst_mission_tcombo *k, double b, double *bt, int f)
{
    for (int i = 0; i < k->n; ++i)
        bt[(size_t)k->idx[i] * MST_DMS_N + (size_t)f] += k->w[i] * b;
}

static int tcombo_ok(const mst_mission_tcombo *k, size_t before)
{
    for (int i = 0; i < k->n; ++i)
        if (k->idx[i] < 0 || (size_t)k->idx[i] >= before)
            return 0;
    return 1;
}

static int combo_ok(const mst_mission_combo *k, size_t before)
{
    for (int i = 0; i < k->n; ++i)
        if (k->idx[i] < -1 || (k->idx[i] >= 0 && (size_t)k->idx[i] >= before))
            return 0;
    return 1;
}

int mst_deriv_mission_reverse(const mst_mission_tape *t, const mst_mission_result *res, mst_deriv_mission *d,
                              char *err, size_t err_len)
{
    memset(d, 0, sizeof *d);
    if (t->n_rows != res->n_rows || t->n_rows < 2 || t->n_z < 2) {
        snprintf(err, err_len, "mission derivatives: the tape (%zu rows) does not belong to the result (%zu rows)",
                 t->n_rows, res->n_rows);
        return -1;
    }
    const size_t nz = (size_t)t->n_z, np = t->n_points, nx = t->n_x;
    double *bz = calloc(nz * MST_MISSION_NZ * MST_DMS_N, sizeof *bz); /* [node][function][component] */
    double *bd = calloc(np ? np * MST_DMS_N : 1, sizeof *bd);          /* [point][function] */
    double *bt = calloc(t->n_tau ? t->n_tau * MST_DMS_N : 1, sizeof *bt); /* [time node][function] */
    d->d_x = calloc(nx ? nx * MST_DMS_N : 1, sizeof *d->d_x);
    if (!bz || !bd || !bt || !d->d_x) {
        free(bz);
        free(bd);
        free(bt);
        mst_deriv_mission_free(d);
        snprintf(err, err_len, "mission derivatives: out of memory (%zu z nodes, %zu points)", nz, np);
        return -1;
    }
    d->n_x = nx;
    d->n_steps = (long)t->n_steps;
    d->n_points = (long)t->n_points;
#define BZ(node, f, c) bz[((size_t)(node) * MST_DMS_N + (size_t)(f)) * MST_MISSION_NZ + (size_t)(c)]
    /* values and seeds */
    const size_t last = res->n_rows - 1;
    const int z_end = t->row_z[last];
    const size_t i_max = row_max_altitude(res);
    mst_deriv_mission_values(res, d->value);
    BZ(z_end, MST_DMS_TRIP_FUEL, 3) = -1.0; /* trip = m_fuel0 - m_f(end) */
    d->d_p[MST_DMS_TRIP_FUEL][MST_MISSION_P_FUEL0] = 1.0;
    BZ(z_end, MST_DMS_RANGE, 0) = 1.0;
    BZ(z_end, MST_DMS_LANDING_FUEL, 3) = 1.0;
    d->d_p[MST_DMS_TOW][MST_MISSION_P_OEM] = 1.0; /* the payload is not a design variable */
    d->d_p[MST_DMS_TOW][MST_MISSION_P_FUEL0] = 1.0;
    BZ(t->row_z[i_max], MST_DMS_MAX_ALTITUDE, 1) = 1.0;

    size_t n_pt_seen = np, n_tau_seen = t->n_tau; /* made before the current op (the tape's consistency) */
    for (size_t k = t->n_ops; k-- > 0;) {
        const int op = t->op[k];
        if (op <= -MST_MISSION_OP_TAU) { /* time node: a switch time, the seg_t0 of its z node */
            const size_t q = (size_t)(-op - MST_MISSION_OP_TAU);
            if (q + 1 != n_tau_seen || t->tau_z[q] < 0 || t->tau_z[q] >= t->n_z)
                goto bad;
            n_tau_seen = q;
            for (int f = 0; f < MST_DMS_N; ++f)
                BZ(t->tau_z[q], f, 4) += bt[q * MST_DMS_N + (size_t)f];
        } else if (op >= 0) {
            const mst_mission_tape_step *s = &t->steps[op];
            if (s->z_in < 0 || s->z_in >= s->z_out || s->z_out >= t->n_z || !combo_ok(&s->hold, n_pt_seen) ||
                !tcombo_ok(&s->t_in, n_tau_seen) || !tcombo_ok(&s->t_out, n_tau_seen))
                goto bad;
            for (int f = 0; f < MST_DMS_N; ++f) {
                double b[MST_MISSION_NZ], acc[MST_MISSION_NCOL];
                int any = 0;
                for (int r = 0; r < MST_MISSION_NZ; ++r) {
                    b[r] = BZ(s->z_out, f, r);
                    any |= b[r] != 0.0;
                }
                if (!any)
                    continue;
                for (int c = 0; c < MST_MISSION_NCOL; ++c) {
                    double a = 0.0;
                    for (int r = 0; r < MST_MISSION_NZ; ++r)
                        a += s->jac[r][c] * b[r];
                    acc[c] = a;
                }
                for (int c = 0; c < MST_MISSION_NZ; ++c)
                    BZ(s->z_in, f, c) += acc[c];
                add_combo(t, &s->hold, acc[MST_MISSION_NZ], bd, d->d_p, f);
                for (int q = 0; q < MST_MISSION_NP; ++q)
                    d->d_p[f][q] += acc[MST_MISSION_NZ + 1 + q];
                /* the step's times: d z_out / d t_out = rate, d z_out / d t_in = e_t0 - J e_t0 - rate */
                double b_out = 0.0;
                for (int r = 0; r < MST_MISSION_NZ; ++r)
                    b_out += s->rate[r] * b[r];
                add_tcombo(&s->t_out, b_out, bt, f);
                add_tcombo(&s->t_in, b[4] - acc[4] - b_out, bt, f);
            }
        } else {
            const size_t i = (size_t)(-op - 1);
            const mst_mission_tape_point *p = &t->points[i];
            if (i + 1 != n_pt_seen || p->z < 0 || p->z >= t->n_z || (!p->converged && !combo_ok(&p->guess, i)))
                goto bad;
            for (int g = 0; g < p->n_gt; ++g)
                if (p->gt_idx[g] < 0 || (size_t)p->gt_idx[g] >= n_tau_seen)
                    goto bad;
            n_pt_seen = i;
            for (int f = 0; f < MST_DMS_N; ++f) {
                double s = bd[i * MST_DMS_N + (size_t)f];
                if (s == 0.0)
                    continue;
                if (p->converged)
                    s /= 1.0 - p->a_u; /* the fixed point D = A(q(z, D, P), x) */
                else {
                    add_combo(t, &p->guess, s * p->a_u, bd, d->d_p, f);
                    for (int g = 0; g < p->n_gt; ++g)
                        bt[(size_t)p->gt_idx[g] * MST_DMS_N + (size_t)f] += s * p->a_u * p->gt_w[g];
                }
                for (int c = 0; c < MST_MISSION_NZ; ++c)
                    BZ(p->z, f, c) += s * p->a_z[c];
                for (int q = 0; q < MST_MISSION_NP; ++q)
                    d->d_p[f][q] += s * p->a_p[q];
                if (nx > 0) {
                    const double *ax = t->a_x + i * nx;
                    double *dx = d->d_x + (size_t)f * nx;
                    for (size_t q = 0; q < nx; ++q)
                        dx[q] += s * ax[q];
                }
            }
        }
    }
    /* the state before the first step: its fuel is the initial fuel (Mission.fmu's m_f column) */
    for (int f = 0; f < MST_DMS_N; ++f)
        d->d_p[f][MST_MISSION_P_FUEL0] += BZ(0, f, 3);
#undef BZ
    free(bz);
    free(bd);
    free(bt);
    return 0;
bad:
    free(bz);
    free(bd);
    free(bt);
    mst_deriv_mission_free(d);
    snprintf(err, err_len, "mission derivatives: the tape is inconsistent (a node used before it was made)");
    return -1;
}
