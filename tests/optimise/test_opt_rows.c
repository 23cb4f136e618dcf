/* test_opt_rows.c: the optimiser's assembled problem (opt_study: KS rows over the load cases, the rotation
 * validity rows, the study's trim residual rows, the declared sparsity) against central differences of its
 * own values, on the a320 case reduced to two load cases (LC01 +2.5 g, LC02 -1 g).
 *
 * For each configuration (nested trim with patch-ks, nested with type-ks, study trim with patch-ks):
 *   - the declared sparsity has no duplicate (row, column) pair;
 *   - along one random direction d (every design variable on its own scale, trim variables 0.01 rad), the
 *     Jacobian values placed at their declared (row, column) times d equal central differences of the
 *     problem's values, Richardson-extrapolated from relative steps 1e-4 and 5e-5 (as deriv.loads: the
 *     criteria's curvature makes plain central differences err at ~5e-5); tolerance max over rows of
 *     |ad - fd| / max(|fd|, 1e-3) < 1e-5, with the point solved to 1e-13 (deriv_test.h: analysis noise
 *     ~1e-12 / 5e-5); the objective's gradient the same way (OWE is linear in x: 1e-8).
 * The design is moved off its bounds first (deriv_interior_design), so every step stays inside them.
 * Usage: test_opt_rows <case dir> <fmu dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deriv_test.h"
#include "opt_study.h"

static void check_config(mst_system *s, const mst_case *c, opt_trim trim, opt_con_mode mode)
{
    char err[4096], what[256];
    mst_point_settings tight;
    deriv_tight_settings(&tight);
    opt_study_settings set = {.objective = OPT_OBJ_OWE, .trim = trim, .load_cases = "LC01,LC02",
                              .constraints = mode, .point = &tight};
    const size_t nx = mst_deriv_n_design(s);
    double *xd = malloc(nx * sizeof *xd);
    mst_deriv_get_design(s, xd, nx, err, sizeof err);
    deriv_interior_design(s, xd, nx);
    mst_deriv_set_design(s, xd, nx, err, sizeof err);
    free(xd);
    opt_study *st = opt_study_create(s, c, &set, err, sizeof err);
    CHECK(st != NULL, err);
    if (!st) return;
    const opt_problem *p = opt_study_problem(st);
    const size_t n = (size_t)p->n, m = (size_t)p->m;
    double *x0 = malloc(n * sizeof *x0), *d = malloc(n * sizeof *d), *xs = malloc(n * sizeof *xs),
           *grad = malloc(n * sizeof *grad), *jv = malloc((size_t)p->nnz * sizeof *jv),
           *g4 = malloc(4 * m * sizeof *g4), *ad = calloc(m, sizeof *ad);
    unsigned char *seen = calloc(m * n, 1);
    memcpy(x0, opt_study_x0(st), n * sizeof *x0);
    unsigned long long seed = 0x9e3779b97f4a7c15ULL + (unsigned long long)(2 * trim + mode);
    deriv_random_direction(x0, d, nx, &seed);
    for (size_t k = nx; k < n; ++k) d[k] = 0.01 * test_rand(&seed);
    int dup = 0;
    for (int q = 0; q < p->nnz; ++q) {
        const size_t at = (size_t)p->jac_row[q] * n + (size_t)p->jac_col[q];
        dup += seen[at];
        seen[at] = 1;
    }
    snprintf(what, sizeof what, "%s/%s: no duplicate (row, column) in the declared sparsity", trim ? "study" : "nested",
             opt_con_mode_name(mode));
    CHECK(dup == 0, what);
    CHECK(p->eval_deriv(p->user, x0, grad, jv) == 0, opt_study_error(st));
    for (int q = 0; q < p->nnz; ++q) ad[p->jac_row[q]] += jv[q] * d[p->jac_col[q]];
    double gd = 0, f4[4];
    for (size_t k = 0; k < n; ++k) gd += grad[k] * d[k];
    const double h = 1e-4, ts[4] = {h, -h, h / 2, -h / 2};
    int ok = 1;
    for (int t = 0; t < 4 && ok; ++t) {
        for (size_t k = 0; k < n; ++k) xs[k] = x0[k] + ts[t] * d[k];
        ok = p->eval(p->user, xs, &f4[t], g4 + (size_t)t * m) == 0;
        CHECK(ok, opt_study_error(st));
    }
    if (ok) {
#define RICH(A, i) ((4.0 * ((A)[2 * m + (i)] - (A)[3 * m + (i)]) / h - ((A)[i] - (A)[m + (i)]) / (2 * h)) / 3.0)
        double worst = 0;
        size_t wr = 0;
        for (size_t r = 0; r < m; ++r) {
            const double fd = RICH(g4, r), e = fabs(ad[r] - fd) / fmax(fabs(fd), 1e-3);
            if (e > worst) worst = e, wr = r;
        }
        char name[128];
        opt_study_constraint_name(st, (int)wr, name, sizeof name);
        const double fo = (4.0 * (f4[2] - f4[3]) / h - (f4[0] - f4[1]) / (2 * h)) / 3.0;
        printf("%s/%s: %zu variables, %zu rows, %d nonzeros; worst row %s: %.10e vs %.10e (rel %.3g); rotation rows "
               "%.6f %.6f; objective %.9e vs %.9e\n",
               trim ? "study" : "nested", opt_con_mode_name(mode), n, m, p->nnz, name, ad[wr], RICH(g4, wr), worst,
               g4[m - (trim ? 6 : 2)], g4[m - (trim ? 5 : 1)], gd, fo);
        snprintf(what, sizeof what, "%s/%s: every row along d = central differences of the problem's values",
                 trim ? "study" : "nested", opt_con_mode_name(mode));
        CHECK(worst < 1e-5, what);
        snprintf(what, sizeof what, "%s/%s: objective gradient along d = central differences", trim ? "study" : "nested",
                 opt_con_mode_name(mode));
        CHECK_REL(gd, fo, 1e-8, 1e-6, what);
    }
    free(x0);
    free(d);
    free(xs);
    free(grad);
    free(jv);
    free(g4);
    free(ad);
    free(seen);
    opt_study_free(&st);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir>\n", argv[0]);
        return 2;
    }
    mst_case *c;
    mst_system *s;
    if (deriv_open(argv[1], argv[2], &c, &s)) return test_summary();
    check_config(s, c, OPT_TRIM_NESTED, OPT_CON_PATCH_KS);
    check_config(s, c, OPT_TRIM_NESTED, OPT_CON_TYPE_KS);
    check_config(s, c, OPT_TRIM_STUDY, OPT_CON_PATCH_KS);
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
