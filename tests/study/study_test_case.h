/* study_test_case.h: the reduced case the study tests fly: the a320 case's files with a short program
 * (take-off weight fraction, acceleration, CAS climbs (250 kt to FL100, accelerate, 300 kt to Mach 0.76), a distance-ended cruise, an idle Mach
 * descent, the landing weight fraction), optionally with one text replacement in case.json.
 * The short program keeps every flight's cost to a few analyses per step (one Mach number in cruise);
 * its cruise is the second cruise that payload-range adjusts. */
#ifndef STUDY_TEST_CASE_H
#define STUDY_TEST_CASE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "test_util.h"

static const char *study_test_program =
    "{\n \"_doc\": \"study tests: a short program\",\n \"segments\": [\n"
    "  {\"id\": \"1.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9959, \"end\": {\"fl\": 30}},\n"
    "  {\"id\": \"2.4\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 6.096, \"thrust_setting\": 0.773, \"end\": {\"cas_kt\": 250}},\n"
    "  {\"id\": \"2.5\", \"kind\": \"climb_cas\", \"cas_kt\": 250, \"thrust_setting\": 0.587, \"end\": {\"fl\": 100}},\n"
    "  {\"id\": \"2.6\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 1.524, \"thrust_setting\": 0.556, \"end\": {\"cas_kt\": 300}},\n"
    "  {\"id\": \"2.7\", \"kind\": \"climb_cas\", \"cas_kt\": 300, \"thrust_setting\": 0.641, \"end\": {\"mach\": 0.76}},\n"
    "  {\"id\": \"3.3\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.76, \"end\": {\"distance_km\": 500}},\n"
    "  {\"id\": \"4.1\", \"kind\": \"descent_mach\", \"mach\": 0.76, \"thrust_setting\": 0.0, \"end\": {\"fl\": 30}},\n"
    "  {\"id\": \"5.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9919, \"end\": {\"fl\": 0}}\n"
    " ],\n \"start\": {\"payload_kg\": 20000, \"tow_kg\": 77000},\n \"sample_points\": {\"n\": [2]}\n}\n";

/* The study test's program: the short program with the segments of the 12 mission design variables (the
 * climb at Mach 0.76 to FL328, the acceleration to Mach 0.78, a first cruise to fuel ratio 0.98, the step
 * climb of FL20, the second cruise), so that the profile optimisations have every variable; the start
 * fixes the initial fuel (MTOW - payload - the initial OEM 42,100 kg) and the reserve 2,700 kg (Mission's
 * default: 5 % contingency + 200 NM alternate + 30 min hold, fmus/mission/README.md). */
#define STUDY_TEST_PROFILE_PROGRAM \
    "{\n \"_doc\": \"study tests: a short program with the study's mission variables\",\n \"segments\": [\n" \
    "  {\"id\": \"1.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9959, \"end\": {\"fl\": 30}},\n" \
    "  {\"id\": \"2.4\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 6.096, \"thrust_setting\": 0.773, \"end\": {\"cas_kt\": 250}},\n" \
    "  {\"id\": \"2.5\", \"kind\": \"climb_cas\", \"cas_kt\": 250, \"thrust_setting\": 0.587, \"end\": {\"fl\": 100}},\n" \
    "  {\"id\": \"2.6\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 1.524, \"thrust_setting\": 0.556, \"end\": {\"cas_kt\": 300}},\n" \
    "  {\"id\": \"2.7\", \"kind\": \"climb_cas\", \"cas_kt\": 300, \"thrust_setting\": 0.641, \"end\": {\"mach\": 0.76}},\n" \
    "  {\"id\": \"2.8\", \"kind\": \"climb_mach\", \"mach\": 0.76, \"thrust_setting\": 0.672, \"end\": {\"fl\": 328}},\n" \
    "  {\"id\": \"2.9\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 0.0, \"thrust_setting\": 0.678, \"end\": {\"mach\": 0.78}},\n" \
    "  {\"id\": \"3.1\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.78, \"end\": {\"fuel_ratio\": 0.98}},\n" \
    "  {\"id\": \"3.2\", \"kind\": \"climb_rate_mach\", \"climb_rate_m_s\": 1.524, \"mach\": 0.78, \"end\": {\"delta_fl\": 20}},\n" \
    "  {\"id\": \"3.3\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.78, \"end\": {\"distance_km\": 500}},\n" \
    "  {\"id\": \"4.1\", \"kind\": \"descent_mach\", \"mach\": 0.78, \"thrust_setting\": 0.0, \"end\": {\"fl\": 30}},\n" \
    "  {\"id\": \"5.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9919, \"end\": {\"fl\": 0}}\n" \
    " ],\n \"start\": {\"payload_kg\": 20000, \"tow_kg\": 77000, \"fuel_kg\": 14900, \"min_landing_fuel_kg\": 2700},\n" \
    " \"sample_points\": {\"n\": [2]}\n}\n"

static void study_test_put(const char *dir, const char *name, const char *text)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    CHECK(f != NULL, path);
}

/* dir := the a320 case (a320 dir) with program text (NULL: the short program) and case.json's first
 * occurrence of `from` replaced by `to` (from NULL: unchanged). */
static void study_test_make_case(const char *a320, const char *dir, const char *program, const char *from,
                                 const char *to)
{
    static const char *const names[] = {"load_cases.json", "jig.json", "case.json"};
    mkdir(dir, 0777);
    for (int i = 0; i < 3; ++i) {
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", a320, names[i]);
        char *t = test_read_file(path);
        CHECK(t != NULL, path);
        if (!t)
            continue;
        char *p = i == 2 && from ? strstr(t, from) : NULL;
        if (i == 2 && from)
            CHECK(p != NULL, from);
        if (p) {
            size_t n = strlen(t) - strlen(from) + strlen(to) + 1;
            char *o = malloc(n);
            snprintf(o, n, "%.*s%s%s", (int)(p - t), t, to, p + strlen(from));
            free(t);
            t = o;
        }
        study_test_put(dir, names[i], t);
        free(t);
    }
    study_test_put(dir, "mission.json", program ? program : study_test_program);
}

#endif
