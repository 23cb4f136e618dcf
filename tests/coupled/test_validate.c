/* test_validate.c: the validation cruise point of docs/validation.md (coupled.validate), a320 case.
 *  - the drag break-down read from the aero unit sums to its CD (1e-12: the unit's own sum);
 *  - the trimmed point carries the weight: CL q S = m g within 1 % (the HTP and thrust terms are in the
 *    trim; the thrust's normal component at alpha 1.8 deg is 1.5 % of D, 0.1 % of the weight);
 *  - fuel flow = installed TSFC x drag and specific range = V / fuel flow (1e-12: definitions);
 *  - bands (docs/validation.md): overall Oswald factor within 0.05 of the public 0.787-0.80; L/D within 5 %
 *    of FAST-OAD's 16.05; installed TSFC in A320.md's 0.565-0.58; cruise fuel flow within 10 % of the
 *    FCOM's 2,553 kg/h (the goal of 5 % is missed: -6.8 %, see docs/validation.md); statically stable
 *    (neutral point aft of the CG).
 * Usage: test_validate <a320 case dir> <fmu dir>
 */
#include <stdio.h>

#include "atm.h"
#include "fmi2_types.h"
#include "mst_validate.h"
#include "planform.h"
#include "test_util.h"

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)category;
    if (status >= fmi2Error) printf("[%s] %s\n", instance, message);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        printf("usage: test_validate <a320 case dir> <fmu dir>\n");
        return 2;
    }
    char err[4096];
    mst_case *c = mst_case_load(argv[1], err, sizeof err);
    CHECK(c != NULL, err);
    mst_callbacks cb = {log_cb, NULL, 0};
    mst_system *s = c ? mst_system_open(c, argv[2], &cb, err, sizeof err) : NULL;
    CHECK(s != NULL, err);
    mst_validation v;
    if (s && mst_validate_cruise(s, 70000.0, &v, err, sizeof err) == 0) {
        pf_aircraft ac;
        pf_a320(&ac);
        atm_state a;
        atm_isa(v.altitude, &a, NULL);
        const double V = v.mach * a.a, q = 0.5 * a.rho * V * V;
        CHECK_REL(v.cd_profile + v.cd_induced + v.cd_wave + v.cd_viscous_lift, v.CD, 1e-12, 1.0, "CD = sum of parts");
        CHECK_REL(v.CL * q * ac.s_ref, v.mass * 9.80665, 0.01, 1.0, "CL q S = m g (1 %)");
        CHECK_REL(v.fuel_flow, v.tsfc * v.thrust, 1e-12, 1.0, "fuel flow = TSFC T");
        /* level unaccelerated flight, thrust along the engine axis (tilt 0 in the a320 case) */
        CHECK_REL(v.thrust * cos(v.alpha), v.drag, 1e-9, 1.0, "T cos(alpha + tilt) = D (engine-axis balance)");
        CHECK_REL(v.specific_range, V / v.fuel_flow, 1e-12, 1.0, "specific range = V / fuel flow");
        const double ff = 3600.0 * v.fuel_flow, tsfc = v.tsfc * 3600.0 * 9.80665;
        printf("CL %.4f CD %.5f (profile %.5f induced %.5f viscous lift %.5f wave %.5f) L/D %.2f e %.3f TSFC %.4f "
               "fuel flow %.0f kg/h SR %.4f NM/kg neutral point %.1f %% MAC CG %.1f %% MAC\n",
               v.CL, v.CD, v.cd_profile, v.cd_induced, v.cd_viscous_lift, v.cd_wave, v.ld, v.oswald, tsfc, ff,
               v.specific_range / 1852.0, 100.0 * v.np_mac, 100.0 * v.cg_mac);
        CHECK(fabs(v.oswald - 0.79) < 0.05, "overall Oswald factor within 0.05 of 0.787-0.80");
        CHECK(fabs(v.ld / 16.05 - 1.0) < 0.05, "L/D within 5 % of FAST-OAD's 16.0-16.1");
        CHECK(tsfc >= 0.565 && tsfc <= 0.58, "installed TSFC in 0.565-0.58");
        CHECK(fabs(ff / 2553.0 - 1.0) < 0.10, "fuel flow within 10 % of the FCOM's 2,553 kg/h");
        CHECK(v.static_margin > 0.0, "statically stable at the cruise CG");
    } else
        CHECK(0, err);
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
