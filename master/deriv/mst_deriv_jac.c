/* mst_deriv_jac.c: forms the dense station interface Jacobian from the units' directional derivatives and
 * solves the coupled direct, adjoint and study-formulation systems with one LAPACK LU.
 *
 * Chain rule for one seed v = (dq, dalpha, ddelta_e, dz) (equations in mst_deriv_jac.h):
 *   dF     = A_q dq + A_alpha dalpha + A_de ddelta_e + A_M dM + A_h dh        (aero loads, lift, drag, Pm)
 *   dnz_s  = (-nz sin a - (accel/g + sin gamma) cos a) dalpha + cos a dnz - sin a (daccel/g + cos gamma dgamma)
 *   dm_wh  = S_mass,x dx
 *   dt     = (dL, dD, dPm, dalpha, dthrust, dm_wh, dpayload, dfuel, dgamma, daccel, dnz)   (Trim's inputs)
 *   dthrust = T_thr dt (thrust_from_trim; thrust_required does not depend on thrust) or the seed's dthrust
 *   dR     = T_R dt,  dfuel_wing = T_fw dt
 *   dS     = S_load dF_load + S_nz dnz_s + S_fw dfuel_wing + S_x dx              (disp, mass, criteria)
 *   dr_q   = dq - dS_disp,  dr_t = dR.
 * Every A, S, T column is one directional-derivative call of the unit at its current (converged) inputs.
 */
#include "mst_deriv_jac.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);
extern void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha,
                   const double *a, const int *lda, const double *b, const int *ldb, const double *beta, double *c,
                   const int *ldc, size_t lta, size_t ltb);
extern void dgetrs_(const char *trans, const int *n, const int *nrhs, const double *a, const int *lda,
                    const int *ipiv, double *b, const int *ldb, int *info, size_t trans_len);

#define NQ MST_DJ_NQ
#define NU MST_DJ_NU
#define NA (NQ + 3)  /* aero outputs: loads, lift, drag, pitching moment */
#define NAK (NQ + 4) /* aero knowns: disp, alpha, delta_e, mach, altitude */
#define NT 11        /* Trim knowns */
#define NTO 4        /* Trim unknowns: R_n, R_m, thrust_required, fuel_wing */

static void dj_err(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

static int dj_vr(mst_system *s, const char *role, const char *name, unsigned *vr, char *err, size_t err_len)
{
    if (mst_system_vr(s, role, name, vr) == 0) return 0;
    dj_err(err, err_len, "derivatives: the %s unit has no variable \"%s\"", role, name);
    return -1;
}

/* Structure's criteria in the order of mst_deriv_jac.h, names into vr[MST_DJ_N_CRIT]. */
int mst_deriv_criteria_vrs(mst_system *s, unsigned vr[MST_DJ_N_CRIT], char *err, size_t err_len)
{
    static const char *const kind[3] = {"g_stress", "g_panel", "g_stringer"};
    static const int per[3] = {8, 6, 6}; /* walls per element (Structure README: 6 skin panels + 2 webs) */
    char name[64];
    size_t k = 0;
    for (int c = 0; c < 3; ++c)
        for (int e = 0; e < 19; ++e) /* 19 elements between the 20 stations */
            for (int w = 0; w < per[c]; ++w) {
                snprintf(name, sizeof name, "%s[%d,%d]", kind[c], e, w);
                if (dj_vr(s, MST_ROLE_STRUCTURE, name, &vr[k++], err, err_len)) return -1;
            }
    if (dj_vr(s, MST_ROLE_STRUCTURE, "ks_stress", &vr[k++], err, err_len) ||
        dj_vr(s, MST_ROLE_STRUCTURE, "ks_panel", &vr[k++], err, err_len) ||
        dj_vr(s, MST_ROLE_STRUCTURE, "ks_stringer", &vr[k++], err, err_len))
        return -1;
    return 0;
}

static size_t dj_count_design(mst_system *s)
{
    size_t n = 0;
    char name[32];
    unsigned vr;
    for (;; ++n) {
        snprintf(name, sizeof name, "x[%zu]", n);
        if (mst_system_vr(s, MST_ROLE_STRUCTURE, name, &vr)) return n;
    }
}

int mst_deriv_design_vrs(mst_system *s, unsigned *vr, size_t n_x, char *err, size_t err_len)
{
    char name[32];
    for (size_t k = 0; k < n_x; ++k) {
        snprintf(name, sizeof name, "x[%zu]", k);
        if (dj_vr(s, MST_ROLE_STRUCTURE, name, &vr[k], err, err_len)) return -1;
    }
    return 0;
}

static int dj_design_io(mst_system *s, double *x, size_t n_x, int set, char *err, size_t err_len)
{
    unsigned *vr = malloc((n_x ? n_x : 1) * sizeof *vr);
    if (!vr) return dj_err(err, err_len, "derivatives: out of memory"), -1;
    int rc = mst_deriv_design_vrs(s, vr, n_x, err, err_len);
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    if (rc == 0) {
        const int f = set ? mst_fmu_set_real(st, vr, n_x, x) : mst_fmu_get_real(st, vr, n_x, x);
        if (f >= 3) {
            dj_err(err, err_len, "derivatives: Structure refused the design (%s of %zu variables; see the log)",
                   set ? "set" : "get", n_x);
            rc = -1;
        }
    }
    free(vr);
    return rc;
}

int mst_deriv_set_design(mst_system *s, const double *x, size_t n_x, char *err, size_t err_len)
{
    return dj_design_io(s, (double *)x, n_x, 1, err, err_len);
}

int mst_deriv_get_design(mst_system *s, double *x, size_t n_x, char *err, size_t err_len)
{
    return dj_design_io(s, x, n_x, 0, err, err_len);
}

static int mst_deriv_vrs_fill(mst_system *s, mst_deriv_vrs *v, size_t n_x, size_t n_so, char *err, size_t err_len);

void mst_deriv_vrs_close(mst_deriv_vrs *v)
{
    free(v->s_known);
    free(v->s_out);
    v->s_known = NULL;
    v->s_out = NULL;
}

int mst_deriv_vrs_open(mst_system *s, size_t n_x, int with_crit, mst_deriv_vrs *v, char *err, size_t err_len)
{
    const size_t n_so = NQ + 1 + (with_crit ? MST_DJ_N_CRIT : 0);
    v->s_known = malloc((NQ + 2 + n_x) * sizeof *v->s_known);
    v->s_out = malloc(n_so * sizeof *v->s_out);
    if (!v->s_known || !v->s_out) {
        mst_deriv_vrs_close(v);
        dj_err(err, err_len, "derivatives: out of memory");
        return -1;
    }
    if (mst_deriv_vrs_fill(s, v, n_x, n_so, err, err_len)) {
        mst_deriv_vrs_close(v);
        return -1;
    }
    return 0;
}

static int mst_deriv_vrs_fill(mst_system *s, mst_deriv_vrs *v, size_t n_x, size_t n_so, char *err, size_t err_len)
{
    static const char *const uc[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    static const char *const fc[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
    static const char *const tk[NT] = {"lift", "drag", "m_ref", "alpha", "thrust", "m_wing_half",
                                       "payload", "fuel", "gamma", "accel", "nz"};
    static const char *const to[NTO] = {"residual_normal", "residual_moment", "thrust_required", "fuel_wing"};
    char name[64];
    for (int i = 0; i < NQ / 6; ++i)
        for (int c = 0; c < 6; ++c) {
            snprintf(name, sizeof name, "disp[%d].%s", i, uc[c]);
            if (dj_vr(s, MST_ROLE_AERO, name, &v->a_known[6 * i + c], err, err_len) ||
                dj_vr(s, MST_ROLE_STRUCTURE, name, &v->s_out[6 * i + c], err, err_len))
                return -1;
            snprintf(name, sizeof name, "load[%d].%s", i, fc[c]);
            if (dj_vr(s, MST_ROLE_AERO, name, &v->a_out[6 * i + c], err, err_len) ||
                dj_vr(s, MST_ROLE_STRUCTURE, name, &v->s_known[6 * i + c], err, err_len))
                return -1;
        }
    if (dj_vr(s, MST_ROLE_AERO, "alpha", &v->a_known[NQ], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "delta_e", &v->a_known[NQ + 1], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "mach", &v->a_known[NQ + 2], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "altitude", &v->a_known[NQ + 3], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "lift", &v->a_out[NQ], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "drag", &v->a_out[NQ + 1], err, err_len) ||
        dj_vr(s, MST_ROLE_AERO, "pitching_moment", &v->a_out[NQ + 2], err, err_len) ||
        dj_vr(s, MST_ROLE_STRUCTURE, "nz", &v->s_known[NQ], err, err_len) ||
        dj_vr(s, MST_ROLE_STRUCTURE, "fuel_wing", &v->s_known[NQ + 1], err, err_len) ||
        dj_vr(s, MST_ROLE_STRUCTURE, "mass", &v->s_out[NQ], err, err_len) ||
        mst_deriv_design_vrs(s, v->s_known + NQ + 2, n_x, err, err_len))
        return -1;
    if (n_so > NQ + 1 && mst_deriv_criteria_vrs(s, v->s_out + NQ + 1, err, err_len)) return -1;
    for (int k = 0; k < NT; ++k)
        if (dj_vr(s, MST_ROLE_TRIM, tk[k], &v->t_known[k], err, err_len)) return -1;
    for (int k = 0; k < NTO; ++k)
        if (dj_vr(s, MST_ROLE_TRIM, to[k], &v->t_out[k], err, err_len)) return -1;
    return 0;
}

/* The declared dependency pattern (ModelStructure/Outputs) of unknowns on knowns, transposed: for known k
 * the positions of the unknowns that depend on it, pos[start[k] .. start[k + 1] - 1]. The units'
 * directional derivatives honour their declared dependencies exactly (fmus/README files), so the other
 * entries of the column are zero and are not asked for (Aerodynamics: no station translation; Structure:
 * the criteria of element e only on the design of elements >= e and the loads outboard of e). */
typedef struct dj_pattern {
    size_t *start, *pos;
    unsigned *vr; /* scratch: the unknowns of one call */
    double *val;
} dj_pattern;

static void dj_pattern_free(dj_pattern *p)
{
    free(p->start);
    free(p->pos);
    free(p->vr);
    free(p->val);
}

static int dj_pattern_make(const mst_md *md, const unsigned *unknown, size_t n_u, const unsigned *known, size_t n_k,
                           dj_pattern *p)
{
    memset(p, 0, sizeof *p);
    /* variable index (0-based) of each known, and the unknown position of each variable */
    long *kpos = malloc(md->n_vars * sizeof *kpos), *upos = malloc(md->n_vars * sizeof *upos);
    p->start = calloc(n_k + 1, sizeof *p->start);
    p->vr = malloc((n_u ? n_u : 1) * sizeof *p->vr);
    p->val = malloc((n_u ? n_u : 1) * sizeof *p->val);
    int rc = -1;
    size_t *cnt = calloc(n_k + 1, sizeof *cnt);
    unsigned char *all = calloc(n_u ? n_u : 1, 1);
    if (!kpos || !upos || !p->start || !p->vr || !p->val || !cnt || !all) goto out;
    for (size_t v = 0; v < md->n_vars; ++v) kpos[v] = upos[v] = -1;
    for (size_t v = 0; v < md->n_vars; ++v) {
        if (md->vars[v].type != MST_REAL) continue;
        for (size_t k = 0; k < n_k; ++k)
            if (known[k] == md->vars[v].vr && md->vars[v].causality == MST_INPUT) kpos[v] = (long)k;
        for (size_t u = 0; u < n_u; ++u)
            if (unknown[u] == md->vars[v].vr && md->vars[v].causality == MST_OUTPUT) upos[v] = (long)u;
    }
    /* two passes over the outputs' dependency lists: count, then fill (an output without the attribute
     * depends on every known) */
    size_t n_pos = 0;
    for (int fill = 0; fill < 2; ++fill) {
        if (fill) {
            for (size_t k = 0; k < n_k; ++k) p->start[k + 1] = p->start[k] + cnt[k];
            n_pos = p->start[n_k];
            p->pos = malloc((n_pos ? n_pos : 1) * sizeof *p->pos);
            if (!p->pos) goto out;
            memset(cnt, 0, (n_k + 1) * sizeof *cnt);
        }
        for (size_t o = 0; o < md->n_outputs; ++o) {
            const mst_unknown *uk = &md->outputs[o];
            if (uk->index < 1 || uk->index > md->n_vars) continue;
            const long u = upos[uk->index - 1];
            if (u < 0) continue;
            if (!uk->has_deps) {
                all[u] = 1;
                for (size_t k = 0; k < n_k; ++k) {
                    if (fill) p->pos[p->start[k] + cnt[k]] = (size_t)u;
                    ++cnt[k];
                }
                continue;
            }
            for (size_t d = 0; d < uk->n_deps; ++d) {
                if (uk->deps[d] < 1 || uk->deps[d] > md->n_vars) continue;
                const long k = kpos[uk->deps[d] - 1];
                if (k < 0) continue;
                if (fill) p->pos[p->start[k] + cnt[k]] = (size_t)u;
                ++cnt[k];
            }
        }
    }
    /* an unknown the outputs list does not mention (not an output in ModelStructure) is asked for always */
    for (size_t u = 0; u < n_u; ++u) {
        int listed = 0;
        for (size_t o = 0; o < md->n_outputs && !listed; ++o) {
            const size_t ix = md->outputs[o].index;
            listed = ix >= 1 && ix <= md->n_vars && upos[ix - 1] == (long)u;
        }
        if (!listed) goto out; /* a malformed pattern: the caller falls back to full columns */
    }
    rc = 0;
out:
    free(kpos);
    free(upos);
    free(cnt);
    free(all);
    if (rc) dj_pattern_free(p);
    return rc;
}

/* What the derivative layer keeps with a system (mst_system_cache, mst_deriv_jac.h): Structure's design
 * count and, per (n_x, with_crit), the interface's value references and the aero and structure units'
 * dependency patterns. They depend on the modelDescriptions only, so they are formed once, not at every
 * point (measured before: about 0.5 ms of a 9 ms point adjoint in name lookups and passes over every
 * variable). A few keys at most occur in one process (a mission with and without the design, the load
 * cases with criteria); the least recently used entry is replaced. */
#define DJ_N_FORM 4
typedef struct dj_form {
    int used, pa_ok, ps_ok;
    size_t n_x;
    int with_crit;
    unsigned long tick;
    mst_deriv_vrs V;
    dj_pattern pa, ps;
} dj_form;

struct mst_deriv_sys_cache {
    void *newton;                 /* the Newton point's solver (mst_deriv_newton.c), or NULL */
    void (*newton_free)(void *);
    size_t n_design;
    int have_n_design;
    unsigned long tick;
    dj_form f[DJ_N_FORM];
};

static void dj_form_clear(dj_form *f)
{
    if (!f->used) return;
    if (f->pa_ok) dj_pattern_free(&f->pa);
    if (f->ps_ok) dj_pattern_free(&f->ps);
    mst_deriv_vrs_close(&f->V);
    memset(f, 0, sizeof *f);
}

static void dj_cache_free(void *p)
{
    mst_deriv_sys_cache *c = p;
    if (!c) return;
    if (c->newton && c->newton_free) c->newton_free(c->newton);
    for (int k = 0; k < DJ_N_FORM; ++k) dj_form_clear(&c->f[k]);
    free(c);
}

mst_deriv_sys_cache *mst_deriv_sys_cache_get(mst_system *s)
{
    mst_deriv_sys_cache *c = mst_system_cache(s);
    if (c) return c;
    if (!(c = calloc(1, sizeof *c))) return NULL;
    mst_system_set_cache(s, c, dj_cache_free);
    return c;
}

void **mst_deriv_sys_cache_newton(mst_deriv_sys_cache *c, void (*free_fn)(void *))
{
    c->newton_free = free_fn;
    return &c->newton;
}

size_t mst_deriv_n_design(mst_system *s)
{
    mst_deriv_sys_cache *c = mst_deriv_sys_cache_get(s);
    if (!c) return dj_count_design(s);
    if (!c->have_n_design) {
        c->n_design = dj_count_design(s);
        c->have_n_design = 1;
    }
    return c->n_design;
}

/* The value references and patterns for (n_x, with_crit), formed on first use. NULL with err. */
static dj_form *dj_form_get(mst_system *s, size_t n_x, int with_crit, char *err, size_t err_len)
{
    mst_deriv_sys_cache *c = mst_deriv_sys_cache_get(s);
    if (!c) return dj_err(err, err_len, "derivatives: out of memory"), NULL;
    dj_form *f = NULL;
    for (int k = 0; k < DJ_N_FORM && !f; ++k)
        if (c->f[k].used && c->f[k].n_x == n_x && c->f[k].with_crit == with_crit) f = &c->f[k];
    if (!f) {
        f = &c->f[0];
        for (int k = 1; k < DJ_N_FORM; ++k)
            if (!c->f[k].used || (f->used && c->f[k].tick < f->tick)) f = &c->f[k];
        dj_form_clear(f);
        if (mst_deriv_vrs_open(s, n_x, with_crit, &f->V, err, err_len)) {
            mst_deriv_vrs_close(&f->V);
            return NULL;
        }
        const size_t n_so = NQ + 1 + (with_crit ? MST_DJ_N_CRIT : 0), n_sk = NQ + 2 + n_x;
        /* a unit whose declared pattern cannot be read gets full columns */
        f->pa_ok = dj_pattern_make(mst_fmu_md(mst_system_unit(s, MST_ROLE_AERO)), f->V.a_out, NA, f->V.a_known, NAK,
                                   &f->pa) == 0;
        f->ps_ok = dj_pattern_make(mst_fmu_md(mst_system_unit(s, MST_ROLE_STRUCTURE)), f->V.s_out, n_so,
                                   f->V.s_known, n_sk, &f->ps) == 0;
        f->n_x = n_x;
        f->with_crit = with_crit;
        f->used = 1;
    }
    f->tick = ++c->tick;
    return f;
}

/* One column of a unit's Jacobian, d(unknowns)/d(known k), asking only for the unknowns the pattern says
 * depend on k (pat NULL: all). */
static int dj_column(mst_fmu *f, const unsigned *unknown, size_t n_unknown, const dj_pattern *pat, size_t k,
                     unsigned known, double *col, int *count)
{
    const double one = 1.0;
    if (!pat) {
        ++*count;
        return mst_fmu_dirder(f, unknown, n_unknown, &known, 1, &one, col) >= 3 ? -1 : 0;
    }
    memset(col, 0, n_unknown * sizeof *col);
    const size_t n = pat->start[k + 1] - pat->start[k];
    if (n == 0) return 0;
    for (size_t i = 0; i < n; ++i) pat->vr[i] = unknown[pat->pos[pat->start[k] + i]];
    ++*count;
    if (mst_fmu_dirder(f, pat->vr, n, &known, 1, &one, pat->val) >= 3) return -1;
    for (size_t i = 0; i < n; ++i) col[pat->pos[pat->start[k] + i]] = pat->val[i];
    return 0;
}

/* The unit Jacobians and the point's scalars the chain needs. */
typedef struct dj_units {
    double *A;     /* NA x NAK, column-major */
    double *S;     /* n_so x n_sk */
    double T[NT][NTO];
    size_t n_so, n_sk;
    double alpha, nz, accel, gamma, g;
    int thrust_from_trim;
} dj_units;

/* Applies the chain to seed v (length NU + n_z); dr (NU) and dy (n_y) out. */
static void dj_chain(const dj_units *U, const mst_deriv_jac *j, const double *v, double *dr, double *dy, double *work)
{
    const double *dq = v, *dz = v + NU, *dx = v + NU + MST_DPT_N_IN;
    double dF[NA];
    memset(dF, 0, sizeof dF);
    for (int k = 0; k < NAK; ++k) {
        const double c = k < NU ? v[k] : (k == NQ + 2 ? dz[MST_DPT_MACH] : dz[MST_DPT_ALTITUDE]);
        if (c == 0.0) continue;
        const double *col = U->A + (size_t)k * NA;
        for (int i = 0; i < NA; ++i) dF[i] += col[i] * c;
    }
    const double da = v[NQ], sa = sin(U->alpha), ca = cos(U->alpha);
    const double dnz_s = (-U->nz * sa - (U->accel / U->g + sin(U->gamma)) * ca) * da + ca * dz[MST_DPT_NZ] -
                         sa * (dz[MST_DPT_ACCEL] / U->g + cos(U->gamma) * dz[MST_DPT_GAMMA]);
    /* structure's design part first: it gives the mass change Trim needs */
    double *dS = work;
    memset(dS, 0, U->n_so * sizeof *dS);
    for (size_t k = 0; k < j->n_x; ++k) {
        if (dx[k] == 0.0) continue;
        const double *col = U->S + (NQ + 2 + k) * U->n_so;
        for (size_t i = 0; i < U->n_so; ++i) dS[i] += col[i] * dx[k];
    }
    double dt[NT] = {dF[NQ], dF[NQ + 1], dF[NQ + 2], da, 0.0, dS[NQ], dz[MST_DPT_PAYLOAD], dz[MST_DPT_FUEL],
                     dz[MST_DPT_GAMMA], dz[MST_DPT_ACCEL], dz[MST_DPT_NZ]};
    double dto[NTO] = {0, 0, 0, 0};
    for (int k = 0; k < NT; ++k)
        for (int i = 0; i < NTO; ++i) dto[i] += U->T[k][i] * dt[k];
    /* thrust_required does not depend on thrust (Trim README), so dto[2] is final before the thrust enters */
    const double dthr = U->thrust_from_trim ? dto[2] : dz[MST_DPT_THRUST];
    for (int i = 0; i < NTO; ++i) dto[i] += U->T[4][i] * dthr;
    /* loads, nz, fuel_wing */
    for (int k = 0; k < NQ + 2; ++k) {
        const double c = k < NQ ? dF[k] : (k == NQ ? dnz_s : dto[3]);
        if (c == 0.0) continue;
        const double *col = U->S + (size_t)k * U->n_so;
        for (size_t i = 0; i < U->n_so; ++i) dS[i] += col[i] * c;
    }
    for (int i = 0; i < NQ; ++i) dr[i] = dq[i] - dS[i];
    dr[NQ] = dto[0];
    dr[NQ + 1] = dto[1];
    dy[MST_DJ_Y_DRAG] = dF[NQ + 1];
    dy[MST_DJ_Y_LIFT] = dF[NQ];
    dy[MST_DJ_Y_ALPHA] = da;
    dy[MST_DJ_Y_DELTA_E] = v[NQ + 1];
    dy[MST_DJ_Y_THRUST_REQUIRED] = dto[2];
    dy[MST_DJ_Y_RN] = dto[0];
    dy[MST_DJ_Y_RM] = dto[1];
    dy[MST_DJ_Y_MASS] = dS[NQ];
    for (size_t i = MST_DJ_Y_CRIT0; i < j->n_y; ++i) dy[i] = dS[NQ + 1 + (i - MST_DJ_Y_CRIT0)];
}

void mst_deriv_jac_free(mst_deriv_jac *j)
{
    if (!j) return;
    free(j->r_u);
    free(j->r_z);
    free(j->y_u);
    free(j->y_z);
    free(j->lu);
    free(j->ipiv);
    memset(j, 0, sizeof *j);
}

static int dj_factor(mst_deriv_jac *j)
{
    const int n = NU;
    int info = 0;
    memcpy(j->lu, j->r_u, sizeof(double) * NU * NU);
    dgetrf_(&n, &n, j->lu, &n, j->ipiv, &info);
    ++j->counts.factorisations;
    return info == 0 ? 0 : -1;
}

int mst_deriv_jac_form(mst_system *s, const mst_point_in *in, size_t n_x, int with_crit, int with_mach,
                       mst_deriv_jac *j, char *err, size_t err_len)
{
    memset(j, 0, sizeof *j);
    if (err && err_len) err[0] = '\0';
    mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO), *st = mst_system_unit(s, MST_ROLE_STRUCTURE),
            *trim = mst_system_unit(s, MST_ROLE_TRIM);
    if (!aero || !st || !trim) return dj_err(err, err_len, "derivatives: the case needs aero, structure and trim units"), -1;
    const size_t n_design = mst_deriv_n_design(s);
    if (n_x > n_design) {
        dj_err(err, err_len, "derivatives: %zu design variables asked, Structure has %zu", n_x, n_design);
        return -1;
    }
    j->n_x = n_x;
    j->n_z = MST_DPT_N_IN + n_x;
    j->n_y = MST_DJ_Y_CRIT0 + (with_crit ? MST_DJ_N_CRIT : 0);
    j->with_mach = with_mach;
    dj_units U;
    memset(&U, 0, sizeof U);
    U.n_so = NQ + 1 + (with_crit ? MST_DJ_N_CRIT : 0);
    U.n_sk = NQ + 2 + n_x;
    U.thrust_from_trim = in->thrust_from_trim;
    U.nz = in->nz;
    U.accel = in->accel;
    U.gamma = in->gamma;
    U.A = calloc((size_t)NA * NAK, sizeof *U.A);
    U.S = calloc(U.n_so * U.n_sk, sizeof *U.S);
    j->r_u = calloc((size_t)NU * NU, sizeof *j->r_u);
    j->r_z = calloc((size_t)NU * j->n_z, sizeof *j->r_z);
    j->y_u = calloc(j->n_y * NU, sizeof *j->y_u);
    j->y_z = calloc(j->n_y * j->n_z, sizeof *j->y_z);
    j->lu = malloc(sizeof(double) * NU * NU);
    j->ipiv = malloc(sizeof(int) * NU);
    double *v = calloc(NU + j->n_z, sizeof *v), *work = malloc(U.n_so * sizeof *work);
    int rc = -1;
    if (!U.A || !U.S || !j->r_u || !j->r_z || !j->y_u || !j->y_z || !j->lu || !j->ipiv ||
        !v || !work) {
        dj_err(err, err_len, "derivatives: out of memory");
        goto out;
    }
    dj_form *fc = dj_form_get(s, n_x, with_crit, err, err_len);
    if (!fc) goto out;
    const mst_deriv_vrs V = fc->V; /* the cache's arrays, not owned here */
    if (mst_fmu_get_by_name(trim, "g", &U.g) >= 3 || mst_fmu_get_real(aero, &V.a_known[NQ], 1, &U.alpha) >= 3) {
        dj_err(err, err_len, "derivatives: reading trim.g or aero.alpha failed");
        goto out;
    }
    /* the point's output values */
    double a3[3], t3[3];
    if (mst_fmu_get_real(aero, &V.a_out[NQ], 3, a3) >= 3 || mst_fmu_get_real(trim, V.t_out, 3, t3) >= 3 ||
        mst_fmu_get_real(st, V.s_out + NQ, U.n_so - NQ, j->y + MST_DJ_Y_MASS) >= 3 ||
        mst_fmu_get_real(aero, &V.a_known[NQ + 1], 1, &j->y[MST_DJ_Y_DELTA_E]) >= 3) {
        dj_err(err, err_len, "derivatives: reading the point's outputs failed (see the log)");
        goto out;
    }
    j->y[MST_DJ_Y_DRAG] = a3[1];
    j->y[MST_DJ_Y_LIFT] = a3[0];
    j->y[MST_DJ_Y_ALPHA] = U.alpha;
    j->y[MST_DJ_Y_THRUST_REQUIRED] = t3[2];
    j->y[MST_DJ_Y_RN] = t3[0];
    j->y[MST_DJ_Y_RM] = t3[1];
    /* unit Jacobians (a unit whose declared pattern cannot be read gets full columns) */
    for (int k = 0; k < NAK; ++k) {
        if (k >= NQ + 2 && !with_mach) continue;
        if (dj_column(aero, V.a_out, NA, fc->pa_ok ? &fc->pa : NULL, (size_t)k, V.a_known[k], U.A + (size_t)k * NA,
                      &j->counts.aero_dirders)) {
            dj_err(err, err_len, "derivatives: aero directional derivative w.r.t. input %d failed (see the log)", k);
            goto out;
        }
    }
    for (size_t k = 0; k < U.n_sk; ++k)
        if (dj_column(st, V.s_out, U.n_so, fc->ps_ok ? &fc->ps : NULL, k, V.s_known[k], U.S + k * U.n_so,
                      &j->counts.struct_dirders)) {
            dj_err(err, err_len, "derivatives: structure directional derivative w.r.t. input %zu failed (see the log)", k);
            goto out;
        }
    for (int k = 0; k < NT; ++k)
        if (dj_column(trim, V.t_out, NTO, NULL, (size_t)k, V.t_known[k], U.T[k], &j->counts.trim_dirders)) {
            dj_err(err, err_len, "derivatives: trim directional derivative w.r.t. input %d failed (see the log)", k);
            goto out;
        }
    /* chain, one basis seed at a time */
    for (size_t c = 0; c < NU + j->n_z; ++c) {
        if (c >= NU && !with_mach && (c - NU == MST_DPT_MACH || c - NU == MST_DPT_ALTITUDE)) continue;
        v[c] = 1.0;
        double *dr = c < NU ? j->r_u + c * NU : j->r_z + (c - NU) * NU;
        double *dy = c < NU ? j->y_u + c * j->n_y : j->y_z + (c - NU) * j->n_y;
        dj_chain(&U, j, v, dr, dy, work);
        v[c] = 0.0;
    }
    /* with thrust_from_trim the chain ignores the thrust seed: its column stays zero (d_in[THRUST] = 0) */
    if (dj_factor(j)) {
        dj_err(err, err_len, "derivatives: the interface Jacobian is singular (not a converged, trimmable point?)");
        goto out;
    }
    rc = 0;
out:
    free(U.A);
    free(U.S);
    free(v);
    free(work);
    if (rc) mst_deriv_jac_free(j);
    return rc;
}

static int dj_solve(const double *lu, const int *ipiv, int n, int trans, double *b, int nrhs)
{
    int info = 0;
    if (nrhs == 0) return 0;
    dgetrs_(trans ? "T" : "N", &n, &nrhs, lu, &n, ipiv, b, &n, &info, 1);
    return info == 0 ? 0 : -1;
}

/* C (m x n) += A (m x k, leading dimension m) B (k x n, leading dimension ldb), column-major (BLAS dgemm). */
static void dj_gemm_acc(const double *A, size_t m, size_t k, const double *B, size_t ldb, size_t n, double *C)
{
    if (m == 0 || n == 0 || k == 0) return;
    const int im = (int)m, in = (int)n, ik = (int)k, ib = (int)ldb;
    const double one = 1.0;
    dgemm_("N", "N", &im, &in, &ik, &one, A, &im, B, &ib, &one, C, &im, 1, 1);
}

int mst_deriv_jac_direct(mst_deriv_jac *j, double *dydz)
{
    return mst_deriv_jac_direct_state(j, dydz, NULL);
}

int mst_deriv_jac_direct_state(mst_deriv_jac *j, double *dydz, double *dudz)
{
    const size_t nz = j->n_z, ny = j->n_y;
    double *du = malloc(sizeof(double) * NU * (nz ? nz : 1));
    if (!du) return -1;
    for (size_t i = 0; i < NU * nz; ++i) du[i] = -j->r_z[i];
    if (dj_solve(j->lu, j->ipiv, NU, 0, du, (int)nz)) return free(du), -1;
    j->counts.solves += (int)nz;
    memcpy(dydz, j->y_z, sizeof(double) * ny * nz);
    dj_gemm_acc(j->y_u, ny, NU, du, NU, nz, dydz);
    if (dudz) memcpy(dudz, du, sizeof(double) * NU * nz);
    free(du);
    return 0;
}

int mst_deriv_jac_adjoint(mst_deriv_jac *j, const double *w, double *dfdz)
{
    const size_t ny = j->n_y;
    double lam[NU];
    for (size_t k = 0; k < NU; ++k) {
        double a = 0;
        for (size_t i = 0; i < ny; ++i) a += w[i] * j->y_u[k * ny + i];
        lam[k] = a;
    }
    if (dj_solve(j->lu, j->ipiv, NU, 1, lam, 1)) return -1;
    ++j->counts.solves;
    for (size_t c = 0; c < j->n_z; ++c) {
        double a = 0;
        for (size_t i = 0; i < ny; ++i) a += w[i] * j->y_z[c * ny + i];
        for (size_t k = 0; k < NU; ++k) a -= lam[k] * j->r_z[c * NU + k];
        dfdz[c] = a;
    }
    return 0;
}

int mst_deriv_jac_study(mst_deriv_jac *j, double *dydp)
{
    return mst_deriv_jac_study_state(j, dydp, NULL);
}

int mst_deriv_jac_study_state(mst_deriv_jac *j, double *dydp, double *dqdp)
{
    const size_t np = 2 + j->n_z, ny = j->n_y;
    double *lu = malloc(sizeof(double) * NQ * NQ), *dq = malloc(sizeof(double) * NQ * np);
    int *ipiv = malloc(sizeof(int) * NQ), rc = -1, info = 0;
    const int n = NQ;
    if (!lu || !dq || !ipiv) goto out;
    for (int c = 0; c < NQ; ++c) memcpy(lu + (size_t)c * NQ, j->r_u + (size_t)c * NU, sizeof(double) * NQ);
    dgetrf_(&n, &n, lu, &n, ipiv, &info);
    ++j->counts.factorisations;
    if (info) goto out;
    /* right-hand sides: -(dr_q/dalpha, dr_q/ddelta_e, dr_q/dz) */
    for (size_t c = 0; c < np; ++c) {
        const double *col = c < 2 ? j->r_u + (NQ + c) * NU : j->r_z + (c - 2) * NU;
        for (int i = 0; i < NQ; ++i) dq[c * NQ + i] = -col[i];
    }
    if (dj_solve(lu, ipiv, NQ, 0, dq, (int)np)) goto out;
    j->counts.solves += (int)np;
    /* the explicit part: y's own column of p, then + dy/dq dq */
    memcpy(dydp, j->y_u + (size_t)NQ * ny, sizeof(double) * ny * 2);
    memcpy(dydp + 2 * ny, j->y_z, sizeof(double) * ny * j->n_z);
    dj_gemm_acc(j->y_u, ny, NQ, dq, NQ, np, dydp);
    if (dqdp) memcpy(dqdp, dq, sizeof(double) * NQ * np);
    rc = 0;
out:
    free(lu);
    free(dq);
    free(ipiv);
    return rc;
}
