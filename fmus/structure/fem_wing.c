/* fem_wing.c: wing-box beam model: assembly, sparse LU (KLU) factorisation, loads, criteria and direct sensitivities.
 *
 * Solver: SuiteSparse KLU on the compressed-column stiffness of the free DOFs (block tridiagonal, 6 x 6
 * blocks; symbolic analysis once per model, numeric factorisation once per design, then any number of
 * multi-right-hand-side solves). KLU rather than CHOLMOD: Debian's CHOLMOD brings OpenMP (libgomp), BLAS,
 * LAPACK and gfortran into the FMU, and libgomp's constructor allocation shows up as a leak whenever an
 * importer dlcloses the FMU under ASan; at 114 DOFs a sparse LU costs the same as a Cholesky.
 *
 * Sensitivities (direct method, exact): K u = f(x, load, nz, fuel) gives, for a seed (dx, dload, dnz, dfuel),
 *   K du = df - (dK/dx . dx) u,
 * with dK from the analytic section derivatives (fem_section_dprops) and fem_beam_dk_mul; criteria are
 * differentiated through stresses, critical stresses and the KS aggregation, all in closed form.
 */
#include "fem_wing.h"

#include <klu.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N_PT 4 /* criterion points per patch */

struct fem_wing {
    fem_wing_def def;
    fem_elem el[FEM_N_ELEM];
    fem_sgeom sg[FEM_N_ELEM];
    double rib_mass[FEM_N_ELEM]; /* kg */
    double tank_total;           /* m^3 */
    int eng_node;                /* engine split between eng_node and eng_node + 1 */
    double eng_w;                /* weight of eng_node + 1 */
    /* design */
    int have_design;
    double x[FEM_NX];
    double xe[FEM_N_ELEM][FEM_N_XE];
    fem_props pr[FEM_N_ELEM];
    double kel[FEM_N_ELEM][144];
    double m_elem[FEM_N_ELEM]; /* kg, structural with allowances */
    /* KS weights of the last analysis (reused by the derivatives, which are linear in them) */
    int have_ks;
    double last_u[FEM_N_DOF];
    double ks_pt[FEM_NC][N_PT];
    double ks_glob[FEM_NC];
    /* Linearisation of the last analysis for the derivatives: per point and kind, KS weight x d(g)/d(s, tau,
     * t, a) (tau's change includes the thickness change); value strains at the element ends. */
    double coef[FEM_N_ELEM][FEM_N_WALL][N_PT][3][4];
    double g_end[FEM_N_ELEM][2][4];
    double tau_v[FEM_N_ELEM][2][FEM_N_WALL][2];
    double v23[FEM_N_ELEM][2];      /* N, shear forces (V2, V3) of the last analysis */
    double v_loc[FEM_N_ELEM][12];   /* local element displacements of the last analysis */
    double dm_dx[FEM_NX];           /* kg per unit x_k: d(m_elem)/dx_k (geometry only) */
    int x_elem[FEM_NX];             /* element of x_k */
    int have_dp_unit;               /* dp_unit valid for the current design */
    fem_props dp_unit[FEM_NX];      /* d(section properties)/dx_k (properties are linear maps of dx) */
    double dq_unit[FEM_NX][2][FEM_N_WALL][2]; /* d(unit shear flows)/dx_k */
    double qhat[FEM_N_ELEM][2][FEM_N_WALL][2]; /* unit shear flows at the wall end points (1/m) */
    /* KLU: fixed compressed-column pattern of K over the free DOFs */
    int ap[FEM_N_FREE + 1];
    int ai[FEM_N_FREE * 18];
    double ax[FEM_N_FREE * 18];
    klu_common kc;
    klu_symbolic *sym;
    klu_numeric *num;
};

static void set_err(char *err, size_t n, const char *fmt, ...)
{
    if (!err || n == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

int fem_x_index(int e, int j)
{
    if (j < FEM_N_SKIN) return e * FEM_N_SKIN + j;
    if (j < FEM_N_WALL) return FEM_NX_SKIN + 2 * e + (j - FEM_N_SKIN);
    return FEM_NX_SKIN + FEM_NX_SPAR + e * FEM_N_SKIN + (j - FEM_N_WALL);
}

void fem_x_bounds(int k, double *lo, double *hi)
{
    if (k < FEM_NX_SKIN + FEM_NX_SPAR) {
        *lo = FEM_T_MIN;
        *hi = FEM_T_MAX;
    } else {
        *lo = FEM_A_MIN;
        *hi = FEM_A_MAX;
    }
}

fem_wing *fem_wing_create(const fem_wing_def *def, char *err, size_t err_len)
{
    fem_wing *w = calloc(1, sizeof *w);
    if (!w) {
        set_err(err, err_len, "fem_wing_create: out of memory");
        return NULL;
    }
    w->def = *def;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        if (fem_beam_frame(&w->el[e], def->p[e], def->p[e + 1]) != 0) {
            set_err(err, err_len, "fem_wing_create: element %d: nodes coincide or axis along x", e);
            free(w);
            return NULL;
        }
        if (fem_sgeom_init(&w->sg[e], &def->box[e], def->stringer_pitch) != 0) {
            set_err(err, err_len,
                    "fem_wing_create: element %d: degenerate box (width %g m, heights %g / %g m, pitch %g m)", e,
                    def->box[e].xi_f - def->box[e].xi_r, def->box[e].zf_up - def->box[e].zf_lo,
                    def->box[e].zr_up - def->box[e].zr_lo, def->stringer_pitch);
            free(w);
            return NULL;
        }
        w->rib_mass[e] = def->mat.rho * def->rib_t_eq * w->sg[e].a_enc * w->el[e].len / def->rib_pitch;
        w->tank_total += def->tank_vol[e];
    }
    for (int e = 0; e < FEM_N_ELEM; ++e)
        for (int j = 0; j < FEM_N_XE; ++j) {
            const int k = fem_x_index(e, j);
            const double v = j < FEM_N_WALL ? w->sg[e].len[j] : (double)w->sg[e].n_str[j - FEM_N_WALL];
            w->dm_dx[k] = (1.0 + def->fastener_frac) * def->mat.rho * w->el[e].len * v;
            w->x_elem[k] = e;
        }
    w->eng_node = -1;
    if (def->engine_mass > 0.0) {
        for (int i = 0; i + 1 < FEM_N_NODE; ++i)
            if (def->engine_p[1] >= def->p[i][1] && def->engine_p[1] <= def->p[i + 1][1]) {
                w->eng_node = i;
                w->eng_w = (def->engine_p[1] - def->p[i][1]) / (def->p[i + 1][1] - def->p[i][1]);
                break;
            }
        if (w->eng_node < 0) {
            set_err(err, err_len, "fem_wing_create: engine at y = %g m lies outside the stations", def->engine_p[1]);
            free(w);
            return NULL;
        }
    }
    /* Pattern: column of free DOF (node n, dof d) has the rows of nodes n-1..n+1 that are free. */
    int nnz = 0;
    for (int c = 0; c < FEM_N_FREE; ++c) {
        const int n = c / 6 + 1;
        w->ap[c] = nnz;
        for (int m = n - 1; m <= n + 1; ++m)
            if (m >= 1 && m < FEM_N_NODE)
                for (int d = 0; d < 6; ++d) w->ai[nnz++] = 6 * (m - 1) + d;
    }
    w->ap[FEM_N_FREE] = nnz;
    klu_defaults(&w->kc);
    w->sym = klu_analyze(FEM_N_FREE, w->ap, w->ai, &w->kc);
    if (!w->sym) {
        set_err(err, err_len, "fem_wing_create: KLU symbolic analysis failed (status %d)", w->kc.status);
        free(w);
        return NULL;
    }
    return w;
}

void fem_wing_free(fem_wing **w)
{
    if (!w || !*w) return;
    if ((*w)->num) klu_free_numeric(&(*w)->num, &(*w)->kc);
    if ((*w)->sym) klu_free_symbolic(&(*w)->sym, &(*w)->kc);
    free(*w);
    *w = NULL;
}

const fem_wing_def *fem_wing_get_def(const fem_wing *w) { return &w->def; }
const fem_elem *fem_wing_elem(const fem_wing *w, int e) { return &w->el[e]; }
const fem_sgeom *fem_wing_sgeom(const fem_wing *w, int e) { return &w->sg[e]; }
const fem_props *fem_wing_props(const fem_wing *w, int e) { return &w->pr[e]; }

double fem_wing_box_mass(const fem_wing *w)
{
    double m = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) m += w->def.mat.rho * w->pr[e].vol_per_len * w->el[e].len;
    return m;
}

double fem_wing_rib_mass(const fem_wing *w)
{
    double m = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) m += w->rib_mass[e];
    return m;
}

double fem_wing_sec_mass(const fem_wing *w)
{
    double m = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) m += w->def.sec_mass[e];
    return m;
}

int fem_wing_set_design(fem_wing *w, const double *x, char *err, size_t err_len)
{
    for (int k = 0; k < FEM_NX; ++k) {
        double lo, hi;
        fem_x_bounds(k, &lo, &hi);
        if (!(x[k] >= lo && x[k] <= hi)) {
            set_err(err, err_len, "fem_wing_set_design: x[%d] = %g outside [%g, %g]", k, x[k], lo, hi);
            return -1;
        }
    }
    memcpy(w->x, x, sizeof w->x);
    const fem_material *m = &w->def.mat;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        for (int j = 0; j < FEM_N_XE; ++j) w->xe[e][j] = x[fem_x_index(e, j)];
        fem_section_props(&w->sg[e], w->xe[e], &w->pr[e]);
        fem_section_shear_flow(&w->sg[e], w->xe[e], &w->pr[e], NULL, NULL, w->qhat[e], NULL);
        fem_beam_stiffness(&w->el[e], &w->pr[e], m->e_mod, m->g_mod, w->kel[e]);
        w->m_elem[e] = (1.0 + w->def.fastener_frac) * m->rho * w->pr[e].vol_per_len * w->el[e].len +
                       w->rib_mass[e] + w->def.sec_mass[e];
    }
    /* Scatter the element matrices into the fixed pattern (column c: rows of nodes n-1..n+1). */
    memset(w->ax, 0, sizeof w->ax);
    for (int e = 0; e < FEM_N_ELEM; ++e)
        for (int bb = 0; bb < 12; ++bb) {
            const int gc = 6 * e + bb - 6; /* global free column */
            if (gc < 0) continue;
            for (int aa = 0; aa < 12; ++aa) {
                const int gr = 6 * e + aa - 6;
                if (gr < 0) continue;
                int q = w->ap[gc];
                while (w->ai[q] != gr) ++q; /* present by construction */
                w->ax[q] += w->kel[e][12 * aa + bb];
            }
        }
    if (w->num) klu_free_numeric(&w->num, &w->kc);
    w->num = klu_factor(w->ap, w->ai, w->ax, w->sym, &w->kc);
    if (!w->num || w->kc.status != KLU_OK) {
        set_err(err, err_len, "fem_wing_set_design: stiffness factorisation failed (KLU status %d%s)", w->kc.status,
                w->kc.status == KLU_SINGULAR ? ": singular stiffness" : "");
        if (w->num) klu_free_numeric(&w->num, &w->kc);
        w->have_design = 0;
        return -1;
    }
    w->have_design = 1;
    w->have_ks = 0;
    w->have_dp_unit = 0;
    return 0;
}

void fem_wing_node_mass(const fem_wing *w, double fuel, double m_struct[FEM_N_NODE], double m_fuel[FEM_N_NODE])
{
    for (int i = 0; i < FEM_N_NODE; ++i) m_struct[i] = m_fuel[i] = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        m_struct[e] += 0.5 * w->m_elem[e];
        m_struct[e + 1] += 0.5 * w->m_elem[e];
        const double mf = w->tank_total > 0.0 ? fuel * w->def.tank_vol[e] / w->tank_total : 0.0;
        m_fuel[e] += 0.5 * mf;
        m_fuel[e + 1] += 0.5 * mf;
    }
}

/* Adds the engine's inertia force (0, 0, fz) at its centre of gravity, split between two stations with the
 * moment of each share about its station. */
static void engine_load(const fem_wing *w, double fz, double *f)
{
    if (w->eng_node < 0) return;
    for (int s = 0; s < 2; ++s) {
        const int n = w->eng_node + s;
        const double share = s ? w->eng_w : 1.0 - w->eng_w, fzs = share * fz;
        const double r[3] = {w->def.engine_p[0] - w->def.p[n][0], w->def.engine_p[1] - w->def.p[n][1],
                             w->def.engine_p[2] - w->def.p[n][2]};
        f[6 * n + 2] += fzs;
        f[6 * n + 3] += r[1] * fzs; /* r x (0, 0, fz) */
        f[6 * n + 4] -= r[0] * fzs;
    }
}

/* Load vector (body axes, all nodes). */
static void load_vector(const fem_wing *w, const double *load, double nz, double fuel, double *f)
{
    double ms[FEM_N_NODE], mf[FEM_N_NODE];
    fem_wing_node_mass(w, fuel, ms, mf);
    memcpy(f, load, FEM_N_DOF * sizeof(double));
    for (int i = 0; i < FEM_N_NODE; ++i) f[6 * i + 2] -= nz * FEM_G * (ms[i] + mf[i]);
    engine_load(w, -nz * FEM_G * w->def.engine_mass, f);
}

/* Derivative of the load vector along a seed. */
static void dload_vector(const fem_wing *w, const double *load, double nz, double fuel, const fem_seed *s,
                         double *df)
{
    (void)load;
    double ms[FEM_N_NODE], mf[FEM_N_NODE];
    fem_wing_node_mass(w, fuel, ms, mf);
    memcpy(df, s->dload, FEM_N_DOF * sizeof(double));
    double dme[FEM_N_ELEM] = {0};
    for (int k = 0; k < FEM_NX; ++k)
        if (s->dx[k] != 0.0) dme[w->x_elem[k]] += w->dm_dx[k] * s->dx[k];
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        const double dm = dme[e];
        const double dmf = w->tank_total > 0.0 ? s->dfuel * w->def.tank_vol[e] / w->tank_total : 0.0;
        const double d = -nz * FEM_G * 0.5 * (dm + dmf);
        df[6 * e + 2] += d;
        df[6 * (e + 1) + 2] += d;
    }
    for (int i = 0; i < FEM_N_NODE; ++i) df[6 * i + 2] -= s->dnz * FEM_G * (ms[i] + mf[i]);
    engine_load(w, -s->dnz * FEM_G * w->def.engine_mass, df);
}

/* Solves K u = b for n right-hand sides given on all DOFs (node-0 entries ignored; u at node 0 = 0). */
static int solve(fem_wing *w, int n, const double *b, double *u, char *err, size_t err_len)
{
    double *bx = malloc(sizeof(double) * FEM_N_FREE * (size_t)n);
    if (!bx) {
        set_err(err, err_len, "fem_wing: out of memory for %d right-hand sides", n);
        return -1;
    }
    for (int c = 0; c < n; ++c)
        memcpy(bx + (size_t)c * FEM_N_FREE, b + (size_t)c * FEM_N_DOF + 6, FEM_N_FREE * sizeof(double));
    if (!klu_solve(w->sym, w->num, FEM_N_FREE, n, bx, &w->kc)) {
        set_err(err, err_len, "fem_wing: KLU solve failed (status %d)", w->kc.status);
        free(bx);
        return -1;
    }
    for (int c = 0; c < n; ++c) {
        double *uc = u + (size_t)c * FEM_N_DOF;
        memset(uc, 0, 6 * sizeof(double));
        memcpy(uc + 6, bx + (size_t)c * FEM_N_FREE, FEM_N_FREE * sizeof(double));
    }
    free(bx);
    return 0;
}

/* ---- criteria ---- */

static const double str_shape = 5.0 / 6.0; /* I_s / A_s^2 of the Z stringer (fem_wing.h) */

/* The three criteria at one point (g[0] von Mises, g[1] panel, g[2] stringer) and the coefficients of their
 * derivatives w.r.t. (s, tau, t, a): dg = c . (ds, dtau, dt, da). Webs have no panel/stringer criteria. */
static void point_crit(const fem_wing *w, const fem_sgeom *g, int wall, const double *xe, double s, double tau,
                       double v[3], double c[3][4])
{
    const fem_material *m = &w->def.mat;
    memset(c, 0, 12 * sizeof(double));
    /* von Mises with a 1 Pa floor inside the root so that an unloaded wall stays differentiable. */
    const double vm = sqrt(s * s + 3.0 * tau * tau + 1.0);
    v[0] = m->sf * vm / m->sigma_y - 1.0;
    c[0][0] = m->sf * s / (vm * m->sigma_y);
    c[0][1] = m->sf * 3.0 * tau / (vm * m->sigma_y);
    v[1] = v[2] = 0.0;
    if (wall >= FEM_N_SKIN) return;
    const double t = xe[wall], a = xe[FEM_N_WALL + wall], b = g->bay[wall], ar = w->def.rib_pitch;
    const double plate = M_PI * M_PI * m->e_mod / (12.0 * (1.0 - m->nu * m->nu)) * (t / b) * (t / b);
    const double scr = 4.0 * plate, tcr = (5.34 + 4.0 * (b / ar) * (b / ar)) * plate;
    const double rs = m->sf * tau / tcr;
    v[1] = m->sf * (-s) / scr + rs * rs - 1.0;
    /* s_cr, tau_cr ~ t^2: d(1/s_cr)/dt = -2 / (t s_cr). */
    c[1][0] = -m->sf / scr;
    c[1][1] = 2.0 * rs * m->sf / tcr;
    c[1][2] = m->sf * s * 2.0 / (t * scr) - 2.0 * rs * m->sf * tau * 2.0 / (t * tcr);
    const double se = M_PI * M_PI * m->e_mod * str_shape * a / (ar * ar); /* ~ a */
    v[2] = m->sf * (-s) / se - 1.0;
    c[2][0] = -m->sf / se;
    c[2][3] = m->sf * s / (a * se);
}

/* KS aggregate and its weights. */
static double ks_agg(const double *g, int n, double rho, double *wts)
{
    double gm = g[0];
    for (int i = 1; i < n; ++i)
        if (g[i] > gm) gm = g[i];
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        wts[i] = exp(rho * (g[i] - gm));
        sum += wts[i];
    }
    for (int i = 0; i < n; ++i) wts[i] /= sum;
    return gm + log(sum) / rho;
}

/* Stresses of element e at the wall end points of both element ends: s[end][wall][k], tau[end][wall][k]
 * (k = 0 at pa, 1 at pb). Also the end strains g[end][4] and the shear forces v[2] = (V2, V3). Shear flow:
 * V2 q_x + V3 q_z (unit flows of fem_section_shear_flow, through the shear centre) + the torsion flow
 * M1 / (2 A_enc) circulating (M1 is the torque about the shear centre). */
static void elem_stress(const fem_wing *w, int e, const double *u, double s[2][FEM_N_WALL][2],
                        double tau[2][FEM_N_WALL][2], double gend[2][4], double v[2])
{
    const fem_elem *el = &w->el[e];
    const fem_props *p = &w->pr[e];
    const fem_sgeom *g = &w->sg[e];
    const double E = w->def.mat.e_mod, G = w->def.mat.g_mod;
    fem_beam_strain(el, p, u + 6 * e, 0.0, gend[0]);
    fem_beam_strain(el, p, u + 6 * e, el->len, gend[1]);
    /* Curvature gradients (constant in the element) give the shear forces V3 = dM2/ds, V2 = -dM3/ds. */
    const double k2p = (gend[1][2] - gend[0][2]) / el->len, k3p = (gend[1][3] - gend[0][3]) / el->len;
    v[1] = E * (p->i_zz * k2p - p->i_xz * k3p);
    v[0] = -E * (-p->i_xz * k2p + p->i_xx * k3p);
    for (int end = 0; end < 2; ++end) {
        const double *gg = gend[end];
        const double qt = G * p->j * gg[1] / (2.0 * g->a_enc);
        for (int wl = 0; wl < FEM_N_WALL; ++wl) {
            const double t = w->xe[e][wl], sg = fem_section_wall_ccw(wl);
            for (int k = 0; k < 2; ++k) {
                const double *pt = k ? g->pb[wl] : g->pa[wl];
                const double dz = pt[1] - p->zeta_c, dxi = pt[0] - p->xi_c;
                s[end][wl][k] = E * (gg[0] + gg[2] * dz - gg[3] * dxi);
                tau[end][wl][k] = (v[0] * w->qhat[e][0][wl][k] + v[1] * w->qhat[e][1][wl][k] + sg * qt) / t;
            }
        }
    }
}

void fem_wing_wall_stress(const fem_wing *w, const fem_result *r, int e, int wall, double s[4], double tau[4])
{
    double sv[2][FEM_N_WALL][2], tv[2][FEM_N_WALL][2], gend[2][4], v[2];
    elem_stress(w, e, r->u, sv, tv, gend, v);
    for (int end = 0; end < 2; ++end)
        for (int k = 0; k < 2; ++k) {
            s[2 * end + k] = sv[end][wall][k];
            tau[2 * end + k] = tv[end][wall][k];
        }
}

/* Criteria of all patches into r; stores in w the linearisation that criteria_deriv uses (KS weights times
 * point-criterion coefficients, end strains, shear stresses, shear forces). */
static void criteria(fem_wing *w, const double *u, fem_result *r)
{
    memset(w->coef, 0, sizeof w->coef); /* webs: no panel or stringer coefficients */
    const double rho = w->def.ks_rho;
    static const int n_kind[3] = {FEM_NC_VM, FEM_NC_PANEL, FEM_NC_STR};
    const int off[3] = {0, FEM_NC_VM, FEM_NC_VM + FEM_NC_PANEL};
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        double s[2][FEM_N_WALL][2], tau[2][FEM_N_WALL][2];
        elem_stress(w, e, u, s, tau, w->g_end[e], w->v23[e]);
        fem_beam_local(&w->el[e], u + 6 * e, w->v_loc[e]);
        memcpy(w->tau_v[e], tau, sizeof tau);
        for (int wl = 0; wl < FEM_N_WALL; ++wl) {
            double gv[3][N_PT], cf[N_PT][3][4];
            for (int pt = 0; pt < N_PT; ++pt) {
                double v3[3];
                point_crit(w, &w->sg[e], wl, w->xe[e], s[pt / 2][wl][pt % 2], tau[pt / 2][wl][pt % 2], v3, cf[pt]);
                for (int kind = 0; kind < 3; ++kind) gv[kind][pt] = v3[kind];
            }
            for (int kind = 0; kind < 3; ++kind) {
                if (kind > 0 && wl >= FEM_N_SKIN) continue;
                const int idx = off[kind] + e * (kind ? FEM_N_SKIN : FEM_N_WALL) + wl;
                r->crit[idx] = ks_agg(gv[kind], N_PT, rho, w->ks_pt[idx]);
                for (int pt = 0; pt < N_PT; ++pt)
                    for (int q = 0; q < 4; ++q) w->coef[e][wl][pt][kind][q] = w->ks_pt[idx][pt] * cf[pt][kind][q];
            }
        }
    }
    for (int kind = 0; kind < 3; ++kind)
        r->ks[kind] = ks_agg(r->crit + off[kind], n_kind[kind], rho, w->ks_glob + off[kind]);
    memcpy(w->last_u, u, sizeof w->last_u);
    w->have_ks = 1;
}

/* Section-property and unit-shear-flow derivatives of element e along dxe from the per-variable tables
 * (exact: both are linear in dxe). The tables are built on the first derivative request after a design
 * change. */
static void table_dprops(const fem_wing *w, int e, const double *dxe, fem_props *dp, double dq[2][FEM_N_WALL][2])
{
    memset(dp, 0, sizeof *dp);
    if (dq) memset(dq, 0, sizeof(double) * 4 * FEM_N_WALL);
    for (int j = 0; j < FEM_N_XE; ++j) {
        if (dxe[j] == 0.0) continue;
        const int k = fem_x_index(e, j);
        const fem_props *u = &w->dp_unit[k];
        const double c = dxe[j];
        dp->area += c * u->area;
        dp->vol_per_len += c * u->vol_per_len;
        dp->xi_c += c * u->xi_c;
        dp->zeta_c += c * u->zeta_c;
        dp->i_xx += c * u->i_xx;
        dp->i_zz += c * u->i_zz;
        dp->i_xz += c * u->i_xz;
        dp->j += c * u->j;
        dp->xi_s += c * u->xi_s;
        dp->zeta_s += c * u->zeta_s;
        if (dq)
            for (int a = 0; a < 2; ++a)
                for (int wl = 0; wl < FEM_N_WALL; ++wl)
                    for (int i = 0; i < 2; ++i) dq[a][wl][i] += c * w->dq_unit[k][a][wl][i];
    }
}

static void build_dp_table(fem_wing *w)
{
    for (int e = 0; e < FEM_N_ELEM; ++e)
        for (int j = 0; j < FEM_N_XE; ++j) {
            double dxe[FEM_N_XE] = {0}, q[2][FEM_N_WALL][2];
            dxe[j] = 1.0;
            const int k = fem_x_index(e, j);
            fem_section_dprops(&w->sg[e], w->xe[e], &w->pr[e], dxe, &w->dp_unit[k]);
            fem_section_shear_flow(&w->sg[e], w->xe[e], &w->pr[e], dxe, &w->dp_unit[k], q, w->dq_unit[k]);
        }
    w->have_dp_unit = 1;
}

/* Derivatives of the criteria of element e into crit (the fem_result layout) for a seed (du, dx) from the
 * stored linearisation: no transcendental functions or divisions per point. Only du at the element's two
 * nodes and dx of its own variables enter. */
static void criteria_deriv_elem(const fem_wing *w, int e, const double *du, const double *dx, double *crit)
{
    const double E = w->def.mat.e_mod, G = w->def.mat.g_mod;
    const int off[3] = {0, FEM_NC_VM, FEM_NC_VM + FEM_NC_PANEL};
    const fem_elem *el = &w->el[e];
    const fem_props *p = &w->pr[e];
    const fem_sgeom *g = &w->sg[e];
    double dxe[FEM_N_XE];
    int any = 0;
    for (int j = 0; j < FEM_N_XE; ++j) {
        dxe[j] = dx[fem_x_index(e, j)];
        any |= dxe[j] != 0.0;
    }
    fem_props dp;
    double dqh[2][FEM_N_WALL][2];
    if (any) table_dprops(w, e, dxe, &dp, dqh);
    else {
        memset(&dp, 0, sizeof dp);
        memset(dqh, 0, sizeof dqh);
    }
    double dg[2][4];
    fem_beam_dstrain_ends(el, p, &dp, w->v_loc[e], du + 6 * e, dg);
    const double(*gv)[4] = (const double(*)[4])w->g_end[e];
    const double k2p = (gv[1][2] - gv[0][2]) / el->len, k3p = (gv[1][3] - gv[0][3]) / el->len;
    const double dk2p = (dg[1][2] - dg[0][2]) / el->len, dk3p = (dg[1][3] - dg[0][3]) / el->len;
    const double dv3 = E * (dp.i_zz * k2p + p->i_zz * dk2p - dp.i_xz * k3p - p->i_xz * dk3p);
    const double dv2 = -E * (-dp.i_xz * k2p - p->i_xz * dk2p + dp.i_xx * k3p + p->i_xx * dk3p);
    const double v2 = w->v23[e][0], v3 = w->v23[e][1];
    double acc[FEM_N_WALL][3];
    memset(acc, 0, sizeof acc);
    for (int end = 0; end < 2; ++end) {
        const double dqt = G * (dp.j * gv[end][1] + p->j * dg[end][1]) / (2.0 * g->a_enc);
        for (int wl = 0; wl < FEM_N_WALL; ++wl) {
            const double t = w->xe[e][wl], dt = dxe[wl], sg = fem_section_wall_ccw(wl);
            const double da = wl < FEM_N_SKIN ? dxe[FEM_N_WALL + wl] : 0.0;
            for (int k = 0; k < 2; ++k) {
                const double dq = dv2 * w->qhat[e][0][wl][k] + v2 * dqh[0][wl][k] + dv3 * w->qhat[e][1][wl][k] +
                                  v3 * dqh[1][wl][k] + sg * dqt;
                const double dtau = (dq - w->tau_v[e][end][wl][k] * dt) / t;
                const double *pt = k ? g->pb[wl] : g->pa[wl];
                const double dz = pt[1] - p->zeta_c, dxi = pt[0] - p->xi_c;
                const double ds = E * (dg[end][0] + dg[end][2] * dz - dg[end][3] * dxi - gv[end][2] * dp.zeta_c +
                                       gv[end][3] * dp.xi_c);
                const double(*c)[4] = (const double(*)[4])w->coef[e][wl][2 * end + k];
                for (int kind = 0; kind < 3; ++kind)
                    acc[wl][kind] += c[kind][0] * ds + c[kind][1] * dtau + c[kind][2] * dt + c[kind][3] * da;
            }
        }
    }
    for (int wl = 0; wl < FEM_N_WALL; ++wl)
        for (int kind = 0; kind < 3; ++kind) {
            if (kind > 0 && wl >= FEM_N_SKIN) continue;
            crit[off[kind] + e * (kind ? FEM_N_SKIN : FEM_N_WALL) + wl] = acc[wl][kind];
        }
}

/* KS aggregates' derivatives from the criteria derivatives in dr (the aggregation is linear in them). */
static void ks_deriv(const fem_wing *w, fem_result *dr)
{
    const int off[3] = {0, FEM_NC_VM, FEM_NC_VM + FEM_NC_PANEL};
    static const int n_kind[3] = {FEM_NC_VM, FEM_NC_PANEL, FEM_NC_STR};
    for (int kind = 0; kind < 3; ++kind) {
        double d = 0.0;
        for (int i = 0; i < n_kind[kind]; ++i) d += w->ks_glob[off[kind] + i] * dr->crit[off[kind] + i];
        dr->ks[kind] = d;
    }
}

int fem_wing_analyse(fem_wing *w, const double *load, double nz, double fuel, fem_result *r, char *err,
                     size_t err_len)
{
    if (!w->have_design) {
        set_err(err, err_len, "fem_wing_analyse: no valid design set");
        return -1;
    }
    if (!(fuel >= 0.0 && fuel <= w->def.fuel_capacity)) {
        set_err(err, err_len, "fem_wing_analyse: fuel_wing = %g kg outside [0, %g]", fuel, w->def.fuel_capacity);
        return -1;
    }
    double f[FEM_N_DOF];
    load_vector(w, load, nz, fuel, f);
    if (solve(w, 1, f, r->u, err, err_len) != 0) return -1;
    r->mass = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) r->mass += w->m_elem[e];
    r->tip_defl = r->u[6 * (FEM_N_NODE - 1) + 2];
    r->tip_twist = r->u[6 * (FEM_N_NODE - 1) + 4];
    /* Clamp reaction: element 0's end force at node 0 minus the load applied there. */
    for (int i = 0; i < 6; ++i) {
        double s = 0.0;
        for (int k = 0; k < 12; ++k) s += w->kel[0][12 * i + k] * r->u[k];
        r->reaction[i] = s - f[i];
    }
    criteria(w, r->u, r);
    return 0;
}

/* Checks that the derivatives may use the stored linearisation of r, and builds the per-variable tables. */
static int deriv_ready(fem_wing *w, const fem_result *r, const char *who, char *err, size_t err_len)
{
    if (!w->have_design) {
        set_err(err, err_len, "%s: no valid design set", who);
        return -1;
    }
    if (!w->have_ks || memcmp(w->last_u, r->u, sizeof w->last_u) != 0) {
        set_err(err, err_len, "%s: r is not the result of the last fem_wing_analyse on this model", who);
        return -1;
    }
    if (!w->have_dp_unit) build_dp_table(w);
    return 0;
}

/* Right-hand side df - (dK . dx) u of the direct method for one seed, on all DOFs. */
static void seed_rhs(const fem_wing *w, const double *load, double nz, double fuel, const double *u,
                     const fem_seed *seed, double *b)
{
    const fem_material *m = &w->def.mat;
    dload_vector(w, load, nz, fuel, seed, b);
    /* - dK u, element by element, only where the seed touches the element's variables. */
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        double dxe[FEM_N_XE];
        int any = 0;
        for (int j = 0; j < FEM_N_XE; ++j) {
            dxe[j] = seed->dx[fem_x_index(e, j)];
            any |= dxe[j] != 0.0;
        }
        if (!any) continue;
        fem_props dp;
        double out[12];
        table_dprops(w, e, dxe, &dp, NULL);
        fem_beam_dk_mul(&w->el[e], &w->pr[e], &dp, m->e_mod, m->g_mod, u + 6 * e, out);
        for (int k = 0; k < 12; ++k) b[6 * e + k] -= out[k];
    }
}

/* The results other than the criteria and KS for seed s with displacement derivative du. */
static void deriv_fill(const fem_wing *w, const fem_seed *s, const double *du, fem_result *d)
{
    memcpy(d->u, du, sizeof d->u);
    d->mass = 0.0;
    for (int k = 0; k < FEM_NX; ++k) d->mass += w->dm_dx[k] * s->dx[k];
    d->tip_defl = du[6 * (FEM_N_NODE - 1) + 2];
    d->tip_twist = du[6 * (FEM_N_NODE - 1) + 4];
    memset(d->reaction, 0, sizeof d->reaction);
}

/* fem_wing_derivative and, without the criteria, fem_wing_derivative_motions. */
static int derivative(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                      const fem_seed *seeds, fem_result *dr, int criteria, const char *who, char *err, size_t err_len)
{
    if (deriv_ready(w, r, who, err, err_len) != 0) return -1;
    if (n <= 0) return 0;
    double *rhs = malloc(sizeof(double) * FEM_N_DOF * (size_t)n);
    double *du = malloc(sizeof(double) * FEM_N_DOF * (size_t)n);
    if (!rhs || !du) {
        free(rhs);
        free(du);
        set_err(err, err_len, "%s: out of memory for %d seeds", who, n);
        return -1;
    }
    for (int c = 0; c < n; ++c) seed_rhs(w, load, nz, fuel, r->u, &seeds[c], rhs + (size_t)c * FEM_N_DOF);
    int rc = solve(w, n, rhs, du, err, err_len);
    if (rc == 0)
        for (int c = 0; c < n; ++c) {
            const double *duc = du + (size_t)c * FEM_N_DOF;
            deriv_fill(w, &seeds[c], duc, &dr[c]);
            memset(dr[c].crit, 0, sizeof dr[c].crit);
            memset(dr[c].ks, 0, sizeof dr[c].ks);
            if (!criteria) continue;
            for (int e = 0; e < FEM_N_ELEM; ++e) criteria_deriv_elem(w, e, duc, seeds[c].dx, dr[c].crit);
            ks_deriv(w, &dr[c]);
        }
    free(rhs);
    free(du);
    return rc;
}

int fem_wing_derivative(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                        const fem_seed *seeds, fem_result *dr, char *err, size_t err_len)
{
    return derivative(w, load, nz, fuel, r, n, seeds, dr, 1, "fem_wing_derivative", err, err_len);
}

int fem_wing_derivative_motions(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                                const fem_seed *seeds, fem_result *dr, char *err, size_t err_len)
{
    return derivative(w, load, nz, fuel, r, n, seeds, dr, 0, "fem_wing_derivative_motions", err, err_len);
}

int fem_wing_tank_last(const fem_wing *w)
{
    int last = -1;
    for (int e = 0; e < FEM_N_ELEM; ++e)
        if (w->def.tank_vol[e] > 0.0) last = e;
    return last;
}

/* Level of the seed components (fem_wing.h): the design of element l and the loads at node l + 1 are level
 * l; nz the outermost level; fuel_wing the last tank element's; the loads at node 0 no level (they act on
 * the clamp and move nothing). Copies the components of level l of s into part (zeroed first); returns
 * whether any is nonzero. */
static int seed_level(const fem_wing *w, const fem_seed *s, int l, fem_seed *part)
{
    memset(part, 0, sizeof *part);
    int any = 0;
    for (int j = 0; j < FEM_N_XE; ++j) {
        const int k = fem_x_index(l, j);
        part->dx[k] = s->dx[k];
        any |= s->dx[k] != 0.0;
    }
    for (int d = 0; d < 6; ++d) {
        part->dload[6 * (l + 1) + d] = s->dload[6 * (l + 1) + d];
        any |= s->dload[6 * (l + 1) + d] != 0.0;
    }
    if (l == FEM_N_ELEM - 1) {
        part->dnz = s->dnz;
        any |= s->dnz != 0.0;
    }
    if (l == fem_wing_tank_last(w)) {
        part->dfuel = s->dfuel;
        any |= s->dfuel != 0.0;
    }
    return any;
}

int fem_wing_derivative_split(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                              const fem_seed *seeds, fem_result *dr, char *err, size_t err_len)
{
    if (deriv_ready(w, r, "fem_wing_derivative_split", err, err_len) != 0) return -1;
    if (n <= 0) return 0;
    /* level[c * N_ELEM + l]: column of seed c's level-l part in rhs / du, or -1 when that part is empty */
    const size_t n_lev = (size_t)n * FEM_N_ELEM;
    int *col = malloc(sizeof(int) * n_lev);
    double *rhs = malloc(sizeof(double) * FEM_N_DOF * n_lev);
    double *du = malloc(sizeof(double) * FEM_N_DOF * n_lev);
    fem_seed *part = malloc(sizeof *part);
    if (!col || !rhs || !du || !part) {
        free(col);
        free(rhs);
        free(du);
        free(part);
        set_err(err, err_len, "fem_wing_derivative_split: out of memory for %d seeds", n);
        return -1;
    }
    int n_col = 0;
    for (int c = 0; c < n; ++c)
        for (int l = 0; l < FEM_N_ELEM; ++l) {
            col[(size_t)c * FEM_N_ELEM + l] = -1;
            if (!seed_level(w, &seeds[c], l, part)) continue;
            seed_rhs(w, load, nz, fuel, r->u, part, rhs + (size_t)n_col * FEM_N_DOF);
            col[(size_t)c * FEM_N_ELEM + l] = n_col++;
        }
    int rc = n_col > 0 ? solve(w, n_col, rhs, du, err, err_len) : 0;
    for (int c = 0; c < n && rc == 0; ++c) {
        /* Suffix sums from the tip inwards: at element e, acc = the response to the levels >= e, all that
         * element e's criteria depend on; element e's criteria are exactly zero while no level >= e is set. */
        double acc[FEM_N_DOF];
        int started = 0;
        memset(acc, 0, sizeof acc);
        memset(dr[c].crit, 0, sizeof dr[c].crit);
        for (int e = FEM_N_ELEM - 1; e >= 0; --e) {
            const int q = col[(size_t)c * FEM_N_ELEM + e];
            if (q >= 0) {
                const double *d = du + (size_t)q * FEM_N_DOF;
                for (int i = 0; i < FEM_N_DOF; ++i) acc[i] += d[i];
                started = 1;
            }
            if (started) criteria_deriv_elem(w, e, acc, seeds[c].dx, dr[c].crit);
        }
        deriv_fill(w, &seeds[c], acc, &dr[c]);
        ks_deriv(w, &dr[c]);
    }
    free(col);
    free(rhs);
    free(du);
    free(part);
    return rc;
}
