/* mst_mission.c: the coupled mission's stepping (Euler and Heun in the drag coupling, mst_mission.h).
 *
 * Invariants: communication times are t_start + n h from the integer step counter (never accumulated);
 * the drag input of the unit equals the D recorded for the current row when a step starts (Euler) or the
 * trapezoidal mean (Heun corrector); after a Heun predictor the unit is rolled back to the step's start
 * state, which restores its inputs too (an FMU state holds the whole instance).
 */
#include "mst_mission.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_types.h"

enum {
    P_ALT, P_MACH, P_TAS, P_CAS, P_GAMMA, P_ACCEL, P_NZ, P_MASS, P_FUEL, P_THRUST, P_FF, P_DIST, P_TIME, P_TRIP, P_N
};
static const char *const p_name[P_N] = {"altitude", "mach",   "tas",       "cas",      "gamma",
                                        "acceleration", "load_factor", "mass", "fuel",  "thrust",
                                        "fuel_flow", "distance", "mission_time", "trip_fuel"};

typedef struct mst_mission_ctx {
    mst_fmu *f;
    const mst_mission_settings *set;
    mst_mission_aero_fn aero;
    void *aero_user;
    mst_mission_result *res;
    unsigned vr[P_N], vr_drag, vr_seg, vr_fin;
    char *err;
    size_t err_len;
    double slope;      /* latest secant estimate of dA/dD at a point in slope_segment (NAN: none yet) */
    int slope_segment;
    /* recording (set->tape): the unit's current z node, the combination of drags its drag input holds, and
     * the same two saved with the FMU state (a rollback restores them) */
    mst_mission_tape *tape;
    int z_cur, z_saved;
    mst_mission_combo hold, hold_saved;
    mst_mission_tcombo t_cur, t_saved, t_next; /* the unit's time, saved with the state, the next step's end */
    unsigned vr_rate[4]; /* tas, gamma, acceleration, fuel_flow: the state's rate at a step's end */
    double drag_in, drag_saved; /* N, the unit's drag input as last set, and with the saved state */
    unsigned *vr_jac; /* J.<z>.<col>, MST_MISSION_NZ rows of n_jcol */
    int n_jcol;
    unsigned vr_g[6 * 4], vr_dirout[4], vr_dirin[4]; /* G.*, the outputs and inputs of the directional derivatives */
} mst_mission_ctx;

/* Outputs with a point Jacobian G.<output>.<state> (fmus/mission/README.md), against x, h, v, m_f. */
static const char *const g_name[6] = {"mach", "gamma", "acceleration", "load_factor", "thrust", "fuel_flow"};
static const int g_field[6] = {MST_MPT_MACH, MST_MPT_GAMMA, MST_MPT_ACCEL, MST_MPT_NZ, MST_MPT_THRUST, -1};
static const char *const z_name[MST_MISSION_NZ] = {"x", "h", "v", "m_f", "seg_t0", "seg_x0", "seg_h0", "seg_m_f0"};

void mst_mission_settings_default(mst_mission_settings *s)
{
    memset(s, 0, sizeof *s);
    s->scheme = MST_MISSION_EULER;
    s->n_steps = 100;
    s->loop_tol = 1e-9;
    s->loop_max_iter = 10;
    s->split_switches = 1;
}

void mst_mission_result_free(mst_mission_result *res)
{
    if (!res)
        return;
    free(res->rows);
    memset(res, 0, sizeof *res);
}

static int lookup(mst_mission_ctx *c, const char *name, unsigned *vr)
{
    mst_type t;
    if (mst_fmu_vr(c->f, name, vr, &t) != 0) {
        snprintf(c->err, c->err_len, "mission: the Mission unit has no variable \"%s\"", name);
        return -1;
    }
    return 0;
}

/* Reads the unit's flight outputs into row (aero fields untouched). */
static int read_row(mst_mission_ctx *c, mst_mission_row *r, int *finished)
{
    double v[P_N];
    int seg = 0, fin = 0;
    if (mst_fmu_get_real(c->f, c->vr, P_N, v) > fmi2Warning || mst_fmu_get_integer(c->f, &c->vr_seg, 1, &seg) > fmi2Warning ||
        mst_fmu_get_boolean(c->f, &c->vr_fin, 1, &fin) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: reading the Mission unit's outputs failed");
        return -1;
    }
    r->altitude = v[P_ALT];
    r->mach = v[P_MACH];
    r->tas = v[P_TAS];
    r->cas = v[P_CAS];
    r->gamma = v[P_GAMMA];
    r->accel = v[P_ACCEL];
    r->nz = v[P_NZ];
    r->mass = v[P_MASS];
    r->fuel = v[P_FUEL];
    r->thrust = v[P_THRUST];
    r->fuel_flow = v[P_FF];
    r->distance = v[P_DIST];
    r->time = v[P_TIME];
    r->segment = seg;
    if (finished)
        *finished = fin;
    return 0;
}

static int set_drag(mst_mission_ctx *c, double d)
{
    if (mst_fmu_set_real(c->f, &c->vr_drag, 1, &d) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: setting the drag input %g N failed", d);
        return -1;
    }
    c->drag_in = d;
    return 0;
}

/* ---- recording for derivatives ---- */

static mst_mission_combo combo1(int i, double w)
{
    mst_mission_combo k = {1, {i, 0, 0}, {w, 0.0, 0.0}};
    return k;
}

static void *grow(void *p, size_t *cap, size_t n, size_t size)
{
    if (n < *cap)
        return p;
    size_t c = *cap ? 2 * *cap : 256;
    void *q = realloc(p, c * size);
    if (q)
        *cap = c;
    return q;
}

void mst_mission_tape_init(mst_mission_tape *t, mst_mission_aero_deriv_fn deriv, void *deriv_user, size_t n_x)
{
    memset(t, 0, sizeof *t);
    t->deriv = deriv;
    t->deriv_user = deriv_user;
    t->n_x = n_x;
}

void mst_mission_tape_free(mst_mission_tape *t)
{
    if (!t)
        return;
    free(t->steps);
    free(t->points);
    free(t->op);
    free(t->a_x);
    free(t->row_z);
    free(t->row_d);
    free(t->row_t);
    free(t->tau_z);
    mst_mission_tape_init(t, t->deriv, t->deriv_user, t->n_x);
}

static int tape_oom(mst_mission_ctx *c)
{
    snprintf(c->err, c->err_len, "mission: out of memory for the derivative tape");
    return -1;
}

static int tape_op(mst_mission_ctx *c, int op)
{
    mst_mission_tape *t = c->tape;
    int *o = grow(t->op, &t->cap_ops, t->n_ops, sizeof *o);
    if (!o)
        return tape_oom(c);
    t->op = o;
    t->op[t->n_ops++] = op;
    return 0;
}

/* The value of a combination of recorded drags. */
static double combo_value(const mst_mission_tape *t, const mst_mission_combo *k, double start_drag)
{
    double v = 0.0;
    for (int i = 0; i < k->n; ++i)
        v += k->w[i] * (k->idx[i] < 0 ? start_drag : t->points[k->idx[i]].drag);
    return v;
}

/* Records the step just taken from z_cur with the held combination (checked against the drag input: the
 * tape must describe what the unit flew) and its step sensitivities. */
static int tape_step(mst_mission_ctx *c, double t0, double h)
{
    mst_mission_tape *t = c->tape;
    mst_mission_tape_step *s = grow(t->steps, &t->cap_steps, t->n_steps, sizeof *s);
    if (!s)
        return tape_oom(c);
    t->steps = s;
    s = &t->steps[t->n_steps];
    memset(s, 0, sizeof *s);
    const double start_drag = c->res->mass_start * t->start_drag_per_mass;
    const double v = combo_value(t, &c->hold, start_drag);
    if (!(fabs(v - c->drag_in) <= 1e-12 * fabs(c->drag_in) + 1e-12)) {
        snprintf(c->err, c->err_len, "mission: derivative tape out of step at t = %.3f s (held drag %.17g N, tape %.17g N)",
                 t0, c->drag_in, v);
        return -1;
    }
    s->z_in = c->z_cur;
    s->z_out = t->n_z++;
    s->hold = c->hold;
    s->t_in = c->t_cur;
    s->t_out = c->t_next;
    double rv[4];
    int fin = 0;
    if (mst_fmu_get_real(c->f, c->vr_rate, 4, rv) > fmi2Warning || mst_fmu_get_boolean(c->f, &c->vr_fin, 1, &fin) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: reading the state's rate after t = %.3f s failed", t0);
        return -1;
    }
    if (!fin) { /* x' = V cos(gamma), h' = V sin(gamma), V' = acceleration, m_f' = -fuel flow; seg_* constant */
        s->rate[0] = rv[0] * cos(rv[1]);
        s->rate[1] = rv[0] * sin(rv[1]);
        s->rate[2] = rv[2];
        s->rate[3] = -rv[3];
    }
    c->t_cur = c->t_next;
    c->t_next.n = 0;
    double j[MST_MISSION_NZ * (MST_MISSION_NZ + 2 + 3 * MST_MISSION_MAX_SEG)];
    const size_t nj = (size_t)MST_MISSION_NZ * (size_t)c->n_jcol;
    if (mst_fmu_get_real(c->f, c->vr_jac, nj, j) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: reading the step sensitivities after t = %.3f s, h = %.3f s failed", t0, h);
        return -1;
    }
    for (int r = 0; r < MST_MISSION_NZ; ++r) {
        const double *jr = j + (size_t)r * (size_t)c->n_jcol;
        for (int k = 0; k <= MST_MISSION_NZ; ++k) /* z, then drag */
            s->jac[r][k] = jr[k];
        s->jac[r][MST_MISSION_NZ + 1 + MST_MISSION_P_OEM] = jr[MST_MISSION_NZ + 1];
        for (int q = 0; q < t->n_seg; ++q)
            for (int w = 0; w < 3; ++w)
                s->jac[r][MST_MISSION_NZ + 1 + MST_MISSION_P_SEG(q, w)] = jr[MST_MISSION_NZ + 2 + 3 * q + w];
    }
    c->z_cur = s->z_out;
    ++t->n_steps;
    return tape_op(c, (int)t->n_steps - 1);
}

/* Records the analysis just done at the unit's current state (its outputs at drag input u) with the result a:
 * the analysis' partial derivatives through the callback, the outputs' Jacobians from the unit (G.* for the
 * state, directional derivatives for the inputs), chained to dA/dz, dA/du, dA/dP. */
static int tape_point(mst_mission_ctx *c, const mst_mission_point *p, const mst_mission_aero *a, int converged,
                      const mst_mission_combo *guess, const mst_mission_tape_point *gt)
{
    mst_mission_tape *t = c->tape;
    mst_mission_tape_point *pt = grow(t->points, &t->cap_points, t->n_points, sizeof *pt);
    if (!pt)
        return tape_oom(c);
    t->points = pt;
    if (t->n_x > 0 && t->cap_ax < t->cap_points) { /* a_x grows with the points: n_x per point */
        double *ax = realloc(t->a_x, t->cap_points * t->n_x * sizeof *ax);
        if (!ax)
            return tape_oom(c);
        t->a_x = ax;
        t->cap_ax = t->cap_points;
    }
    pt = &t->points[t->n_points];
    memset(pt, 0, sizeof *pt);
    double dq[MST_MPT_N] = {0};
    char msg[1024];
    msg[0] = '\0';
    double *ax = t->n_x > 0 ? t->a_x + t->n_points * t->n_x : NULL;
    if (t->deriv(t->deriv_user, p, a, dq, ax, t->n_x, msg, sizeof msg) != 0) {
        snprintf(c->err, c->err_len, "mission: the analysis' derivative failed at t = %.1f s (segment %d): %s", p->time,
                 p->segment, msg);
        return -1;
    }
    double g[6 * 4];
    if (mst_fmu_get_real(c->f, c->vr_g, 6 * 4, g) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: reading the point Jacobian G.* at t = %.1f s failed", p->time);
        return -1;
    }
    /* the states among the fields: altitude = h, tas = v, fuel = m_f, mass = OEM + payload + m_f */
    pt->a_z[1] = dq[MST_MPT_ALTITUDE];
    pt->a_z[2] = dq[MST_MPT_TAS];
    pt->a_z[3] = dq[MST_MPT_FUEL] + dq[MST_MPT_MASS];
    pt->a_p[MST_MISSION_P_OEM] = dq[MST_MPT_MASS];
    for (int o = 0; o < 6; ++o)
        if (g_field[o] >= 0)
            for (int k = 0; k < 4; ++k)
                pt->a_z[k] += dq[g_field[o]] * g[4 * o + k];
    /* inputs: drag, OEM, the point's segment's c1 and c2, one directional derivative each (gamma, acceleration,
     * load factor, thrust) */
    const int js = p->segment - 1;
    for (int in = 0; in < 4; ++in) {
        if (in >= 2 && (js < 0 || js >= t->n_seg))
            continue;
        unsigned known = in < 2 ? c->vr_dirin[in] : c->vr_dirin[2] + (unsigned)(3 * js + (in - 2));
        double one = 1.0, d[4];
        if (mst_fmu_dirder(c->f, c->vr_dirout, 4, &known, 1, &one, d) > fmi2Warning) {
            snprintf(c->err, c->err_len, "mission: Mission's directional derivative at t = %.1f s failed", p->time);
            return -1;
        }
        double s = dq[MST_MPT_GAMMA] * d[0] + dq[MST_MPT_ACCEL] * d[1] + dq[MST_MPT_NZ] * d[2] +
                   dq[MST_MPT_THRUST] * d[3];
        if (in == 0)
            pt->a_u = s;
        else if (in == 1)
            pt->a_p[MST_MISSION_P_OEM] += s;
        else
            pt->a_p[MST_MISSION_P_SEG(js, in - 2)] += s;
    }
    pt->z = c->z_cur;
    pt->converged = converged;
    if (guess)
        pt->guess = *guess;
    if (gt) {
        pt->n_gt = gt->n_gt;
        memcpy(pt->gt_idx, gt->gt_idx, sizeof pt->gt_idx);
        memcpy(pt->gt_w, gt->gt_w, sizeof pt->gt_w);
    }
    pt->drag = a->drag + a->thrust_loss; /* Mission's drag input (mst_mission_aero) */
    ++t->n_points;
    return tape_op(c, -(int)t->n_points);
}

/* Records a time node: the seg_t0 of the unit's current z node (a switch time; mst_mission_tcombo). */
static int tape_tau(mst_mission_ctx *c, int *k)
{
    mst_mission_tape *t = c->tape;
    int *z = grow(t->tau_z, &t->cap_tau, t->n_tau, sizeof *z);
    if (!z)
        return tape_oom(c);
    t->tau_z = z;
    t->tau_z[t->n_tau] = c->z_cur;
    *k = (int)t->n_tau++;
    return tape_op(c, -(MST_MISSION_OP_TAU + *k));
}

/* a t1 + b t2 of two time combinations (each at most one node here: a switch time). */
static mst_mission_tcombo tc_mix(const mst_mission_tcombo *t1, double a, const mst_mission_tcombo *t2, double b)
{
    mst_mission_tcombo r = {0, {0, 0}, {0.0, 0.0}};
    for (int i = 0; i < t1->n && r.n < 2; ++i) {
        r.idx[r.n] = t1->idx[i];
        r.w[r.n++] = a * t1->w[i];
    }
    for (int i = 0; i < t2->n && r.n < 2; ++i) {
        r.idx[r.n] = t2->idx[i];
        r.w[r.n++] = b * t2->w[i];
    }
    return r;
}

/* The tape's D node of the last row of the history (-1 when not recording). */
static int row_dnode(const mst_mission_ctx *c)
{
    return c->tape && c->tape->n_rows > 0 ? c->tape->row_d[c->tape->n_rows - 1] : -1;
}

/* The D node of the last point recorded at the current z node (-1: none). */
static int dnode_here(const mst_mission_ctx *c)
{
    const mst_mission_tape *t = c->tape;
    for (size_t i = t->n_points; i-- > 0;) {
        if (t->points[i].z == c->z_cur)
            return (int)i;
        if (t->points[i].z < c->z_cur)
            break;
    }
    return -1;
}

static int tape_setup(mst_mission_ctx *c)
{
    mst_mission_tape *t = c->tape;
    double ns = 0.0;
    if (mst_fmu_get_by_name(c->f, "n_seg", &ns) > fmi2Warning || ns < 1 || ns > MST_MISSION_MAX_SEG) {
        snprintf(c->err, c->err_len, "mission: cannot read the Mission unit's n_seg (%g)", ns);
        return -1;
    }
    t->n_seg = (int)ns;
    c->n_jcol = MST_MISSION_NZ + 2 + 3 * t->n_seg;
    c->vr_jac = malloc((size_t)MST_MISSION_NZ * (size_t)c->n_jcol * sizeof *c->vr_jac);
    if (!c->vr_jac)
        return tape_oom(c);
    char name[96], col[48];
    for (int r = 0; r < MST_MISSION_NZ; ++r)
        for (int k = 0; k < c->n_jcol; ++k) {
            if (k < MST_MISSION_NZ)
                snprintf(col, sizeof col, "%s", z_name[k]);
            else if (k == MST_MISSION_NZ)
                snprintf(col, sizeof col, "drag");
            else if (k == MST_MISSION_NZ + 1)
                snprintf(col, sizeof col, "m_oem");
            else {
                int q = k - MST_MISSION_NZ - 2;
                snprintf(col, sizeof col, "seg[%d].%s", q / 3 + 1, q % 3 == 0 ? "c1" : q % 3 == 1 ? "c2" : "end_value");
            }
            snprintf(name, sizeof name, "J.%s.%s", z_name[r], col);
            if (lookup(c, name, &c->vr_jac[r * c->n_jcol + k]) != 0)
                return -1;
        }
    for (int o = 0; o < 6; ++o)
        for (int k = 0; k < 4; ++k) {
            snprintf(name, sizeof name, "G.%s.%s", g_name[o], z_name[k]);
            if (lookup(c, name, &c->vr_g[4 * o + k]) != 0)
                return -1;
        }
    if (lookup(c, "tas", &c->vr_rate[0]) || lookup(c, "gamma", &c->vr_rate[1]) ||
        lookup(c, "acceleration", &c->vr_rate[2]) || lookup(c, "fuel_flow", &c->vr_rate[3]))
        return -1;
    if (lookup(c, "gamma", &c->vr_dirout[0]) || lookup(c, "acceleration", &c->vr_dirout[1]) ||
        lookup(c, "load_factor", &c->vr_dirout[2]) || lookup(c, "thrust", &c->vr_dirout[3]) ||
        lookup(c, "drag", &c->vr_dirin[0]) || lookup(c, "m_oem", &c->vr_dirin[1]) ||
        lookup(c, "seg[1].c1", &c->vr_dirin[2]))
        return -1;
    /* the inputs seg[j].c1, .c2, .end_value follow each other in value-reference order (mission_fmu.c) */
    unsigned v2 = 0;
    if (lookup(c, "seg[2].end_value", &v2) || v2 != c->vr_dirin[2] + 5) {
        snprintf(c->err, c->err_len, "mission: the Mission unit's seg[j] inputs are not in the expected order");
        return -1;
    }
    t->n_z = 1; /* node 0: the state before the first step */
    c->z_cur = 0;
    return 0;
}

static int state_get(mst_mission_ctx *c, mst_fmu_state **sn, double t)
{
    if (mst_fmu_get_state(c->f, sn) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: fmi2GetFMUstate failed at t = %.3f s", t);
        return -1;
    }
    c->z_saved = c->z_cur;
    c->t_saved = c->t_cur;
    c->hold_saved = c->hold;
    c->drag_saved = c->drag_in;
    return 0;
}

static int state_set(mst_mission_ctx *c, mst_fmu_state *sn, double t)
{
    if (mst_fmu_set_state(c->f, sn) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: fmi2SetFMUstate (rollback) failed at t = %.3f s", t);
        return -1;
    }
    c->z_cur = c->z_saved;
    c->t_cur = c->t_saved;
    c->hold = c->hold_saved;
    c->drag_in = c->drag_saved;
    return 0;
}

/* The drag at the current state: the fixed point D = A(outputs(D)) from the guess d0, secant-accelerated
 * (A depends on D only weakly, through thrust and the flight path angle: the plain iteration contracts
 * by that small factor, the secant step removes its linear part). On return the unit's drag input is D
 * and *r holds the outputs at D with the analysis' results. */
static int eval_point_n(mst_mission_ctx *c, double d0, mst_mission_row *r, int predictor,
                        const mst_mission_combo *guess, const mst_mission_tape_point *gt)
{
    double x = d0, x_prev = NAN, y_prev = NAN;
    for (int it = 0; it < c->set->loop_max_iter; ++it) {
        if (set_drag(c, x) != 0 || read_row(c, r, NULL) != 0)
            return -1;
        if (r->segment != c->slope_segment) {
            /* the outputs' dependence on D changes with the segment kind: measure the slope afresh */
            c->slope = NAN;
            c->slope_segment = r->segment;
        }
        mst_mission_point p = {r->time, r->mach,  r->altitude, r->tas,    r->gamma,     r->accel,
                               r->nz,   r->mass,  r->fuel,     r->thrust, r->fuel_flow, r->segment};
        mst_mission_aero a = {NAN, NAN, NAN, NAN, 0.0, 0, 0};
        char msg[2048];
        msg[0] = '\0';
        int rc = c->aero(c->aero_user, &p, &a, msg, sizeof msg);
        ++c->res->n_aero_evals;
        c->res->fsi_iterations += a.fsi_iterations;
        c->res->trim_iterations += a.trim_iterations;
        if (rc != 0 || !isfinite(a.drag) || !isfinite(a.thrust_loss)) {
            snprintf(c->err, c->err_len,
                     "mission: the aerodynamic analysis failed at t = %.1f s (segment %d, altitude %.1f m, Mach %.4f, "
                     "fuel %.1f kg): %s",
                     r->time, r->segment, r->altitude, r->mach, r->fuel,
                     rc != 0 ? msg : "drag or thrust loss is not a finite number");
            return -1;
        }
        const double y = a.drag + a.thrust_loss; /* Mission's drag input (mst_mission_aero) */
        r->drag = y;
        r->thrust_loss = a.thrust_loss;
        r->lift = a.lift;
        r->alpha = a.alpha;
        r->delta_e = a.delta_e;
        if (isfinite(x_prev) && x != x_prev) {
            double sl = (y - y_prev) / (x - x_prev);
            if (fabs(sl) < 0.5)
                c->slope = sl;
        }
        /* error of y against the fixed point: |s / (1 - s)| |y - x| with the contraction s = dA/dD (the
         * latest secant slope, also from earlier points: it changes slowly along the mission) */
        double s_est = isfinite(c->slope) ? fabs(c->slope / (1.0 - c->slope)) : 1.0;
        /* a predictor's drag needs only the scheme's own O(h^2) accuracy: one analysis from the guess (its
         * error is s |guess - D|, with s ~ 3e-3 and an extrapolated guess) */
        if (predictor || s_est * fabs(y - x) <= c->set->loop_tol * fabs(y) || y == x) {
            /* the analysis' derivatives at the outputs it saw (drag input x; the analysis may have moved the
             * unit's drag input: a case can connect the aerodynamic drag to it) */
            if (c->tape && (set_drag(c, x) != 0 || tape_point(c, &p, &a, !predictor, guess, gt) != 0))
                return -1;
            /* hold A's answer; the outputs at it move by at most loop_tol relative */
            if (set_drag(c, y) != 0)
                return -1;
            if (c->tape)
                c->hold = combo1((int)c->tape->n_points - 1, 1.0);
            double keep[5] = {r->drag, r->lift, r->alpha, r->delta_e, r->thrust_loss};
            if (read_row(c, r, NULL) != 0)
                return -1;
            r->drag = keep[0];
            r->lift = keep[1];
            r->alpha = keep[2];
            r->delta_e = keep[3];
            r->thrust_loss = keep[4];
            return 0;
        }
        double x_next = y;
        if (isfinite(c->slope)) /* a contraction: the secant root of y(x) - x */
            x_next = x + (y - x) / (1.0 - c->slope);
        x_prev = x;
        y_prev = y;
        x = x_next;
    }
    snprintf(c->err, c->err_len,
             "mission: drag and Mission outputs did not agree to %g after %d analyses at t = %.1f s (segment %d): "
             "last drag %.6g N",
             c->set->loop_tol, c->set->loop_max_iter, r->time, r->segment, x);
    return -1;
}

static int eval_point(mst_mission_ctx *c, double d0, mst_mission_row *r)
{
    return eval_point_n(c, d0, r, 0, NULL, NULL);
}

/* Adds w times time combination k to the guess's time part gt (at most 6 terms). */
static void gt_add(mst_mission_tape_point *gt, const mst_mission_tcombo *k, double w)
{
    for (int i = 0; i < k->n && gt->n_gt < 6; ++i) {
        gt->gt_idx[gt->n_gt] = k->idx[i];
        gt->gt_w[gt->n_gt++] = w * k->w[i];
    }
}

/* The guess for the next point's drag: linear extrapolation of the last two rows in the same segment (cur is
 * the last row). With a tape, *k receives the guess as a combination of the rows' recorded drags and, when
 * tn (the time combination of t_next) is given, *gt its derivatives w.r.t. the time nodes. */
static double guess_next_t(const mst_mission_ctx *c, const mst_mission_row *cur, double t_next,
                           const mst_mission_tcombo *tn, mst_mission_combo *k, mst_mission_tape_point *gt)
{
    const mst_mission_result *res = c->res;
    const size_t n = res->n_rows;
    *k = combo1(c->tape && n > 0 ? c->tape->row_d[n - 1] : -1, 1.0);
    if (gt)
        gt->n_gt = 0;
    if (n < 2)
        return cur->drag;
    const mst_mission_row *a = &res->rows[n - 2], *b = &res->rows[n - 1];
    if (a->segment != b->segment || !(b->time > a->time))
        return cur->drag;
    const double dt = b->time - a->time, q = (t_next - b->time) / dt, dd = b->drag - a->drag;
    if (c->tape) {
        *k = (mst_mission_combo){2, {c->tape->row_d[n - 1], c->tape->row_d[n - 2], 0}, {1.0 + q, -q, 0.0}};
        if (gt && tn) { /* g = D_b + (D_b - D_a) (t_next - t_b) / (t_b - t_a) */
            gt_add(gt, tn, dd / dt);
            gt_add(gt, &c->tape->row_t[n - 1], -dd * (t_next - a->time) / (dt * dt));
            gt_add(gt, &c->tape->row_t[n - 2], dd * (t_next - b->time) / (dt * dt));
        }
    }
    return b->drag + dd * q;
}

static double guess_next(const mst_mission_ctx *c, const mst_mission_row *cur, double t_next, mst_mission_combo *k)
{
    return guess_next_t(c, cur, t_next, NULL, k, NULL);
}

/* Appends a row to the history (and its z and D nodes to the tape: the unit is at the row's state). */
static int push_row(mst_mission_ctx *c, const mst_mission_row *r)
{
    mst_mission_result *res = c->res;
    if (res->n_rows == res->cap_rows) {
        size_t cap = res->cap_rows ? 2 * res->cap_rows : 256;
        mst_mission_row *p = realloc(res->rows, cap * sizeof *p);
        if (!p)
            return -1;
        res->rows = p;
        res->cap_rows = cap;
    }
    res->rows[res->n_rows++] = *r;
    mst_mission_tape *t = c->tape;
    if (t) {
        if (t->n_rows == t->cap_rows) {
            size_t cap = t->cap_rows ? 2 * t->cap_rows : 256;
            int *z = realloc(t->row_z, cap * sizeof *z);
            if (z)
                t->row_z = z;
            int *d = realloc(t->row_d, cap * sizeof *d);
            if (d)
                t->row_d = d;
            mst_mission_tcombo *tt = realloc(t->row_t, cap * sizeof *tt);
            if (tt)
                t->row_t = tt;
            if (!z || !d || !tt)
                return -1;
            t->cap_rows = cap;
        }
        t->row_t[t->n_rows] = c->t_cur;
        t->row_z[t->n_rows] = c->z_cur;
        t->row_d[t->n_rows] = isfinite(r->drag) ? dnode_here(c) : -1;
        ++t->n_rows;
    }
    return 0;
}

static int do_step(mst_mission_ctx *c, double t, double h)
{
    int st = mst_fmu_do_step(c->f, t, h);
    if (st > fmi2Warning) {
        const char *why = mst_fmu_first_error(c->f);
        snprintf(c->err, c->err_len, "mission: Mission fmi2DoStep(t = %.3f s, h = %.3f s) returned status %d%s%.700s", t,
                 h, st, why[0] ? ": " : "", why);
        return -1;
    }
    return c->tape ? tape_step(c, t, h) : 0;
}

/* Per-segment records and totals from the finished unit. */
static int read_summary(mst_mission_ctx *c)
{
    mst_mission_result *res = c->res;
    double n_seg = 0.0;
    if (mst_fmu_get_by_name(c->f, "n_seg", &n_seg) > fmi2Warning || n_seg < 1 || n_seg > MST_MISSION_MAX_SEG) {
        snprintf(c->err, c->err_len, "mission: cannot read the Mission unit's n_seg (%g)", n_seg);
        return -1;
    }
    res->n_seg = (int)n_seg;
    double t0 = 0.0;
    for (int j = 0; j < res->n_seg; ++j) {
        char name[64];
        double id = 0.0, kind = 0.0, v[3] = {0.0, 0.0, 0.0};
        static const char *const field[3] = {"duration", "distance", "fuel_burnt"};
        snprintf(name, sizeof name, "seg[%d].id", j + 1);
        int st = mst_fmu_get_by_name(c->f, name, &id);
        snprintf(name, sizeof name, "seg[%d].kind", j + 1);
        st |= mst_fmu_get_by_name(c->f, name, &kind);
        for (int k = 0; k < 3; ++k) {
            snprintf(name, sizeof name, "seg[%d].%s", j + 1, field[k]);
            st |= mst_fmu_get_by_name(c->f, name, &v[k]);
        }
        if (st > fmi2Warning) {
            snprintf(c->err, c->err_len, "mission: cannot read the record of segment %d", j + 1);
            return -1;
        }
        mst_mission_segment *s = &res->seg[j];
        snprintf(s->id, sizeof s->id, "%.1f", id);
        s->kind = (int)kind;
        s->time = v[0];
        s->distance = v[1];
        s->fuel = v[2];
        s->t_start = t0;
        t0 += v[0];
        s->t_end = t0;
    }
    return 0;
}

static void quiet_log(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)instance;
    (void)status;
    (void)category;
    (void)message;
}

int mst_mission_estimate_time(mst_fmu *f, const mst_callbacks *cb, double *t_est, char *err, size_t err_len)
{
    mst_callbacks quiet = {quiet_log, NULL, 0};
    mst_fmu *g = mst_fmu_load(mst_fmu_path(f), cb ? cb : &quiet, err, err_len);
    if (!g)
        return -1;
    const mst_md *md = mst_fmu_md(f);
    int rc = -1;
    double max_time = 0.0, v = 0.0, fin = 0.0;
    if (mst_fmu_instantiate(g, "mission_time_estimate") > fmi2Warning || mst_fmu_setup(g, 0.0, 0, 0.0) > fmi2Warning) {
        snprintf(err, err_len, "mission: the time-estimate instance of %s did not instantiate", mst_fmu_path(f));
        goto done;
    }
    /* copy the program: every numeric parameter and input, parameters before initialisation */
    for (size_t i = 0; i < md->n_vars; ++i) {
        const mst_var *x = &md->vars[i];
        if ((x->causality != MST_PARAMETER && x->causality != MST_INPUT) || x->type == MST_STRING ||
            x->variability == MST_CONSTANT)
            continue;
        if (mst_fmu_get_by_name(f, x->name, &v) > fmi2Warning || mst_fmu_set_by_name(g, x->name, v) > fmi2Warning) {
            snprintf(err, err_len, "mission: copying %s to the time-estimate instance failed", x->name);
            goto done;
        }
    }
    if (mst_fmu_set_by_name(g, "use_builtin_polar", 1) > fmi2Warning ||
        mst_fmu_set_by_name(g, "step_sensitivities", 0) > fmi2Warning || mst_fmu_enter_init(g) > fmi2Warning ||
        mst_fmu_exit_init(g) > fmi2Warning || mst_fmu_get_by_name(g, "solver.max_time", &max_time) > fmi2Warning) {
        snprintf(err, err_len, "mission: the time-estimate instance (built-in polar) did not initialise");
        goto done;
    }
    if (mst_fmu_do_step(g, 0.0, max_time) > fmi2Warning || mst_fmu_get_by_name(g, "finished", &fin) > fmi2Warning ||
        fin != 1.0 || mst_fmu_get_by_name(g, "mission_time", t_est) > fmi2Warning || !(*t_est > 0.0)) {
        if (mst_fmu_first_error(g)[0])
            snprintf(err, err_len, "mission: the program flown with the built-in polar (for the step size) failed: %s",
                     mst_fmu_first_error(g));
        else
            snprintf(err, err_len,
                     "mission: the program flown with the built-in polar (for the step size) did not end within %.0f s",
                     max_time);
        goto done;
    }
    rc = 0;
done:
    mst_fmu_free(&g);
    return rc;
}

/* Time spent so far in segment j (1-based) of the unit. */
static int seg_duration(mst_mission_ctx *c, int j, double *d)
{
    char name[48];
    snprintf(name, sizeof name, "seg[%d].duration", j);
    if (mst_fmu_get_by_name(c->f, name, d) > fmi2Warning) {
        snprintf(c->err, c->err_len, "mission: cannot read %s", name);
        return -1;
    }
    return 0;
}

/* One Heun grid step [t, t_end] from *row (its drag evaluated). With split_switches, a predictor that
 * crosses a segment switch at t + h1 is redone to just before it (t + h1 - MST_SWITCH_GAP), corrected there,
 * then an explicit step of 2 MST_SWITCH_GAP crosses the switch, and the rest of the step starts from a
 * drag evaluated after it: the trapezoid never averages across a drag jump (gamma, thrust and the trim
 * change at a switch), which would leave an O(h) error per switch. The corrector's switch time differs
 * from the predictor's by O(h^2), so what the split misses is O(h^2) too. Points inside the step are
 * extra communication points (rows). On return *row is the state at t_end (or the end of the mission). */
#define MST_SWITCH_GAP 1e-3 /* s */
/* The start step's drag per kg of take-off mass: g / (L/D = 17), SPEC.md's cruise L/D (see mst_mission_run) */
#define MST_START_DRAG_PER_MASS (9.80665 / 17.0)
static int heun_interval(mst_mission_ctx *c, double t, double t_end, mst_mission_row *row, int *fin,
                         mst_fmu_state **sn)
{
    double tc = t;
    for (int sub = 0; sub < 4 * MST_MISSION_MAX_SEG; ++sub) {
        if (sub > 0 && push_row(c, row) != 0) {
            snprintf(c->err, c->err_len, "mission: out of memory for the time history");
            return -1;
        }
        double hh = t_end - tc, dur0 = 0.0, dur1 = 0.0;
        const int j = row->segment;
        int split = 0;
        mst_mission_row rp = *row;
        /* the drags as tape nodes (unused without a tape): the row's, the predictors' */
        const int n_row = row_dnode(c);
        int n_mid = n_row, n_end = n_row;
        mst_mission_combo k_guess;
        mst_mission_tape_point gt; /* a predictor guess's time part */
        memset(&gt, 0, sizeof gt);
        if (state_get(c, sn, tc) != 0)
            return -1;
        const mst_mission_tcombo t_c = c->t_cur; /* the step's start (a switch time after a split) */
        mst_mission_tcombo t_full = {0, {0, 0}, {0.0, 0.0}}; /* its end: the grid's t_end unless split */
        c->hold = combo1(n_row, 1.0);
        if ((c->set->split_switches && seg_duration(c, j, &dur0) != 0) || set_drag(c, row->drag) != 0 ||
            do_step(c, tc, hh) != 0 || read_row(c, &rp, fin) != 0)
            return -1;
        /* not at the landing: the step that ends the mission holds what it has (no flight after the end; Mission's
         * landing switch carries no switch-time sensitivity, so a split there would not be differentiable) */
        if (c->set->split_switches && rp.segment != j && !*fin) {
            if (seg_duration(c, j, &dur1) != 0)
                return -1;
            double h1 = dur1 - dur0; /* time left in segment j at tc along the predictor */
            if (h1 > 2.0 * MST_SWITCH_GAP && h1 < hh - 2.0 * MST_SWITCH_GAP) {
                if (c->tape) {
                    /* the switch time as a time node: the same predictor to just after the switch (it is then
                     * the new segment's seg_t0, whose step sensitivities carry its derivatives) */
                    mst_mission_row rs = *row;
                    int k = 0, fs = 0;
                    if (state_set(c, *sn, tc) != 0)
                        return -1;
                    c->hold = combo1(n_row, 1.0);
                    if (set_drag(c, row->drag) != 0 || do_step(c, tc, h1 + 0.5 * MST_SWITCH_GAP) != 0 ||
                        read_row(c, &rs, &fs) != 0)
                        return -1;
                    if (rs.segment != j + 1 && !fs) {
                        snprintf(c->err, c->err_len,
                                 "mission: derivatives: segment %d follows segment %d within %g s at t = %.3f s", rs.segment,
                                 j, 0.5 * MST_SWITCH_GAP, tc + h1);
                        return -1;
                    }
                    if (tape_tau(c, &k) != 0)
                        return -1;
                    t_full = (mst_mission_tcombo){1, {k, 0}, {1.0, 0.0}};
                }
                hh = h1 - MST_SWITCH_GAP;
                split = 1;
                if (state_set(c, *sn, tc) != 0)
                    return -1;
                c->hold = combo1(n_row, 1.0);
                c->t_next = t_full;
                if (set_drag(c, row->drag) != 0 || do_step(c, tc, hh) != 0 || read_row(c, &rp, fin) != 0)
                    return -1;
            }
        }
        double d_hold, d_end = row->drag;
        mst_mission_combo k_hold;
        if (c->set->scheme == MST_MISSION_SIMPSON) {
            /* midpoint drag from a half-step predictor, end drag from a full step with it; the held value
             * is Simpson's mean (D_0 + 4 D_m + D_1) / 6 */
            mst_mission_row rm = *row;
            int fm = 0;
            double d_mid = row->drag;
            if (state_set(c, *sn, tc) != 0)
                return -1;
            c->hold = combo1(n_row, 1.0);
            const mst_mission_tcombo t_mid = tc_mix(&t_c, 0.5, &t_full, 0.5);
            c->t_next = t_mid;
            if (set_drag(c, row->drag) != 0 || do_step(c, tc, 0.5 * hh) != 0 || read_row(c, &rm, &fm) != 0)
                return -1;
            if (!fm) {
                double g = guess_next_t(c, row, rm.time, &t_mid, &k_guess, &gt);
                if (eval_point_n(c, g, &rm, 1, &k_guess, &gt) != 0)
                    return -1;
                d_mid = rm.drag;
                n_mid = c->tape ? (int)c->tape->n_points - 1 : -1;
            }
            if (state_set(c, *sn, tc) != 0)
                return -1;
            c->hold = combo1(n_mid, 1.0);
            c->t_next = t_full;
            if (set_drag(c, d_mid) != 0 || do_step(c, tc, hh) != 0 || read_row(c, &rp, fin) != 0)
                return -1;
            d_end = d_mid;
            n_end = n_mid;
            if (!*fin) {
                k_guess = (mst_mission_combo){2, {n_mid, n_row, 0}, {2.0, -1.0, 0.0}};
                if (eval_point_n(c, 2.0 * d_mid - row->drag, &rp, 1, &k_guess, NULL) != 0)
                    return -1;
                d_end = rp.drag;
                n_end = c->tape ? (int)c->tape->n_points - 1 : -1;
            }
            d_hold = (row->drag + 4.0 * d_mid + d_end) / 6.0;
            k_hold = (mst_mission_combo){3, {n_row, n_mid, n_end}, {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0}};
        } else {
            if (!*fin) {
                double g = guess_next_t(c, row, rp.time, &t_full, &k_guess, &gt);
                if (eval_point_n(c, g, &rp, 1, &k_guess, &gt) != 0)
                    return -1;
                d_end = rp.drag;
                n_end = c->tape ? (int)c->tape->n_points - 1 : -1;
            }
            d_hold = 0.5 * (row->drag + d_end);
            k_hold = (mst_mission_combo){2, {n_row, n_end, 0}, {0.5, 0.5, 0.0}};
        }
        if (state_set(c, *sn, tc) != 0)
            return -1;
        c->hold = k_hold;
        c->t_next = t_full;
        if (set_drag(c, d_hold) != 0 || do_step(c, tc, hh) != 0 || read_row(c, row, fin) != 0)
            return -1;
        tc += hh;
        if (*fin)
            return 0;
        if (eval_point(c, d_end, row) != 0)
            return -1;
        if (!split)
            return 0;
        /* across the switch: the drag from just before it, over 2 ms */
        if (push_row(c, row) != 0) {
            snprintf(c->err, c->err_len, "mission: out of memory for the time history");
            return -1;
        }
        c->t_next = t_full; /* switch time + gap: the same node */
        if (do_step(c, tc, 2.0 * MST_SWITCH_GAP) != 0 || read_row(c, row, fin) != 0)
            return -1;
        tc += 2.0 * MST_SWITCH_GAP;
        if (*fin)
            return 0;
        if (eval_point(c, row->drag, row) != 0)
            return -1;
        if (tc >= t_end - 1e-9 * (t_end - t))
            return 0;
    }
    snprintf(c->err, c->err_len, "mission: more than %d segment switches in one step at t = %.1f s",
             4 * MST_MISSION_MAX_SEG, t);
    return -1;
}

int mst_mission_run(mst_fmu *f, const mst_mission_settings *set, mst_mission_aero_fn aero, void *aero_user,
                    mst_mission_result *res, char *err, size_t err_len)
{
    memset(res, 0, sizeof *res);
    mst_mission_ctx c;
    memset(&c, 0, sizeof c);
    c.f = f;
    c.set = set;
    c.aero = aero;
    c.aero_user = aero_user;
    c.res = res;
    c.err = err;
    c.err_len = err_len;
    c.slope = NAN;
    c.slope_segment = -1;
    mst_fmu_state *sn = NULL;
    if (set->n_steps < 1 || !(set->loop_tol > 0.0) || set->loop_max_iter < 1) {
        snprintf(err, err_len, "mission: steps %d must be >= 1, loop tolerance %g > 0, loop iterations %d >= 1",
                 set->n_steps, set->loop_tol, set->loop_max_iter);
        return -1;
    }
    for (int k = 0; k < P_N; ++k)
        if (lookup(&c, p_name[k], &c.vr[k]) != 0)
            return -1;
    if (lookup(&c, "drag", &c.vr_drag) || lookup(&c, "segment", &c.vr_seg) || lookup(&c, "finished", &c.vr_fin))
        return -1;
    if (mst_fmu_get_by_name(f, "m_oem", &res->m_oem) > fmi2Warning ||
        mst_fmu_get_by_name(f, "m_payload", &res->m_payload) > fmi2Warning ||
        mst_fmu_get_by_name(f, "m_reserve", &res->m_reserve) > fmi2Warning ||
        mst_fmu_get_by_name(f, "m_fuel0", &res->m_fuel0) > fmi2Warning) {
        snprintf(err, err_len, "mission: cannot read the Mission unit's masses");
        return -1;
    }
    res->mass_start = res->m_oem + res->m_payload + res->m_fuel0;
    double sens_was = 0.0;
    c.tape = set->tape;
    if (c.tape) {
        if (!(set->t_est > 0.0) || !c.tape->deriv) {
            snprintf(err, err_len,
                     "mission: derivatives need a fixed grid (t_est %g s must be > 0) and the analysis' derivative "
                     "callback", set->t_est);
            return -1;
        }
        mst_mission_tape_free(c.tape);
        c.tape->start_drag_per_mass = MST_START_DRAG_PER_MASS;
        if (tape_setup(&c) != 0 || mst_fmu_get_by_name(f, "step_sensitivities", &sens_was) > fmi2Warning ||
            mst_fmu_set_by_name(f, "step_sensitivities", 1.0) > fmi2Warning) {
            if (!err[0])
                snprintf(err, err_len, "mission: cannot switch the Mission unit's step sensitivities on");
            free(c.vr_jac);
            return -1;
        }
        c.hold = combo1(-1, 1.0);
    }

    int rc = -1, fin = 0;
    mst_mission_row row;
    memset(&row, 0, sizeof row);
    /* Start step: the unit applies the leading instant segments (the take-off weight fraction, which also
     * lifts the aircraft to its end altitude) at the start of its first step, so a point evaluated before
     * it would see the wrong altitude and mass and put an O(1) drag error on the whole first step (a
     * first-order term in every scheme). A 1 ms first step applies them; the drag held over it is the
     * guess L/D = 17 (SPEC.md's cruise range), which moves the state by O(1e-3 s x its effect). */
    const double dt0 = 1e-3;
    if (set_drag(&c, res->mass_start * MST_START_DRAG_PER_MASS) != 0 || do_step(&c, set->t_start, dt0) != 0 ||
        read_row(&c, &row, &fin) != 0)
        goto done;
    if (fin) {
        snprintf(err, err_len, "mission: the program ended within its first %g s", dt0);
        goto done;
    }
    if (eval_point(&c, res->mass_start * MST_START_DRAG_PER_MASS, &row) != 0)
        goto done;
    if (set->t_est > 0.0)
        res->t_est = set->t_est;
    else if (mst_mission_estimate_time(f, set->cb, &res->t_est, err, err_len) != 0)
        goto done;
    res->h = res->t_est / set->n_steps;
    const double h = res->h;
    /* a coupled mission cannot take many more steps than the estimate: its time differs by tens of % at most */
    const long max_steps = 4L * set->n_steps + 100;
    long n = 0;
    fin = 0;
    while (!fin) {
        if (n >= max_steps) {
            snprintf(err, err_len, "mission: not finished after %ld steps of %.3f s (estimated time %.1f s)", n, h,
                     res->t_est);
            goto done;
        }
        if (push_row(&c, &row) != 0) {
            snprintf(err, err_len, "mission: out of memory for the time history (%zu rows)", res->n_rows);
            goto done;
        }
        double t = set->t_start + dt0 + (double)n * h;
        if (set->scheme == MST_MISSION_HEUN || set->scheme == MST_MISSION_SIMPSON) {
            if (heun_interval(&c, t, set->t_start + dt0 + (double)(n + 1) * h, &row, &fin, &sn) != 0)
                goto done;
        } else {
            mst_mission_combo k_guess;
            double guess = guess_next(&c, &row, row.time + h, &k_guess);
            if (do_step(&c, t, h) != 0 || read_row(&c, &row, &fin) != 0)
                goto done;
            if (!fin && eval_point(&c, guess, &row) != 0)
                goto done;
        }
        ++n;
        if (set->progress)
            set->progress(set->progress_user, res->t_est > 0.0 ? row.time / res->t_est : 1.0);
    }
    row.drag = row.lift = row.alpha = row.delta_e = row.thrust_loss = NAN;
    if (push_row(&c, &row) != 0) {
        snprintf(err, err_len, "mission: out of memory for the time history");
        goto done;
    }
    res->n_steps = (int)n;
    double trip = 0.0;
    if (mst_fmu_get_by_name(f, "trip_fuel", &trip) > fmi2Warning) {
        snprintf(err, err_len, "mission: cannot read trip_fuel");
        goto done;
    }
    res->trip_fuel = trip;
    res->block_time = row.time;
    res->range = row.distance;
    res->mass_end = row.mass;
    if (read_summary(&c) != 0)
        goto done;
    rc = 0;
done:
    mst_fmu_free_state(f, &sn);
    if (c.tape) {
        free(c.vr_jac);
        if (mst_fmu_set_by_name(f, "step_sensitivities", sens_was) > fmi2Warning && rc == 0) {
            snprintf(err, err_len, "mission: cannot restore the Mission unit's step sensitivities");
            rc = -1;
        }
        if (rc != 0)
            mst_mission_tape_free(c.tape);
    }
    if (rc != 0) {
        long evals = res->n_aero_evals;
        mst_mission_result_free(res);
        res->n_aero_evals = evals;
    }
    return rc;
}

void mst_mission_interp(const mst_mission_result *res, double t, mst_mission_row *row)
{
    const mst_mission_row *r = res->rows;
    size_t n = res->n_rows;
    if (n == 0) {
        memset(row, 0, sizeof *row);
        return;
    }
    if (t <= r[0].time || n == 1) {
        *row = r[0];
        return;
    }
    if (t >= r[n - 1].time) {
        *row = r[n - 1];
        return;
    }
    size_t lo = 0, hi = n - 1; /* r[lo].time <= t < r[hi].time */
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (r[mid].time <= t)
            lo = mid;
        else
            hi = mid;
    }
    const mst_mission_row *a = &r[lo], *b = &r[hi];
    double w = (b->time > a->time) ? (t - a->time) / (b->time - a->time) : 0.0;
#define LERP(f) row->f = a->f + w * (b->f - a->f)
    LERP(time);
    LERP(distance);
    LERP(altitude);
    LERP(mach);
    LERP(tas);
    LERP(cas);
    LERP(gamma);
    LERP(accel);
    LERP(nz);
    LERP(mass);
    LERP(fuel);
    LERP(thrust);
    LERP(fuel_flow);
#undef LERP
    /* the analysis' values are not interpolated across the end row (NAN there) */
    row->drag = isfinite(b->drag) ? a->drag + w * (b->drag - a->drag) : a->drag;
    row->lift = isfinite(b->lift) ? a->lift + w * (b->lift - a->lift) : a->lift;
    row->alpha = isfinite(b->alpha) ? a->alpha + w * (b->alpha - a->alpha) : a->alpha;
    row->delta_e = isfinite(b->delta_e) ? a->delta_e + w * (b->delta_e - a->delta_e) : a->delta_e;
    row->thrust_loss =
        isfinite(b->thrust_loss) ? a->thrust_loss + w * (b->thrust_loss - a->thrust_loss) : a->thrust_loss;
    row->segment = w < 0.5 ? a->segment : b->segment;
}
