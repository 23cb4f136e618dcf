/* mst_deriv_samples.h: the study's sampled objectives and the Breguet range at fixed sample states, with
 * their exact gradients w.r.t. Structure's design.
 *
 * Sample states (fixed for the optimiser): the n cruise sample points of the initial design's reference
 * mission (mst_mission_samples.h: midpoints of n equal intervals of the cruise window, each carrying its
 * interval dt), holding fuel, altitude, Mach, gamma, accel, nz, thrust (the mission's), TAS and TSFC. For a
 * design x every point is re-trimmed and aeroelastic at its state (thrust given: mst_point_in with
 * thrust_from_trim 0, as the coupled mission flies it):
 *   psi_D  = sum_i D_i(x) dt_i                         (N s)
 *   psi_LD = sum_i (L/D)_i(x) dt_i                     (s)
 *   R      = V / (g c_T) (L/D)_mean ln(m1 / m2(x))     (m), V, c_T the fixed means over the points,
 *            m1 the reference mission's mass at the start of the cruise (take-off mass fixed by mission.json
 *            and the reference take-off + climb fuel fraction), m2 = (OWE(x) + payload + reserve) / WF_d with
 *            the reference descent fraction WF_d: the Breguet masses move with OWE (mst_deriv_loads.h).
 * Gradients: per point one interface Jacobian (mst_deriv_jac.h, no criteria, no flight columns) and two
 * adjoint solves (D and L/D: two functions, ~266 inputs, so adjoint), d(L/D) = dL / D - L dD / D^2;
 * dR/dx = R (d(L/D)_mean / (L/D)_mean - dm2/dx / (m2 ln(m1 / m2))), dm2/dx = dOWE/dx / WF_d.
 * The state file (JSON) holds every field at 17 significant digits, so a load reproduces the save exactly.
 */
#ifndef MST_DERIV_SAMPLES_H
#define MST_DERIV_SAMPLES_H

#include <stddef.h>

#include "mst_deriv_jac.h"
#include "mst_mission_coupled.h"
#include "mst_mission_samples.h"

#define MST_DS_MAX 16

typedef struct mst_deriv_sample_state {
    double fuel;       /* kg */
    double altitude;   /* m */
    double mach;       /* - */
    double gamma;      /* rad */
    double accel;      /* m/s^2 */
    double nz;         /* - */
    double thrust;     /* N */
    double dt;         /* s, the interval the point carries */
    double tas;        /* m/s */
    double tsfc;       /* kg/(N s) */
} mst_deriv_sample_state;

typedef struct mst_deriv_samples {
    int n;                       /* points, 1..MST_DS_MAX */
    double payload;              /* kg */
    double m1;                   /* kg, mass at the start of the cruise window (reference mission) */
    double wf_descent;           /* -, m_end / m(t_b) of the reference mission */
    double m_reserve;            /* kg */
    mst_deriv_sample_state p[MST_DS_MAX];
} mst_deriv_samples;

typedef struct mst_deriv_samples_out {
    double drag[MST_DS_MAX], lift[MST_DS_MAX]; /* N, per point */
    double psi_drag, psi_ld, range;            /* N s, s, m */
    double owe, m2;                            /* kg */
    double *d_psi_drag, *d_psi_ld, *d_range;   /* n_x each, if the caller passes arrays (else NULL) */
    mst_deriv_counts counts;
} mst_deriv_samples_out;

/* The fixed states of n sample points of a simulated mission flown by mc (mst_mission_coupled_prepare and
 * mst_mission_run), each point analysed once through mst_mission_samples. Returns 0, or -1 with err. */
int mst_deriv_samples_from_mission(const mst_mission_result *res, mst_mission_coupled *mc, int n,
                                   mst_deriv_samples *smp, char *err, size_t err_len);

/* Objectives at the design the system holds (and their gradients if out's arrays are set), each point
 * trimmed with set. Returns 0, or -1 with err naming the point. */
int mst_deriv_samples_eval(mst_system *s, const mst_deriv_samples *smp, const mst_point_settings *set, size_t n_x,
                           mst_deriv_samples_out *out, char *err, size_t err_len);

/* JSON state file: save (written to path.tmp, then renamed: complete or not at all) and load (every field
 * checked; an error names the file, the field and the value). */
int mst_deriv_samples_save(const mst_deriv_samples *smp, const char *path, char *err, size_t err_len);
int mst_deriv_samples_load(const char *path, mst_deriv_samples *smp, char *err, size_t err_len);

#endif
