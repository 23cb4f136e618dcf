/* msn_jac.h: exact partial derivatives of the segment equations (msn_segment.h) by forward-mode dual
 * numbers, w.r.t. the state (x, h, V, m_f) and the inputs held over a step (drag input, operating empty
 * mass, the segment constants c1, c2).
 *
 * The speed law enters through the energy-share factor in closed form (ISA, kappa = 1.4, troposphere
 * lapse beta_T = -0.0065 K/m; Eurocontrol BADA 3 user manual, sec. 3.2):
 *   constant Mach: f = [1 + kappa R beta_T M^2/(2 g)]^-1 (troposphere), 1 (stratosphere)
 *   constant CAS:  f = [1 + kappa R beta_T M^2/(2 g) + phi(M)]^-1,
 *                  phi = (1 + 0.2 M^2)^-2.5 [(1 + 0.2 M^2)^3.5 - 1]
 * and (dV/dh) = (1/f - 1) g / V; it equals msn_segment.c's route through atm.c's conversion derivatives
 * (tests/mission/test_climb.c checks the two to 1e-9). The polar's implicit climb-rate equation is
 * differentiated by the implicit function theorem (one Newton step in dual arithmetic at the solution).
 */
#ifndef MSN_JAC_H
#define MSN_JAC_H

#include <stddef.h>

#include "msn_dual.h"
#include "msn_segment.h"

enum { MSN_D_X, MSN_D_H, MSN_D_V, MSN_D_MF, MSN_D_DRAG, MSN_D_OEM, MSN_D_C1, MSN_D_C2 };

typedef struct msn_point_jac {
    msn_point p;             /* values, as msn_point_eval */
    double dy[MSN_NY][MSN_ND]; /* d(dy_i/dt)/d z_k */
    double gamma[MSN_ND], n[MSN_ND], thrust[MSN_ND], eta[MSN_ND], fuel_flow[MSN_ND];
    double mass[MSN_ND], drag[MSN_ND], mach[MSN_ND], cas[MSN_ND];
} msn_point_jac;

/* Returns 0, or -1 with a message where msn_point_eval fails. Weight-fraction segments have no
 * equations (error). */
int msn_point_jacobian(const msn_mission *m, const msn_segment *sg, const msn_seg_start *s0, double drag,
                       double t, const double y[MSN_NY], msn_point_jac *j, char *err, size_t err_len);

#endif
