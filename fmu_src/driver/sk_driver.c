/* sk_driver.c -- a minimal FMI 2.0 Co-Simulation driver linked statically with one FMU's
 * sources (no dlopen): used by the tests under -fsanitize=address,undefined and by the
 * benchmark.  Usage:
 *     sk_driver check                         exercise the API, exit 0 when all checks pass
 *     sk_driver bench STOP STEP COMPONENTS    irregular JONSWAP sea Hs 4 m, Tp 10 s; prints
 *                                             the CPU time of the steps, a fingerprint of
 *                                             the heave trace and the heave RMS
 *     sk_driver bench-regular STOP STEP AMPLITUDE OMEGA HEADING
 *                                             the same in one regular wave (models without
 *                                             the sea.* parameters, e.g. the nonlinear one)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"
#include "sk_model.h"

static int n_errors_logged = 0;
static char last_message[1024];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    (void)env; (void)name; (void)category;
    if (status >= fmi2Error) n_errors_logged++;
    strncpy(last_message, message, sizeof last_message - 1);
}

static const fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

static fmi2ValueReference vr_of(const char *name)
{
    int k;
    for (k = 0; k < SK_MODEL.nvars; k++)
        if (strcmp(SK_MODEL.vars[k].name, name) == 0) return SK_MODEL.vars[k].vr;
    fprintf(stderr, "no variable %s\n", name);
    exit(2);
}

static fmi2Component start(const char *name, double amp, double omega, double heading)
{
    fmi2Component c = fmi2Instantiate(name, fmi2CoSimulation, SK_MODEL.token, "", &CALLBACKS,
                                      fmi2False, fmi2False);
    fmi2ValueReference vr[3];
    fmi2Real val[3];
    if (!c) { fprintf(stderr, "instantiate failed\n"); exit(2); }
    vr[0] = vr_of("wave.amplitude"); vr[1] = vr_of("wave.omega"); vr[2] = vr_of("wave.heading");
    val[0] = amp; val[1] = omega; val[2] = heading;
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK
        || fmi2EnterInitializationMode(c) != fmi2OK || fmi2SetReal(c, vr, 3, val) != fmi2OK
        || fmi2ExitInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "initialization failed: %s\n", last_message);
        exit(2);
    }
    return c;
}

static int failures = 0;
#define EXPECT(cond, what) \
    do { if (!(cond)) { failures++; fprintf(stderr, "FAILED: %s\n", what); } } while (0)

static int check(void)
{
    fmi2Component a = start("a", 1.0, 0.6, 150.0), b = start("b", 0.5, 0.8, 90.0);
    fmi2Component a2;
    fmi2ValueReference heave = vr_of("motion.heave"), roll = vr_of("motion.roll");
    fmi2ValueReference hs = vr_of("sea.Hs"), amp = vr_of("wave.amplitude");
    fmi2FMUstate st = NULL, st2 = NULL;
    fmi2Real h1[50], h2[50], x, nan = NAN, neg = -1.0;
    size_t size = 0;
    fmi2Byte *buf;
    int i;
    double t = 0.0;

    for (i = 0; i < 100; i++, t += 0.1) {   /* interleaved instances */
        EXPECT(fmi2DoStep(a, t, 0.1, fmi2True) == fmi2OK, "doStep a");
        EXPECT(fmi2DoStep(b, t, 0.1, fmi2True) == fmi2OK, "doStep b");
    }
    /* the same run alone gives the same numbers */
    a2 = start("a2", 1.0, 0.6, 150.0);
    for (i = 0, t = 0.0; i < 100; i++, t += 0.1) fmi2DoStep(a2, t, 0.1, fmi2True);
    {
        fmi2Real ya, ya2;
        fmi2GetReal(a, &roll, 1, &ya);
        fmi2GetReal(a2, &roll, 1, &ya2);
        EXPECT(ya == ya2 && ya != 0.0, "instances independent");
    }
    /* state round trip, also through serialization */
    EXPECT(fmi2GetFMUstate(a, &st) == fmi2OK, "get state");
    for (i = 0; i < 50; i++, t += 0.1) { fmi2DoStep(a, t, 0.1, fmi2True); fmi2GetReal(a, &heave, 1, &h1[i]); }
    EXPECT(fmi2SerializedFMUstateSize(a, st, &size) == fmi2OK && size > 0, "state size");
    buf = malloc(size);
    EXPECT(fmi2SerializeFMUstate(a, st, buf, size) == fmi2OK, "serialize");
    EXPECT(fmi2DeSerializeFMUstate(a, buf, size, &st2) == fmi2OK, "deserialize");
    EXPECT(fmi2SetFMUstate(a, st2) == fmi2OK, "set state");
    t -= 5.0;
    for (i = 0; i < 50; i++, t += 0.1) { fmi2DoStep(a, t, 0.1, fmi2True); fmi2GetReal(a, &heave, 1, &h2[i]); }
    EXPECT(memcmp(h1, h2, sizeof h1) == 0, "state round trip exact");
    EXPECT(fmi2DeSerializeFMUstate(a, buf, size / 2, &st2) == fmi2Error, "short state rejected");
    free(buf);
    fmi2FreeFMUstate(a, &st);
    fmi2FreeFMUstate(a, &st2);
    /* a state taken before initialisation (no sea components) reused after it */
    {
        fmi2Component d = fmi2Instantiate("d", fmi2CoSimulation, SK_MODEL.token, "", &CALLBACKS,
                                          fmi2False, fmi2False);
        fmi2FMUstate s0 = NULL;
        fmi2ValueReference spec = vr_of("sea.spectrum");
        fmi2Integer one = 1;
        fmi2Real two = 2.0, y1, y2;
        EXPECT(fmi2GetFMUstate(d, &s0) == fmi2OK, "state before init");
        fmi2SetupExperiment(d, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        fmi2EnterInitializationMode(d);
        fmi2SetInteger(d, &spec, 1, &one);
        fmi2SetReal(d, &hs, 1, &two);
        EXPECT(fmi2ExitInitializationMode(d) == fmi2OK, "irregular sea init");
        for (i = 0, t = 0.0; i < 10; i++, t += 0.1) fmi2DoStep(d, t, 0.1, fmi2True);
        EXPECT(fmi2GetFMUstate(d, &s0) == fmi2OK, "reuse a state of another size");
        for (i = 0; i < 10; i++) fmi2DoStep(d, t + 0.1 * i, 0.1, fmi2True);
        fmi2GetReal(d, &heave, 1, &y1);
        EXPECT(fmi2SetFMUstate(d, s0) == fmi2OK, "restore");
        for (i = 0; i < 10; i++) fmi2DoStep(d, t + 0.1 * i, 0.1, fmi2True);
        fmi2GetReal(d, &heave, 1, &y2);
        EXPECT(y1 == y2 && y1 != 0.0, "irregular-sea state round trip");
        fmi2FreeFMUstate(d, &s0);
        fmi2FreeInstance(d);
    }
    /* bad values and calls */
    n_errors_logged = 0;
    EXPECT(fmi2SetReal(b, &amp, 1, &nan) == fmi2Error, "NaN input");
    EXPECT(strstr(last_message, "wave.amplitude") != NULL, "NaN message names the variable");
    fmi2FreeInstance(b);
    b = start("b", 0.5, 0.8, 90.0);
    EXPECT(fmi2SetReal(b, &hs, 1, &neg) == fmi2Error, "Hs set in step mode");
    fmi2FreeInstance(b);
    b = start("b", 0.5, 0.8, 90.0);
    EXPECT(fmi2DoStep(b, 0.0, 0.0, fmi2True) == fmi2Error, "step 0");
    fmi2FreeInstance(b);
    b = start("b", 0.5, 0.8, 90.0);
    {
        fmi2ValueReference bad = 123456789u;
        EXPECT(fmi2GetReal(b, &bad, 1, &x) == fmi2Error, "unknown vr");
        EXPECT(strstr(last_message, "123456789") != NULL, "unknown vr message");
    }
    fmi2FreeInstance(b);
    b = fmi2Instantiate("c", fmi2CoSimulation, SK_MODEL.token, "", &CALLBACKS, fmi2False,
                        fmi2False);
    EXPECT(fmi2DoStep(b, 0.0, 0.1, fmi2True) == fmi2Error, "doStep before init");
    EXPECT(fmi2Instantiate("d", fmi2CoSimulation, "{wrong}", "", &CALLBACKS, fmi2False,
                           fmi2False) == NULL, "wrong guid");
    EXPECT(n_errors_logged >= 6, "errors logged");
    fmi2FreeInstance(b);
    fmi2FreeInstance(a);
    fmi2FreeInstance(a2);
    printf("%d failures\n", failures);
    return failures ? 1 : 0;
}

/* FNV-1a of the bytes of x into h: a fingerprint of the whole heave trace, equal for two
 * runs only if every output is bit for bit the same */
static unsigned long long fnv1a(unsigned long long h, double x)
{
    unsigned char b[sizeof x];
    size_t k;
    memcpy(b, &x, sizeof x);
    for (k = 0; k < sizeof x; k++) h = (h ^ b[k]) * 1099511628211ULL;
    return h;
}

/* Step an initialised instance n times by `step` from t = 0, print the CPU time and the heave
 * trace's RMS and FNV-1a fingerprint, and free it.  0 on success, 2 on a failed step. */
static int timed_steps(fmi2Component c, long n, double step)
{
    fmi2ValueReference heave = vr_of("motion.heave");
    fmi2Real y = 0.0, sum2 = 0.0;
    unsigned long long hash = 14695981039346656037ULL;
    clock_t t0 = clock();
    long i;
    for (i = 0; i < n; i++) {
        if (fmi2DoStep(c, (double)i * step, step, fmi2True) != fmi2OK) return 2;
        fmi2GetReal(c, &heave, 1, &y);
        sum2 += y * y;
        hash = fnv1a(hash, y);
    }
    printf("wall_s %.6f steps %ld trace_fnv %016llx heave_rms %.17g\n",
           (double)(clock() - t0) / CLOCKS_PER_SEC, n, hash, sqrt(sum2 / (double)n));
    fmi2FreeInstance(c);
    return 0;
}

static int bench(double stop, double step, int components)
{
    fmi2Component c = fmi2Instantiate("bench", fmi2CoSimulation, SK_MODEL.token, "", &CALLBACKS,
                                      fmi2False, fmi2False);
    fmi2ValueReference ivr[3], rvr[3];
    fmi2Integer ival[3];
    fmi2Real rval[3];
    ivr[0] = vr_of("sea.spectrum"); ivr[1] = vr_of("sea.components"); ivr[2] = vr_of("sea.seed");
    ival[0] = 1; ival[1] = components; ival[2] = 1;
    rvr[0] = vr_of("sea.Hs"); rvr[1] = vr_of("sea.Tp"); rvr[2] = vr_of("sea.direction");
    rval[0] = 4.0; rval[1] = 10.0; rval[2] = 150.0;
    fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    fmi2EnterInitializationMode(c);
    fmi2SetInteger(c, ivr, 3, ival);
    fmi2SetReal(c, rvr, 3, rval);
    if (fmi2ExitInitializationMode(c) != fmi2OK) { fprintf(stderr, "%s\n", last_message); return 2; }
    return timed_steps(c, (long)floor(stop / step + 0.5), step);
}

static int bench_regular(double stop, double step, double amp, double omega, double heading)
{
    return timed_steps(start("bench", amp, omega, heading), (long)floor(stop / step + 0.5), step);
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "check") == 0) return check();
    if (argc >= 5 && strcmp(argv[1], "bench") == 0)
        return bench(atof(argv[2]), atof(argv[3]), atoi(argv[4]));
    if (argc >= 7 && strcmp(argv[1], "bench-regular") == 0)
        return bench_regular(atof(argv[2]), atof(argv[3]), atof(argv[4]), atof(argv[5]),
                             atof(argv[6]));
    fprintf(stderr, "usage: sk_driver check | bench STOP STEP COMPONENTS | bench-regular STOP "
            "STEP AMPLITUDE OMEGA HEADING\n");
    return 2;
}
