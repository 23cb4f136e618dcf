/* mst_mission.h: sequential co-simulation of Mission.fmu with an aerodynamic analysis at every
 * communication point (the fully coupled mission), explicit and second-order coupling schemes.
 *
 * Coupling variable: the drag D (N), a Mission.fmu input held constant over each fmi2DoStep. At a
 * communication point the aerodynamic analysis (a callback: the trimmed aeroelastic point of mst_point.h
 * in the real mission, any drag model in tests) maps the flight state (Mach, altitude, flight path angle,
 * acceleration, load factor, fuel, thrust) to D = drag + thrust_loss (mst_mission_aero): Mission.fmu's
 * point-mass model takes its engine thrust T along the path, so an analysis whose thrust line is inclined
 * at alpha + tilt to the path hands it the axial loss T (1 - cos(alpha + tilt)) as part of the resisting
 * force; Mission's along-path balance T - D - m g sin gamma = m a is then the engine-axis balance
 * T cos(alpha + tilt) = drag + m g sin gamma + m a that Trim uses, and its fuel flow comes from the engine
 * thrust T. Some of Mission's outputs depend on its drag input
 * (thrust in cruise, flight path angle in climbs), so D at a point is a fixed point
 * D = A(state, outputs(D)), iterated (secant-accelerated, from the value extrapolated along the segment)
 * until the estimated error of D, |s / (1 - s)| |A(D_k) - D_k| with s = dA/dD from the secant, is below
 * loop_tol relative (s is about 3e-3 for the a320 case: thrust moves the trim only slightly). Predictor
 * points of HEUN and SIMPSON take one analysis from the extrapolated guess (error s |guess - D|, far
 * below the predictor's own O(h^2)); accepted points always iterate to loop_tol.
 * Schemes, with step h = T_est / N (T_est below):
 *   EULER  D_n = A(s_n) held over [t_n, t_n + h] (forward Euler in the coupling, as the study):
 *          coupling error O(h) globally.
 *   HEUN   predictor: step with D_n to s*, D* = A(s*); roll the FMU back (fmi2Get/SetFMUstate) and
 *          re-step with the trapezoidal mean (D_n + D*) / 2. The mean of a smooth D(t) over the step is
 *          (D(t_n) + D(t_n + h)) / 2 + O(h^2) and D* - D(t_n + h) = O(h^2) (the predictor's state error),
 *          so the local error is O(h^3) and the global coupling error O(h^2). Two evaluations per step.
 *          A step that contains a segment switch sees a jump of D (gamma, thrust, the trim), and the
 *          trapezoid across it errs by O(h) x (jump): a first-order term per switch. With split_switches
 *          (default) the predictor finds the switch time (the old segment's final duration), the step is
 *          redone to 1 ms before it, a 2 ms explicit step crosses it, and the step's rest starts from a
 *          drag evaluated after it (extra communication points: the grid stays t_n, the rows gain the
 *          switch points), so every trapezoid spans smooth drag and the error stays O(h^2).
 *          The step that ends the mission uses D_n (there is no flight after the end) and is not split at
 *          the landing switch (one step: an O(h^2) term at most).
 *   SIMPSON as HEUN (same switch splitting), but the held drag is Simpson's mean (D_n + 4 D_m + D_1) / 6:
 *          D_m at a half-step predictor (drag D_n), D_1 at a full-step predictor with D_m; three analyses
 *          per step. The drag integral over a step is then exact to O(h^5); what remains is the error of
 *          holding any constant (the state's sensitivity to D varying over the step), O(h^3) locally, so
 *          the order stays 2 but with a much smaller constant where D(t) is strongly curved (the take-off
 *          acceleration 2.4: induced drag ~ 1/V^2 falls by 15 % in 60 s).
 * Mission.fmu integrates within a step with CVODES and switches segments exactly at their events, so the
 * communication grid need not know the segments. T_est: the mission time of the same program flown by a
 * second instance of the unit with its built-in parabolic polar (every parameter and input copied, one
 * fmi2DoStep), so N fixes the step count to within the polar's accuracy (a few %). A held constant drag
 * would not do: the take-off drag held to FL 330 makes the climbs unreachable.
 * The first step is a 1 ms start step that applies the unit's leading instant segments (take-off weight
 * fraction) before the first analysis; the grid is then t_start + 1 ms + n h and the time history starts
 * after take-off.
 * The Mission unit must be initialised (fmi2ExitInitializationMode done) and not yet stepped; m_oem and
 * m_fuel0 are set by the caller (mst_mission_coupled.h does that from the structure's mass).
 * Derivatives (settings.tape, master/deriv/mst_deriv_mission.h): the run records every step (Mission's step
 * sensitivities, the held drag as a combination of the recorded drags, its start and end time) and every
 * analysis (the analysis' partials from the derivative callback, the unit's point Jacobian G.* and
 * directional derivatives); a split step's switch time is taken from a further step from the same start
 * to just after the switch (its seg_t0 sensitivity). The held drags are checked against the tape at
 * every step. The grid must be fixed (t_est given).
 * Ownership: results are owned by the caller (mst_mission_result_free); nothing is printed (progress goes
 * through the optional progress callback).
 */
#ifndef MST_MISSION_H
#define MST_MISSION_H

#include <stddef.h>

#include "mst_fmu.h"

#define MST_MISSION_MAX_SEG 20

typedef enum { MST_MISSION_EULER = 0, MST_MISSION_HEUN = 1, MST_MISSION_SIMPSON = 2 } mst_mission_scheme;

/* The flight state handed to the aerodynamic analysis (Mission.fmu's outputs at a communication point). */
typedef struct mst_mission_point {
    double time;      /* s, mission time */
    double mach;      /* - */
    double altitude;  /* m */
    double tas;       /* m/s */
    double gamma;     /* rad */
    double accel;     /* m/s^2, along the path */
    double nz;        /* -, load factor L/(m g) */
    double mass;      /* kg */
    double fuel;      /* kg */
    double thrust;    /* N, total engine thrust (Mission takes it along the path) */
    double fuel_flow; /* kg/s */
    int segment;      /* 1-based */
} mst_mission_point;

/* What the analysis returns. drag is required; thrust_loss is 0 unless set; the rest is recorded (NAN where
 * the model has none). Mission's drag input is drag + thrust_loss. */
typedef struct mst_mission_aero {
    double drag;        /* N, aerodynamic drag */
    double lift;        /* N */
    double alpha;       /* rad */
    double delta_e;     /* rad */
    double thrust_loss; /* N, T (1 - cos(alpha + tilt)): the thrust's axial loss to its inclination (>= 0) */
    int fsi_iterations, trim_iterations;
} mst_mission_aero;

/* Returns 0 on success; non-zero stops the mission with err (which should name the point and why). */
typedef int (*mst_mission_aero_fn)(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err,
                                   size_t err_len);
/* Recording for total derivatives (master/deriv/mst_deriv_mission.h). The analysis' derivative: at the
 * point p where the mission just called the mst_mission_aero_fn (which returned a), the partial derivatives
 * of Mission's drag input (drag + thrust_loss) w.r.t. the point's fields (d_point, indexed below) and w.r.t. the analysis' own design
 * vector (d_x[0..n_x-1], written; e.g. Structure's design variables). Returns 0, or non-zero with err. */
typedef enum {
    MST_MPT_MACH, MST_MPT_ALTITUDE, MST_MPT_TAS, MST_MPT_GAMMA, MST_MPT_ACCEL, MST_MPT_NZ, MST_MPT_MASS,
    MST_MPT_FUEL, MST_MPT_THRUST, MST_MPT_N
} mst_mission_point_field;
typedef int (*mst_mission_aero_deriv_fn)(void *user, const mst_mission_point *p, const mst_mission_aero *a,
                                         double d_point[MST_MPT_N], double *d_x, size_t n_x, char *err,
                                         size_t err_len);

/* The mission inputs P the derivatives are taken against: OEM, initial fuel, then every segment's c1, c2 and
 * end value (Mission.fmu's inputs of those names). */
#define MST_MISSION_NZ 8 /* Mission.fmu's extended state z (x, h, v, m_f, seg_t0, seg_x0, seg_h0, seg_m_f0) */
#define MST_MISSION_P_OEM 0
#define MST_MISSION_P_FUEL0 1
#define MST_MISSION_P_SEG(j, w) (2 + 3 * (j) + (w)) /* segment j (0-based); w 0 c1, 1 c2, 2 end_value */
#define MST_MISSION_NP (2 + 3 * MST_MISSION_MAX_SEG)
#define MST_MISSION_NCOL (MST_MISSION_NZ + 1 + MST_MISSION_NP) /* a step's columns: z, held drag, P */

/* A linear combination sum w[k] D[idx[k]] of recorded drags (idx -1: the start step's drag, mass g / 17). */
typedef struct mst_mission_combo {
    int n;
    int idx[3];
    double w[3];
} mst_mission_combo;

/* A mission time that moves with the design: sum w[k] tau[idx[k]] + a constant (n = 0: a grid time). The
 * time nodes tau are switch times (HEUN, SIMPSON with split_switches: a step split at a segment switch). */
typedef struct mst_mission_tcombo {
    int n;
    int idx[2];
    double w[2];
} mst_mission_tcombo;

/* One fmi2DoStep: z_out = Phi(z_in, held drag, P, t_in, t_out), its Jacobian from Mission.fmu's step
 * sensitivities; the mission is autonomous but for segment times t - seg_t0, so d z_out / d t_out is the
 * state's rate at the end and d z_out / d t_in = e_t0 - J e_t0 - rate (time shift invariance). */
typedef struct mst_mission_tape_step {
    int z_in, z_out;        /* z nodes (0: the state before the first step) */
    mst_mission_combo hold; /* the drag held over the step */
    mst_mission_tcombo t_in, t_out; /* its start and end time */
    double rate[MST_MISSION_NZ]; /* d z / dt at the end (0 once finished), SI */
    double jac[MST_MISSION_NZ][MST_MISSION_NCOL]; /* d z_out / d (z_in, drag, P), SI */
} mst_mission_tape_step;

/* One analysis that produced a drag D = A(q(z, u, P), x): q the unit's outputs at state z and drag input u.
 * Converged points solve D = A(q(z, D, P), x) (the drag/output fixed point: implicit derivative);
 * predictor points take u = the guess (a combination of earlier drags). */
typedef struct mst_mission_tape_point {
    int z;                   /* z node */
    int converged;           /* 1: fixed point; 0: one analysis from the guess */
    mst_mission_combo guess; /* predictor points: u */
    double drag;             /* N, the recorded D */
    double a_z[MST_MISSION_NZ]; /* dA/dz through the outputs, at fixed u */
    double a_u;              /* dA/du (the drag loop's slope) */
    double a_p[MST_MISSION_NP]; /* dA/dP through the outputs (OEM; c1, c2 of the point's segment) */
    int n_gt;                /* predictor points: d guess / d tau (the extrapolation's times) */
    int gt_idx[6];
    double gt_w[6];
} mst_mission_tape_point;

#define MST_MISSION_OP_TAU 1000000000
/* The tape: steps, points and time nodes in the order they happened (op[k] >= 0: step op[k]; < 0 and >
 * -MST_MISSION_OP_TAU: point -op[k] - 1; else time node -op[k] - MST_MISSION_OP_TAU), the
 * analysis' design derivatives (a_x, n_x per point), the z and D node of every result row. */
typedef struct mst_mission_tape {
    mst_mission_aero_deriv_fn deriv; /* set by the caller */
    void *deriv_user;
    size_t n_x;                      /* length of the analysis' design vector (0: none) */
    int n_seg;                       /* the program's segments (P beyond them stays 0) */
    double start_drag_per_mass;      /* N/kg: the start step's drag per kg of take-off mass */
    mst_mission_tape_step *steps;
    mst_mission_tape_point *points;
    int *op;
    double *a_x;
    int *row_z, *row_d;
    mst_mission_tcombo *row_t;       /* every row's time */
    int *tau_z;                      /* time node k: the seg_t0 of z node tau_z[k] (a switch time) */
    size_t n_tau, cap_tau;
    size_t n_steps, n_points, n_ops, n_rows, cap_steps, cap_points, cap_ops, cap_rows, cap_ax;
    int n_z;
} mst_mission_tape;

/* Clears a tape for mst_mission_run (deriv, deriv_user, n_x as given). */
void mst_mission_tape_init(mst_mission_tape *t, mst_mission_aero_deriv_fn deriv, void *deriv_user, size_t n_x);
void mst_mission_tape_free(mst_mission_tape *t);

/* Progress: fraction of the estimated mission time done (0..1). */
typedef void (*mst_mission_progress_fn)(void *user, double fraction);

typedef struct mst_mission_settings {
    mst_mission_scheme scheme;
    int n_steps;       /* communication steps per (estimated) mission, >= 1 */
    double loop_tol;   /* relative estimated error of D ending the drag/output fixed point at a point */
    int loop_max_iter; /* evaluations per point at most */
    int split_switches; /* HEUN: split a step at a segment switch (see above); 0: plain trapezoid */
    double t_start;    /* s, the unit's FMU time at the mission start (fmi2SetupExperiment's startTime) */
    double t_est;      /* s, > 0: use this mission-time estimate (fixes h = t_est / n_steps) */
    const mst_callbacks *cb; /* logger for the estimating instance (NULL: its messages are dropped) */
    mst_mission_progress_fn progress;
    void *progress_user;
    mst_mission_tape *tape; /* non-NULL: record for derivatives (needs t_est > 0: the grid is then fixed) */
} mst_mission_settings;

/* Defaults: EULER, 100 steps, loop_tol 1e-9, loop_max_iter 10, split_switches 1, t_start 0, no progress. */
void mst_mission_settings_default(mst_mission_settings *s);

/* One row of the time history: a communication point (the last row is the end of the mission). */
typedef struct mst_mission_row {
    double time, distance, altitude, mach, tas, cas; /* s, m, m, -, m/s, m/s */
    double gamma, accel, nz;                         /* rad, m/s^2, - */
    double mass, fuel, thrust, fuel_flow;            /* kg, kg, N, kg/s */
    double drag, lift, alpha, delta_e;               /* N, N, rad, rad (Mission's drag input held from here:
                                                      * the aerodynamic drag + thrust_loss; NAN at the end) */
    double thrust_loss;                              /* N, its thrust-inclination part (mst_mission_aero) */
    int segment;
} mst_mission_row;

typedef struct mst_mission_segment {
    char id[16];                  /* the study's id, e.g. "3.1" */
    int kind;                     /* Mission.fmu's seg[j].kind (5 = cruise) */
    double time, distance, fuel;  /* s, m, kg spent in the segment */
    double t_start, t_end;        /* s, mission time at the segment's start and end */
} mst_mission_segment;

typedef struct mst_mission_result {
    mst_mission_row *rows;
    size_t n_rows, cap_rows;
    mst_mission_segment seg[MST_MISSION_MAX_SEG];
    int n_seg;
    double trip_fuel;  /* kg, m_fuel0 - fuel at the end */
    double block_time; /* s, mission time at the end (take-off to landing as the program defines them) */
    double range;      /* m, ground distance at the end */
    double mass_start, mass_end; /* kg, aircraft mass before the first segment and at the end */
    double m_oem, m_payload, m_reserve, m_fuel0; /* kg, as the unit flew them */
    double h;          /* s, communication step */
    double t_est;      /* s, estimated mission time that fixed h */
    int n_steps;       /* grid steps taken (HEUN with split_switches adds points at switches: n_rows) */
    long n_aero_evals; /* aerodynamic analyses (all schemes, loop iterations included) */
    long fsi_iterations, trim_iterations; /* summed over the analyses */
} mst_mission_result;

/* The estimated mission time T_est (see above): a second instance of f's FMU with the built-in polar.
 * Returns 0 on success, else err says why. */
int mst_mission_estimate_time(mst_fmu *f, const mst_callbacks *cb, double *t_est, char *err, size_t err_len);

/* Flies the mission. Returns 0 on success; otherwise err says what failed (the point's message, the FMU
 * status) and res holds nothing (it is freed). The unit is left in whatever state the failure left it. */
int mst_mission_run(mst_fmu *mission, const mst_mission_settings *set, mst_mission_aero_fn aero, void *aero_user,
                    mst_mission_result *res, char *err, size_t err_len);

void mst_mission_result_free(mst_mission_result *res);

/* The state at mission time t, linearly interpolated in the time history (clamped to its ends). */
void mst_mission_interp(const mst_mission_result *res, double t, mst_mission_row *row);

#endif
