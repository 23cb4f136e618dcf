/* msn_flight.h: flies a mission program with CVODES, switching segments exactly at their end events.
 *
 * The dynamic state (msn_fstate) is plain data: it is all that is needed to continue a mission (the FMU
 * keeps it in its serialisable state). The solver (msn_solver) holds the CVODES memory only; it is
 * re-initialised from the state at the start of every advance, so a state copied back (rollback) flies on
 * exactly as the original.
 * Segment ends are CVODES roots of g = q - q_end (q the event quantity); the root time is refined by
 * Newton steps on the CVODES interpolant (CVodeGetDky) so that the switch state meets the event to about
 * 1e-12 relative. Guard roots stop the mission with an error naming segment, event and state: the event
 * quantity's rate reaching zero (e.g. climb rate at the ceiling), altitude below 0, fuel exhausted,
 * thrust required above the maximum or below zero, the mission time bound. Instant segments (weight
 * fractions) and events already met at segment start are handled without integration. A segment whose
 * event quantity moves away from its target at the segment start is reported at once (never integrated).
 */
#ifndef MSN_FLIGHT_H
#define MSN_FLIGHT_H

#include <stddef.h>

#include "msn_segment.h"

/* What one segment did (filled when it ends). */
typedef struct msn_record {
    double t0, t1;   /* s, start and end time */
    double x0, x1;   /* m, start and end distance */
    double mf0, mf1; /* kg, fuel mass at start and end */
    double h1, v1;   /* m, m/s: altitude and TAS at the end */
} msn_record;

typedef struct msn_fstate {
    double t;               /* s */
    double y[MSN_NY];       /* x (m), h (m), V (m/s), m_f (kg) */
    int seg;                /* index of the current segment; n_seg when finished */
    int finished;           /* 1 after the last segment */
    int failed;             /* 1 after an error: the state is frozen */
    int pending;            /* 1: segment `seg` is entered but its start checks wait for the drag */
    double dir;             /* +1 / -1: direction in which the event quantity must move */
    msn_seg_start s0;       /* start of the current segment */
    int n_switch;           /* segment switches so far */
    msn_record rec[MSN_MAX_SEG];
} msn_fstate;

typedef struct msn_solver msn_solver;

/* Creates a solver (CVODES with its context). Returns 0, or -1 with a message. Free with
 * msn_solver_free (sets *s to NULL; safe on NULL). */
int msn_solver_create(msn_solver **s, char *err, size_t err_len);
void msn_solver_free(msn_solver **s);

/* Checks the program and sets the start state (t = 0, x = 0, h = h0, CAS = cas0, fuel m_fuel0), then
 * enters the first segment (instant segments at the start are applied). Returns 0 or -1 with a message. */
int msn_fstate_init(const msn_mission *m, msn_fstate *f, char *err, size_t err_len);

/* Flies from f->t to t_end with the drag input held (ignored with the built-in polar), through any number
 * of segment switches. After the last segment the state (mission time included) is held. Returns 0, or -1
 * with a message (f->failed set, state left at the failure point). */
int msn_flight_advance(msn_solver *s, const msn_mission *m, msn_fstate *f, double drag, double t_end,
                       char *err, size_t err_len);

/* Flies the whole mission (until finished). Returns 0 or -1 with a message. */
int msn_flight_run(msn_solver *s, const msn_mission *m, msn_fstate *f, double drag, char *err, size_t err_len);

/* The flight quantities at the current state (the last segment's after finishing). */
int msn_flight_point(const msn_mission *m, const msn_fstate *f, double drag, msn_point *p, char *err,
                     size_t err_len);

/* Step sensitivities. With them enabled, every advance also computes S = d z(end)/d col, the Jacobian
 * of the extended state z = (x, h, V, m_f, t0, x0, h0, m_f0) at the end of the advance (the last four
 * are the current segment's start values, on which its end event depends: they are carried state)
 * w.r.t. the columns: z at the start of the advance (0..7), the drag held over it, the OEM, and every
 * segment's c1, c2 and end value. Computed with CVODES forward sensitivities (exact Jacobians from
 * msn_jac.h) and the jumps at event-triggered switches, dtau = -(g_z S + g_p)/(dg/dt),
 * S+ = Phi_z (S- + f_A dtau) + Phi_p - f_B dtau (Phi: the instant segments' maps). The derivative
 * w.r.t. the initial fuel is the m_f column of the first advance. */
#define MSN_NZ 8
#define MSN_NP (2 + 3 * MSN_MAX_SEG)
#define MSN_NC (MSN_NZ + MSN_NP)
#define MSN_COL_DRAG MSN_NZ
#define MSN_COL_OEM (MSN_NZ + 1)
#define MSN_COL_C1(j) (MSN_NZ + 2 + (j))
#define MSN_COL_C2(j) (MSN_NZ + 2 + MSN_MAX_SEG + (j))
#define MSN_COL_VALUE(j) (MSN_NZ + 2 + 2 * MSN_MAX_SEG + (j))
/* Returns 0, or -1 (out of memory). */
int msn_solver_enable_sens(msn_solver *s, int on);
/* S as MSN_NZ rows of MSN_NC (row-major), valid after a successful advance with sensitivities. */
const double *msn_solver_sens(const msn_solver *s);

/* Counters of the last advance (for benchmarks): CVODES steps and right-hand-side evaluations. */
void msn_solver_stats(const msn_solver *s, long *n_steps, long *n_rhs);

#endif
