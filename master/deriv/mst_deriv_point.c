/* mst_deriv_point.c: the point adjoint: the interface Jacobian formed at the converged point, then one
 * transposed solve for f = sum_k w[k] out_k (mst_deriv_point.h). */
#include "mst_deriv_point.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_deriv_jac.h"

int mst_deriv_point_adjoint(mst_system *s, const mst_point_in *in, const mst_point_settings *set,
                            const double w[MST_DPT_N_OUT], double d_in[MST_DPT_N_IN], double *d_x,
                            size_t n_x, char *err, size_t err_len)
{
    (void)set; /* the point is converged to set's tolerances already; the derivative is of that state */
    mst_deriv_jac j;
    if (mst_deriv_jac_form(s, in, d_x ? n_x : 0, 0, d_in != NULL, &j, err, err_len)) return -1;
    double wy[MST_DJ_Y_CRIT0] = {0};
    /* mst_dpt_out and the first rows of y share their order (mst_deriv_jac.h) */
    for (int k = 0; k < MST_DPT_N_OUT; ++k) wy[k] = w[k];
    double *g = malloc(j.n_z * sizeof *g);
    int rc = -1;
    if (!g) {
        snprintf(err, err_len, "point adjoint: out of memory");
    } else if (mst_deriv_jac_adjoint(&j, wy, g)) {
        snprintf(err, err_len, "point adjoint: the transposed solve failed");
    } else {
        if (d_in) memcpy(d_in, g, MST_DPT_N_IN * sizeof *g);
        if (d_x) memcpy(d_x, g + MST_DPT_N_IN, n_x * sizeof *g);
        rc = 0;
    }
    free(g);
    mst_deriv_jac_free(&j);
    return rc;
}
