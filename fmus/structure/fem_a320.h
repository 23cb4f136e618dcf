/* fem_a320.h: the a320 wing box for fem_wing: geometry from the shared planform, allowances, engine, fuel
 * tank, a representative elliptic lift and the fully-stressed initial design. */
#ifndef FEM_A320_H
#define FEM_A320_H

#include <stddef.h>

#include "fem_wing.h"
#include "planform.h"

#define FEM_A320_MTOW 77000.0      /* kg, SPEC.md Table 1 */
#define FEM_A320_FUEL_WING 5980.0  /* kg, one wing tank (A320.md) */
#define FEM_A320_Y_TANK0 1.98      /* m, wing tank inboard end (A320.md) */
#define FEM_A320_Y_TANK1 13.5      /* m, wing tank outboard end (A320.md) */

/* Fills def from the planform (pf_a320) with the a320 material, allowances, engine and tank. */
void fem_a320_def(fem_wing_def *def);

/* Elliptic lift of total nz * mass * g over the whole span (both sides), the exposed part (y >= y_sob)
 * lumped on the stations (strip integrals, exact), acting at the quarter chord (fz and the moment my
 * about the station). load[6 * i + k] in N, N m. Used to size the initial design. */
void fem_a320_elliptic_load(const pf_wing *w, double nz, double mass, double *load);

/* The same with the planform-proportional distribution l(y) = nz m g c(y) / S (constant section lift
 * coefficient; S = the trapezoid area of both sides), strip integrals exact (c is linear per panel). */
void fem_a320_chord_load(const pf_wing *w, double nz, double mass, double *load);

/* Fully-stressed initial design (fem_a320.c documents the cases and the rounding). Returns 0, or -1 with
 * a message in err. */
int fem_a320_initial_design(double *x, char *err, size_t err_len);

#endif
