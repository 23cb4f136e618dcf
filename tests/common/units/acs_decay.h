/* acs_decay.h: core of the AcsDecay test unit, a first-order decay integrated exactly over each step.
 *
 *   x' = -k x + u,   x(t0) = x0,   y = 2 x + u
 *   x(t + h) = x e^{-kh} + (u/k) (1 - e^{-kh})   (u held over the step; exact for constant u)
 * written with expm1 so that small k h loses no digits: x(t+h) = x + (u/k - x) (-expm1(-k h)).
 * Dimensionless test quantities (k in 1/s). When `frozen` is true a step leaves x unchanged.
 */
#ifndef ACS_DECAY_H
#define ACS_DECAY_H

typedef struct acs_decay_state {
    double k;       /* 1/s, tunable parameter, > 0 */
    double x0;      /* initial value of x */
    double u;       /* input */
    double x;       /* output: the state */
    double y;       /* output: 2 x + u */
    double tau;     /* s, calculated parameter 1/k */
    int n_steps;    /* output: steps taken */
    int frozen;     /* Boolean parameter (tunable) */
    int started;    /* internal: x has been initialised from x0 (first calculate) */
    int pad_;
} acs_decay_state;

/* Outputs from the state: initialises x from x0 on the first call after (re)start. */
void acs_decay_calculate(acs_decay_state *s);
/* Advances x exactly by h with u held. */
void acs_decay_step(acs_decay_state *s, double h);

#endif
