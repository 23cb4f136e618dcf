/* msn_engine.c: thrust lapse and TSFC of the twin turbofan (equations and sources in msn_engine.h). */
#include "msn_engine.h"

#include <math.h>
#include <stdio.h>

#include "atm.h"

void msn_engine_default(msn_engine *e)
{
    e->n_eng = 2.0;
    e->t0 = 120.0e3;   /* A320.md: CFM56-5B class, 120 kN static each */
    e->n_sigma = 0.75; /* calibrated, see msn_engine.h */
    e->a1 = -0.55;
    e->a2 = 0.35;
    /* installed: bare 0.545 lb/(lbf h) at Mach 0.80, FL350 (A320.md) x 1.05 bleed and off-take (msn_engine.h) */
    e->tsfc_ref = 1.05 * 0.545 * MSN_LB_PER_LBF_H;
    e->mach_ref = 0.80;
    e->h_ref = 350.0 * 100.0 * 0.3048; /* FL350 */
    e->k_idle = 0.07;                   /* ICAO idle: 7 % of rated thrust */
    e->ff_idle0 = 0.104;                /* A320.md: ICAO idle fuel flow per engine, sea level static */
    e->h_idle0 = 52300.0 * 0.3048;      /* BADA-style linear law, zero at 52,300 ft (msn_engine.h) */
}

int msn_engine_check(const msn_engine *e, char *err, unsigned long err_len)
{
    if (!(e->n_eng >= 1.0 && e->n_eng <= 8.0)) {
        snprintf(err, err_len, "engine: number of engines %g must be in [1, 8]", e->n_eng);
        return -1;
    }
    if (!(e->t0 > 0.0)) {
        snprintf(err, err_len, "engine: static thrust %g N must be > 0", e->t0);
        return -1;
    }
    if (!(e->tsfc_ref > 0.0 && e->tsfc_ref < 1e-3)) {
        snprintf(err, err_len, "engine: reference TSFC %g kg/(N s) must be in (0, 1e-3)", e->tsfc_ref);
        return -1;
    }
    if (!(e->mach_ref >= 0.0 && e->mach_ref < 1.0) || !(e->h_ref >= 0.0 && e->h_ref <= ATM_H_MAX)) {
        snprintf(err, err_len, "engine: TSFC reference point (Mach %g, h %g m) outside [0,1) x [0, 20 km]",
                 e->mach_ref, e->h_ref);
        return -1;
    }
    if (!(e->k_idle >= 0.0 && e->k_idle < 0.5) || !(e->ff_idle0 >= 0.0 && e->ff_idle0 < 10.0) ||
        !(e->h_idle0 > 0.0)) {
        snprintf(err, err_len, "engine: idle thrust fraction %g must be in [0, 0.5), idle fuel flow %g kg/s in [0, 10), "
                 "idle fuel-flow altitude %g m > 0", e->k_idle, e->ff_idle0, e->h_idle0);
        return -1;
    }
    if (!(e->n_sigma >= 0.0 && e->n_sigma <= 2.0)) {
        snprintf(err, err_len, "engine: density exponent %g must be in [0, 2]", e->n_sigma);
        return -1;
    }
    return 0;
}

int msn_engine_evaluate(const msn_engine *e, double h, double mach, msn_engine_eval *out)
{
    atm_state s, sr;
    atm_dstate ds;
    int rc = atm_isa(h, &s, &ds);
    atm_isa(e->h_ref, &sr, NULL);

    /* thrust: sigma^n (1 + a1 M + a2 M^2) */
    double sigma = s.rho / ATM_RHO0;
    double dsigma_dh = ds.drho / ATM_RHO0;
    double fs = pow(sigma, e->n_sigma);
    double dfs_dh = e->n_sigma * fs / sigma * dsigma_dh;
    double fm = 1.0 + e->a1 * mach + e->a2 * mach * mach;
    double dfm_dm = e->a1 + 2.0 * e->a2 * mach;
    double scale = e->n_eng * e->t0;
    out->t_max = scale * fs * fm;
    out->dt_max_dh = scale * dfs_dh * fm;
    out->dt_max_dm = scale * fs * dfm_dm;

    /* TSFC: c_ref (0.4 + 0.45 M)/(0.4 + 0.45 M_ref) sqrt(T/T_ref) */
    double lin_ref = 0.4 + 0.45 * e->mach_ref;
    double st = sqrt(s.T / sr.T);
    double c = e->tsfc_ref / lin_ref;
    out->tsfc = c * (0.4 + 0.45 * mach) * st;
    out->dtsfc_dm = c * 0.45 * st;
    out->dtsfc_dh = c * (0.4 + 0.45 * mach) * 0.5 / st * ds.dT / sr.T;

    /* idle fuel flow, linear in altitude down to zero */
    const double fi = 1.0 - h / e->h_idle0;
    out->ff_idle = fi > 0.0 ? e->n_eng * e->ff_idle0 * fi : 0.0;
    out->dff_idle_dh = fi > 0.0 ? -e->n_eng * e->ff_idle0 / e->h_idle0 : 0.0;
    if (rc != 0 || !(fm > 0.0))
        return -1;
    return 0;
}

double msn_engine_thrust(const msn_engine *e, const msn_engine_eval *ev, double eta, double *dt_deta)
{
    const int idle = eta < e->k_idle;
    if (dt_deta) *dt_deta = idle ? 0.0 : ev->t_max;
    return (idle ? e->k_idle : eta) * ev->t_max;
}

double msn_engine_fuel_flow(const msn_engine_eval *ev, double t, int *at_idle)
{
    const double ff = ev->tsfc * t;
    const int idle = !(ff > ev->ff_idle);
    if (at_idle) *at_idle = idle;
    return idle ? ev->ff_idle : ff;
}
