/* mst_cmd_reserve.c: `aerocosim reserve <case>`: the reference program's fixed initial fuel and default
 * minimum landing fuel, computed once with the initial design (like the jig twist) and stored in mission.json.
 *
 * A320.md (Reference mission start, Reserve): the reference mission is the initial design's payload-range
 * corner, take-off at tow_kg (MTOW) with the maximum payload, so its initial fuel is
 *     fuel_kg = tow_kg - payload_kg - OEM(initial design),
 * and every later design on the fixed profile takes off with that same fuel. The default minimum landing
 * fuel (the reserve constraint of range and profile optimisations) is the initial design's landing fuel,
 *     min_landing_fuel_kg = fuel_kg - trip fuel,
 * with the mission flown exactly as `aerocosim mission` flies it by default (MST_MISSION_DEFAULT_SCHEME,
 * MST_MISSION_DEFAULT_STEPS; --scheme/--steps override both), so that the initial design's landing-fuel
 * margin there is zero. The case's
 * units must hold the initial design (the defaults; run after `aerocosim jig`). The stored values are
 * ignored while computing (the initial fuel comes from tow_kg, the reserve does not enter the flight).
 * Output: the "start" object of <case>/mission.json rewritten (temporary file, renamed); the rest of the
 * file is kept byte for byte. A user who wants an operational reserve edits min_landing_fuel_kg.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_cmd_common.h"
#include "mst_commands.h"
#include "mst_mission_coupled.h"
#include "mst_mission_program.h"

void mst_cmd_reserve_help(void)
{
    printf("usage: aerocosim reserve <case dir> [--scheme euler|heun|simpson] [--steps N] [--fmu-dir DIR] [--verbose]\n"
           "  Flies the case's mission with the initial design (as 'aerocosim mission' does by default: simpson,\n"
           "  100 steps; --scheme and --steps change both, keep them equal to the mission runs compared) from\n"
           "  tow_kg - payload_kg - OEM of fuel and stores that initial fuel (fuel_kg) and the landing fuel\n"
           "  (min_landing_fuel_kg, the default reserve) in the \"start\" object of <case dir>/mission.json.\n");
}

int mst_cmd_reserve(int argc, char **argv)
{
    /* --scheme and --steps here, the common options in mst_cmd_parse */
    mst_mission_scheme scheme = MST_MISSION_DEFAULT_SCHEME;
    int steps = MST_MISSION_DEFAULT_STEPS, n = 0;
    char *rest[64];
    if (argc > 63) {
        fprintf(stderr, "aerocosim reserve: too many arguments (%d)\n", argc - 1);
        return 2;
    }
    for (int i = 0; i < argc && n < 63; ++i) {
        if (i > 0 && !strcmp(argv[i], "--scheme") && i + 1 < argc) {
            const char *v = argv[++i];
            if (mst_mission_scheme_parse(v, &scheme) != 0) {
                fprintf(stderr, "aerocosim reserve: --scheme \"%s\": must be euler, heun or simpson\n", v);
                return 2;
            }
        } else if (i > 0 && !strcmp(argv[i], "--steps") && i + 1 < argc) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 1 || v > 1000000) {
                fprintf(stderr, "aerocosim reserve: --steps \"%s\": must be an integer in 1..1000000\n", argv[i]);
                return 2;
            }
            steps = (int)v;
        } else
            rest[n++] = argv[i];
    }
    rest[n] = NULL;
    mst_cmd_opts o;
    if (mst_cmd_parse(n, rest, &o, mst_cmd_reserve_help)) return 2;
    mst_case *c = NULL;
    mst_system *s = NULL;
    if (mst_cmd_open(&o, &c, &s)) return 1;
    int rc = 1;
    char err[8192] = "";
    mst_mission_result res;
    memset(&res, 0, sizeof res);
    mst_mission_program prog;
    const char *mfile = mst_case_mission_file(c);
    if (!mfile) {
        fprintf(stderr, "aerocosim reserve: %s: the case names no mission file\n", mst_case_file(c));
        goto out;
    }
    if (mst_mission_program_load(mfile, &prog, err, sizeof err) != 0) goto fail;
    prog.has_fuel0 = 0;
    prog.has_min_landing_fuel = 0;
    mst_callbacks cb = {mst_cmd_log, &o.verbose, 0};
    mst_mission_coupled mc;
    if (mst_mission_coupled_fly(s, &prog, scheme, steps, 0.0, 1, &cb, &mc, &res, err, sizeof err) != 0)
        goto fail;
    prog.has_fuel0 = 1;
    prog.fuel0 = mc.m_fuel0;
    prog.has_min_landing_fuel = 1;
    prog.min_landing_fuel = mc.m_fuel0 - res.trip_fuel;
    char doc[1024];
    snprintf(doc, sizeof doc,
             "Written by 'aerocosim reserve' (master/coupled/mst_cmd_reserve.c): take-off at tow_kg (MTOW) with the "
             "maximum payload; fuel_kg = tow_kg - payload_kg - OEM of the initial design (%.2f kg), the fixed initial "
             "fuel of every design on this program; min_landing_fuel_kg = the initial design's landing fuel on it "
             "(%s, %d steps: trip fuel %.2f kg), the default reserve (A320.md). Edit min_landing_fuel_kg for an "
             "operational reserve.",
             mc.m_oem, mst_mission_scheme_name(scheme), steps, res.trip_fuel);
    if (mst_mission_program_write_start(mfile, &prog, doc, err, sizeof err) != 0) goto fail;
    printf("initial design: OEM %.2f kg, payload %.1f kg, take-off %.1f kg\n"
           "initial fuel %.3f kg, trip fuel %.3f kg, block time %.1f min, range %.1f km\n"
           "minimum landing fuel (reserve) %.3f kg\nwrote %s\n",
           mc.m_oem, prog.payload, mc.m_takeoff, prog.fuel0, res.trip_fuel, res.block_time / 60.0, res.range / 1000.0,
           prog.min_landing_fuel, mfile);
    rc = 0;
    goto out;
fail:
    fprintf(stderr, "aerocosim reserve: %s\n", err);
out:
    mst_mission_result_free(&res);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
