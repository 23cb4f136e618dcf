/* opt_aggregate.h: the optimiser's constraint rows as Kreisselmeier-Steinhauser aggregates of the load cases'
 * per-patch criteria, and the station-rotation validity constraint of each load case.
 *
 * KS (Kreisselmeier & Steinhauser, "Systematic control design by optimizing a vector performance index",
 * IFAC Symp. Computer Aided Design of Control Systems, Zurich, 1979):
 *   KS_rho(g_1..g_n) = g_max + ln(sum_j exp(rho (g_j - g_max))) / rho,   g_max <= KS <= g_max + ln(n) / rho,
 * so KS <= 0 implies every g_j <= 0 (conservative); dKS/dg_j = w_j = exp(rho (g_j - g_max)) / sum (the
 * softmax weights, sum 1). rho = OPT_KS_RHO, the Structure unit's own patch KS weight (fem_a320.c), fixed:
 * the optimiser would otherwise see a moving constraint (Poon & Martins 2007 adapt rho between runs, not
 * inside one; not done here).
 *
 * Modes of the load cases' criteria rows (--constraints):
 *   patches   every per-patch criterion of every load case, one row each (n_lc x 380 rows, the study's
 *             formulation: no aggregation; each row is dense over the design with nested trim);
 *   patch-ks  one row per patch criterion: KS over the load cases (380 rows; over-estimate <= ln(n_lc)/rho);
 *   type-ks   one row per load case and criterion kind (von Mises 152, panel 114, stringer 114 patches):
 *             KS over its patches (3 n_lc rows; over-estimate <= ln(152)/rho).
 * A mode is a list of rows, each a list of members (case k, criterion i); patches is the list of singletons
 * (KS of one value is the value, weight 1).
 *
 * Validity: mst_point refuses a converged state with a station rotation |theta_q| > theta_max (the case's
 * rotation_max; small-rotation structure and load transfer). Stated per load case as
 *   KS_rho over q of (+theta_q / theta_max - 1, -theta_q / theta_max - 1) <= 0,
 * the 60 rotations rx, ry, rz of the 20 stations (both signs: |theta| is not differentiable at 0, the pair
 * is); d/dtheta_q = (w_q+ - w_q-) / theta_max. Over-estimate <= ln(120) / rho of theta_max (a few rotations
 * near the largest in practice: the outer stations bend alike).
 */
#ifndef OPT_AGGREGATE_H
#define OPT_AGGREGATE_H

#include <stddef.h>

#define OPT_NC 380        /* per-patch criteria of one load case: 152 von Mises + 114 panel + 114 stringer */
#define OPT_NC_STRESS 152 /* von Mises patches: 19 elements x 8 walls (mst_deriv_jac.h's order) */
#define OPT_NC_PANEL 114  /* panel buckling patches: 19 x 6; the stringer ones follow */
#define OPT_KS_RHO 80.0   /* -, KS weight: the Structure unit's (fem_a320.c: over-estimate <= ln(n)/rho) */

typedef enum { OPT_CON_PATCHES, OPT_CON_PATCH_KS, OPT_CON_TYPE_KS, OPT_CON_N } opt_con_mode;

/* "patches", "patch-ks", "type-ks"; parse returns -1 for an unknown name. */
const char *opt_con_mode_name(opt_con_mode m);
int opt_con_mode_parse(const char *name, opt_con_mode *m);

typedef struct opt_agg {
    opt_con_mode mode;
    int n_lc;                 /* load cases */
    int n_rows;               /* aggregated rows */
    int *start;               /* n_rows + 1: row r's members are mem_case/mem_crit[start[r] .. start[r+1]-1] */
    int *mem_case, *mem_crit; /* member's load case (0..n_lc-1) and criterion (0..OPT_NC-1) */
    double *w;                /* member's weight dKS/dg at the last opt_agg_eval */
    double rho;               /* -, KS weight */
} opt_agg;

/* The rows of mode over n_lc load cases. 0, or -1 (out of memory). */
int opt_agg_init(opt_agg *a, opt_con_mode mode, int n_lc, double rho);
void opt_agg_free(opt_agg *a);

/* KS_rho of v[0..n-1]; if w is not NULL, its weights dKS/dv (n values, sum 1; w may be v). */
double opt_ks(const double *v, int n, double rho, double *w);

/* The rows' values from the criteria g (case k's criterion i at g[k * stride + i]), into out[n_rows];
 * keeps the weights for opt_agg_jac. */
void opt_agg_eval(opt_agg *a, const double *g, size_t stride, double *out);

/* Row r's derivative over n_col columns from the weights of the last opt_agg_eval: out[c] = sum over members
 * (k, i) of w * dg[k * case_stride + i + crit_stride * c], over the members of load case only_case alone if
 * it is >= 0 (the study formulation's trim columns of that case). */
void opt_agg_jac(const opt_agg *a, int r, int only_case, const double *dg, size_t case_stride, size_t crit_stride,
                 size_t n_col, double *out);

/* Member count of row r and the name of the row ("LC02 g_panel[3,1]", "g_panel[3,1] KS over 10 load
 * cases", "LC02 KS of g_panel"); ids: the load cases' ids. */
void opt_agg_row_name(const opt_agg *a, int r, const char *const *ids, char *buf, size_t len);

/* The validity row of one load case from its rotations rot[n_rot] (rad) and limit theta_max (rad); if
 * drot is not NULL, d row / d rot into drot[n_rot]. */
double opt_rotation_row(const double *rot, int n_rot, double theta_max, double rho, double *drot);

#endif
