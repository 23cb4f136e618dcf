/* msn_engine.h: maximum thrust, idle, and installed thrust-specific fuel consumption of the twin turbofans.
 *
 * Model (both engines together, n_eng identical engines):
 *   T_max(h, M) = n_eng * T0 * sigma^n_sigma * (1 + a1 M + a2 M^2)          sigma = rho(h)/rho0 (ISA)
 *   TSFC(h, M)  = c_ref * (0.4 + 0.45 M) / (0.4 + 0.45 M_ref) * sqrt(theta / theta_ref)   theta = T(h)/T0
 *   T_idle(h, M) = k_idle * T_max(h, M)
 *   ff_idle(h)  = n_eng * ff_idle0 * (1 - h / h_idle0)                     (kg/s, clamped at >= 0)
 * Thrust setting (A320.md): eta_T is the fraction of T_max, the take-off rating lapsed with altitude and
 * Mach (not a climb rating), floored at idle: T = max(eta_T, k_idle) T_max; descents at eta_T = 0 fly at
 * idle thrust. Fuel flow: ff = max(TSFC T, ff_idle(h)): at idle the engines burn the idle fuel flow.
 * The thrust form (density ratio to a power times a quadratic in Mach) is the usual conceptual-design
 * lapse model for high-bypass turbofans (e.g. Howe, Aircraft Conceptual Design Synthesis, 2000, ch. 6).
 * Its constants are calibrated to A320.md, which states that the take-off rating lapsed to FL350, Mach 0.8
 * must give about 30-40 kN per engine (the study's climb settings assume it): with n_sigma = 0.75,
 * a1 = -0.55, a2 = 0.35 it gives 39 kN there, and 104 kN (0.87 T0) at sea level, Mach 0.3, the usual
 * take-off lapse of a high-bypass engine. T0 = 120 kN static per engine (A320.md, CFM56-5B class).
 * The TSFC form (linear in Mach, proportional to sqrt(theta)) is Mattingly's high-bypass turbofan
 * correlation (Aircraft Engine Design, 2nd ed., 2002, ch. 3: (0.4 + 0.45 M) sqrt(theta) lbm/(lbf h)),
 * scaled to the installed cruise value: the public bare-engine figure 0.545 lb/(lbf h) belongs to Mach
 * 0.80, FL350 (ICAO engine data as republished by OpenAP, A320.md), times the installation factor 1.05 for
 * customer bleed and power off-take (A320.md: installed 0.565 to 0.58 lb/(lbf h), factor 1.037 to 1.064;
 * 1.05 is the middle of that band, not fitted to any result): 0.572 at Mach 0.80, 0.566 at Mach 0.78,
 * FL350. TSFC does not depend on the throttle (part-throttle effects are inside that band).
 * Idle: k_idle = 0.07, the ICAO idle point (7 % of rated thrust, sea level static: ICAO Annex 16 vol. II
 * LTO cycle), taken as the same fraction of the lapsed maximum in flight (an assumption: flight idle varies
 * with Mach). ff_idle0 = 0.104 kg/s per engine, the ICAO idle fuel flow of the CFM56-5B (A320.md); the fall
 * with altitude is BADA's linear descent fuel-flow law f = Cf3 (1 - h/Cf4) (Eurocontrol BADA 3 user manual,
 * sec. 3.9) with Cf4 = 52,300 ft, the zero of the BADA 3 twin-jet example's descent fuel flow (pyBADA
 * example "fuelFlow", BADA 3 dummy twin: 0.2320 kg/s at 3,000 ft, 0.1991 kg/s at 10,000 ft).
 * Units: SI. h in m (geopotential, ISA), thrust N, TSFC kg/(N s), fuel flow kg/s.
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
    double k_idle;    /* -, idle thrust / T_max */
    double ff_idle0;  /* kg/s, idle fuel flow per engine at sea level */
    double h_idle0;   /* m, altitude at which the linear idle fuel-flow law reaches zero */
} msn_engine;

/* Engine values and their partial derivatives at (h, M). */
typedef struct msn_engine_eval {
    double t_max, dt_max_dh, dt_max_dm;   /* N, N/m, N */
    double tsfc, dtsfc_dh, dtsfc_dm;      /* kg/(N s), per m, per unit Mach */
    double ff_idle, dff_idle_dh;          /* kg/s (all engines), kg/s per m */
} msn_engine_eval;

/* Thrust (N) at thrust setting eta (fraction of T_max, floored at idle) and its derivative d/d eta. */
double msn_engine_thrust(const msn_engine *e, const msn_engine_eval *ev, double eta, double *dt_deta);
/* Fuel flow (kg/s) at thrust t: max(TSFC t, idle fuel flow); *at_idle = 1 on the idle branch. */
double msn_engine_fuel_flow(const msn_engine_eval *ev, double t, int *at_idle);

/* The A320.md defaults (two CFM56-5B-class engines). */
void msn_engine_default(msn_engine *e);

/* Returns 0, or -1 with a message in err if the engine constants are not physical (naming the value). */
int msn_engine_check(const msn_engine *e, char *err, unsigned long err_len);

/* Evaluates at altitude h (m) and Mach m. Returns 0, or -1 if h is outside the ISA range of atm.h
 * (the values are still filled, extrapolated), or the lapse is not positive there. */
int msn_engine_evaluate(const msn_engine *e, double h, double mach, msn_engine_eval *out);

#endif
