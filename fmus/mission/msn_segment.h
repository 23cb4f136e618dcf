/* msn_segment.h: the mission program (segment kinds, end events), the aircraft data, and the point-mass
 * equations of motion of one segment.
 *
 * States y = (x, h, V, m_f): ground distance (m), altitude (m, geopotential = pressure altitude in ISA),
 * true air speed (m/s), fuel mass (kg); time t (s) is the independent variable. The aircraft mass is
 * m = m_oem + m_payload + m_f, so an operating-empty-mass change from the structure side moves the
 * aircraft mass without touching the fuel state.
 * Point-mass longitudinal equations, flight path angle gamma, no wind, flat non-rotating earth, thrust
 * along the path, lift L = n m g with n = cos(gamma) (no path curvature):
 *   dx/dt = V cos(gamma),  dh/dt = V sin(gamma),  m dV/dt = T - D - m g sin(gamma),  dm_f/dt = -TSFC T
 * Segment kinds (constants c1, c2), as the study uses them:
 *   WEIGHT_FRACTION   c1 = WF: instant, m -> WF m (the fuel pays), h -> the end altitude, CAS kept.
 *   ACCEL             c1 = climb rate (m/s), c2 = thrust setting: dh/dt = c1, T = c2 T_max.
 *   CLIMB_CAS/_MACH   c1 = CAS (m/s) / Mach, c2 = thrust setting: climb or descent holding the CAS or Mach
 *                     the segment starts with (c1 is checked against it to 1e-3). The energy equation
 *                     (T - D) V = m g dh/dt + m V dV/dt with dV/dt = (dV/dh)_{CAS|M} dh/dt gives
 *                     dh/dt = f (T - D) V / (m g),  f = 1 / (1 + (V/g) (dV/dh)_{CAS|M})  (energy share).
 *   CRUISE            c1 = climb rate (must be 0), c2 = Mach: constant altitude and Mach, T = D.
 *   CLIMB_RATE_MACH   c1 = climb rate (m/s), c2 = Mach: T = D + m g sin(gamma) + m (dV/dh)_M dh/dt.
 * Descents are CLIMB_CAS/_MACH with a low thrust setting; decelerations are ACCEL with T < D.
 * End events (value SI): altitude (FL event, m), altitude change from segment start (m), CAS (m/s),
 * Mach, fuel ratio to the segment start, segment distance (m), segment time (s).
 * Drag is an input (N), or, with the built-in parabolic polar, D = q S (CD0 + k CL^2), CL = n m g/(q S),
 * or (use_polar = 2) a constant lift-to-drag ratio E, D = n m g / E.
 */
#ifndef MSN_SEGMENT_H
#define MSN_SEGMENT_H

#include <stddef.h>

#include "msn_engine.h"

#define MSN_MAX_SEG 20
#define MSN_NY 4 /* x, h, V, m_f */

typedef enum {
    MSN_SEG_WEIGHT_FRACTION = 1,
    MSN_SEG_ACCEL = 2,
    MSN_SEG_CLIMB_CAS = 3,
    MSN_SEG_CLIMB_MACH = 4,
    MSN_SEG_CRUISE = 5,
    MSN_SEG_CLIMB_RATE_MACH = 6
} msn_seg_kind;

typedef enum {
    MSN_EV_ALTITUDE = 1,   /* flight level, as altitude (m) */
    MSN_EV_DALTITUDE = 2,  /* altitude change since segment start (m), e.g. +20 FL = 609.6 m */
    MSN_EV_CAS = 3,        /* m/s */
    MSN_EV_MACH = 4,
    MSN_EV_FUEL_RATIO = 5, /* fuel mass / fuel mass at segment start */
    MSN_EV_DISTANCE = 6,   /* m flown in the segment */
    MSN_EV_TIME = 7        /* s spent in the segment */
} msn_event_kind;

typedef struct msn_segment {
    double id;    /* -, the study's segment id (2.4, ...), for messages */
    int kind;     /* msn_seg_kind */
    double c1;    /* see the kind table above */
    double c2;
    int event;    /* msn_event_kind */
    double value; /* end-event value, SI */
} msn_segment;

typedef struct msn_mission {
    int n_seg;
    msn_segment seg[MSN_MAX_SEG];
    msn_engine eng;
    double m_oem;     /* kg, operating empty mass */
    double m_payload; /* kg */
    double m_fuel0;   /* kg, fuel at the start */
    double m_reserve; /* kg, fuel that must remain at landing (reported, not enforced in flight) */
    double h0;        /* m, altitude at the start */
    double cas0;      /* m/s, CAS at the start (the speed after take-off; A320 V2 + ~15 kt) */
    int use_polar;    /* 0: drag input, 1: built-in parabolic polar, 2: constant L/D (D = n m g / ld) */
    double cd0;       /* -, zero-lift drag coefficient */
    double k;         /* -, induced drag factor */
    double s_ref;     /* m^2 */
    double ld;        /* -, lift-to-drag ratio of use_polar = 2 (for Breguet checks) */
    double rtol;      /* -, CVODES relative tolerance */
    double max_time;  /* s, bound on the whole mission (never loop) */
} msn_mission;

/* Everything known at one point of a segment: state derivatives and the flight quantities. */
typedef struct msn_point {
    double dy[MSN_NY];             /* m/s, m/s, m/s^2, kg/s */
    double mass;                   /* kg */
    double gamma;                  /* rad */
    double n;                      /* -, load factor L/(m g) */
    double thrust, t_max, eta;     /* N, N, - */
    double fuel_flow;              /* kg/s */
    double drag;                   /* N */
    double mach, cas;              /* -, m/s */
    double event_q;                /* the segment's end-event quantity */
    double event_rate;             /* its time derivative */
} msn_point;

/* Segment-start values an end event refers to. */
typedef struct msn_seg_start {
    double t, x, h, m_f; /* s, m, m, kg */
} msn_seg_start;

/* The reference mission of SPEC.md with the A320.md aircraft and the built-in polar constants
 * (polar off). */
void msn_mission_default(msn_mission *m);

/* Checks the whole program and the aircraft data for nonsense (unknown kind or event, thrust setting
 * outside [0, 1], Mach outside (0, 1), WF outside (0, 1], event kinds a segment cannot end on, ...).
 * Returns 0, or -1 with a message naming the segment id, the field and the value. */
int msn_mission_check(const msn_mission *m, char *err, size_t err_len);

const char *msn_kind_name(int kind);
const char *msn_event_name(int event);

/* Evaluates the equations of segment `sg` at time t and state y with the drag input `drag` (ignored with the polar).
 * Returns 0, or -1 with a message (naming the segment, the quantity and the state) when the point is
 * outside the model (Mach >= 1, altitude outside the ISA range, |climb rate| >= V, no lift, ...). */
int msn_point_eval(const msn_mission *m, const msn_segment *sg, const msn_seg_start *s0, double drag, double t,
                   const double y[MSN_NY], msn_point *p, char *err, size_t err_len);

/* The end-event target as the value of event_q. */
double msn_event_target(const msn_segment *sg);

#endif
