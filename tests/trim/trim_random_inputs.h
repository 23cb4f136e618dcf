/* trim_random_inputs.h: random Trim core inputs for the derivative tests. */
#ifndef TRIM_RANDOM_INPUTS_H
#define TRIM_RANDOM_INPUTS_H

#include <math.h>

#include "test_util.h"
#include "trim_core.h"

/* Random Trim core inputs away from the tank switch (|F - 11,960 kg| > 100 kg, where the CG derivative
 * w.r.t. fuel is one-sided), shared by the core and the FMU tests. */
static void random_inputs(double in[TRIM_N_IN], unsigned long long *s)
{
    in[TRIM_IN_LIFT] = 8e5 + 6e5 * test_rand(s);
    in[TRIM_IN_DRAG] = 4e4 + 3e4 * test_rand(s);
    in[TRIM_IN_M_REF] = 4e5 * test_rand(s);
    in[TRIM_IN_THRUST] = 1.2e5 + 1.1e5 * test_rand(s);
    in[TRIM_IN_ALPHA] = 0.2 * test_rand(s);
    in[TRIM_IN_PAYLOAD] = 10000.0 + 9000.0 * test_rand(s);
    do in[TRIM_IN_FUEL] = 9339.0 + 9000.0 * test_rand(s);
    while (fabs(in[TRIM_IN_FUEL] - 11960.0) < 100.0);
    in[TRIM_IN_M_WING_HALF] = 3000.0 + 500.0 * test_rand(s);
    in[TRIM_IN_GAMMA] = 0.1 * test_rand(s);
    in[TRIM_IN_ACCEL] = test_rand(s);
    in[TRIM_IN_NZ] = 0.75 + 1.75 * test_rand(s);
}

#endif
