/* msn_engine.h: maximum thrust and thrust-specific fuel consumption of the twin turbofan installation.
 *
 * Model (both engines together, n_eng identical engines):
 *   T_max(h, M) = n_eng * T0 * sigma^n_sigma * (1 + a1 M + a2 M^2)          sigma = rho(h)/rho0 (ISA)
 *   TSFC(h, M)  = c_ref * (0.4 + 0.45 M) / (0.4 + 0.45 M_ref) * sqrt(theta / theta_ref)   theta = T(h)/T0
 *   fuel flow   = TSFC * T                                              (TSFC in kg/(N s) = 1/(m/s))
 * The thrust form (density ratio to a power times a quadratic in Mach) is the usual conceptual-design
 * lapse model for high-bypass turbofans (e.g. Howe, Aircraft Conceptual Design Synthesis, 2000, ch. 6).
 * Its constants are calibrated to A320.md, which states that the take-off rating lapsed to FL350, Mach 0.8
 * must give about 30-40 kN per engine (the study's climb settings assume it): with n_sigma = 0.75,
 * a1 = -0.55, a2 = 0.35 it gives 39 kN there, and 104 kN (0.87 T0) at sea level, Mach 0.3, the usual
 * take-off lapse of a high-bypass engine. T0 = 120 kN static per engine (A320.md, CFM56-5B class).
 * The TSFC form (linear in Mach, proportional to sqrt(theta)) is Mattingly's high-bypass turbofan
 * correlation (Aircraft Engine Design, 2nd ed., 2002, ch. 3: (0.4 + 0.45 M) sqrt(theta) lbm/(lbf h)),
 * rescaled to the public CFM56-5B cruise value 0.545 lb/(lbf h) at Mach 0.78, FL350 (A320.md).
 * TSFC does not depend on the throttle (not modelled). Idle (thrust setting 0) gives zero thrust and zero
 * fuel flow: no idle model (the study's descent settings are 0).
 * Units: SI. h in m (geopotential, ISA), thrust N, TSFC kg/(N s).
 */
#ifndef MSN_ENGINE_H
#define MSN_ENGINE_H

#define MSN_LB_PER_LBF_H (1.0 / (3600.0 * 9.80665)) /* kg/(N s) per lb/(lbf h) (lb mass / lb force) */

typedef struct msn_engine {
    double n_eng;     /* -, number of engines */
    double t0;        /* N, static thrust per engine */
    double n_sigma;   /* -, density-ratio exponent of the lapse */
    double a1, a2;    /* -, Mach polynomial of the lapse (1/M, 1/M^2) */
    double tsfc_ref;  /* kg/(N s), TSFC at (h_ref, mach_ref) */
    double mach_ref;  /* -, Mach of the TSFC reference point */
    double h_ref;     /* m, altitude of the TSFC reference point */
} msn_engine;

/* Engine values and their partial derivatives at (h, M). */
typedef struct msn_engine_eval {
    double t_max, dt_max_dh, dt_max_dm;   /* N, N/m, N */
    double tsfc, dtsfc_dh, dtsfc_dm;      /* kg/(N s), per m, per unit Mach */
} msn_engine_eval;

/* The A320.md defaults (two CFM56-5B-class engines). */
void msn_engine_default(msn_engine *e);

/* Returns 0, or -1 with a message in err if the engine constants are not physical (naming the value). */
int msn_engine_check(const msn_engine *e, char *err, unsigned long err_len);

/* Evaluates at altitude h (m) and Mach m. Returns 0, or -1 if h is outside the ISA range of atm.h
 * (the values are still filled, extrapolated), or the lapse is not positive there. */
int msn_engine_evaluate(const msn_engine *e, double h, double mach, msn_engine_eval *out);

#endif
