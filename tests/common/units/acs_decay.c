/* acs_decay.c: exact step of x' = -k x + u (see acs_decay.h). */
#include "acs_decay.h"

#include <math.h>

void acs_decay_calculate(acs_decay_state *s)
{
    if (!s->started) {
        s->x = s->x0;
        s->started = 1;
    }
    s->y = 2.0 * s->x + s->u;
    s->tau = 1.0 / s->k;
}

void acs_decay_step(acs_decay_state *s, double h)
{
    acs_decay_calculate(s); /* x defined even if no output was read before the first step */
    if (!s->frozen)
        s->x = s->x + (s->u / s->k - s->x) * (-expm1(-s->k * h));
    s->n_steps++;
    s->y = 2.0 * s->x + s->u;
}
