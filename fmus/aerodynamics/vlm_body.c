/* vlm_body.c: the fuselage's empirical pitching-moment slope (see vlm_body.h). */
#include "vlm_body.h"

#include <math.h>
#include <stdio.h>

#define VLM_BODY_X0_MIN 0.10
#define VLM_BODY_X0_MAX 0.62

double vlm_body_kf(double x0)
{
    if (x0 < VLM_BODY_X0_MIN) x0 = VLM_BODY_X0_MIN;
    if (x0 > VLM_BODY_X0_MAX) x0 = VLM_BODY_X0_MAX;
    return 0.01 - 0.063 * x0 + 0.211 * x0 * x0;
}

int vlm_body_build(vlm_body *b, const pf_aircraft *ac, double cm0, char *err, size_t err_len)
{
    if (!(ac->l_fus > 0.0) || !(ac->d_fus > 0.0) || !(ac->s_ref > 0.0) || !(ac->c_ref > 0.0)) {
        snprintf(err, err_len, "vlm: fuselage length %g m, diameter %g m, S_ref %g m^2 and c_ref %g m must be > 0",
                 ac->l_fus, ac->d_fus, ac->s_ref, ac->c_ref);
        return -1;
    }
    /* the fuselage wetted area (vlm_drag.c, Raymer's body formula) has (1 - 2/f)^(2/3): NaN below f = 2 */
    if (!(ac->l_fus >= 2.0 * ac->d_fus)) {
        snprintf(err, err_len, "vlm: fuselage fineness length/diameter = %g m / %g m = %g must be >= 2 (the "
                 "wetted-area formula needs it)", ac->l_fus, ac->d_fus, ac->l_fus / ac->d_fus);
        return -1;
    }
    if (!isfinite(cm0)) {
        snprintf(err, err_len, "vlm: fuselage Cm0 %g must be finite", cm0);
        return -1;
    }
    const pf_section *r = &ac->wing.sec[0];
    const double x0 = (r->x_le + 0.25 * r->chord) / ac->l_fus;
    b->clamped = x0 < VLM_BODY_X0_MIN || x0 > VLM_BODY_X0_MAX;
    b->x0 = b->clamped ? (x0 < VLM_BODY_X0_MIN ? VLM_BODY_X0_MIN : VLM_BODY_X0_MAX) : x0;
    b->k_f = vlm_body_kf(b->x0);
    /* per deg -> per rad */
    b->cm_alpha = b->k_f * ac->d_fus * ac->d_fus * ac->l_fus / (ac->s_ref * ac->c_ref) * (180.0 / M_PI);
    b->cm0 = cm0;
    return 0;
}
