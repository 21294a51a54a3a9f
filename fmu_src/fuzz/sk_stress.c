/* sk_stress.c -- threads and memory-cycle drivers of the FMU's C API, linked statically with
 * one FMU's sources (fmi2.c and fmi3.c over the same model_data.c).
 *
 *     sk_stress threads N STEPS   N instances (FMI 2 and FMI 3 CS alternately, each its own
 *                                 irregular sea: seed k, heading 30 k deg) stepped STEPS x
 *                                 0.1 s in N pthreads at once, then the same N runs one after
 *                                 the other; prints "threads N identical M" (M runs whose
 *                                 heave/roll/pitch histories are bitwise equal)
 *     sk_stress cycles N          N cycles of instantiate / initialise / 20 steps / get and
 *                                 set an FMU state / terminate / free, for FMI 2 CS, FMI 2 ME
 *                                 and FMI 3 CS in turn (meant for valgrind memcheck)
 */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fmi3Functions.h"
#include "sk_model.h"

#define MAX_THREADS 64
#define NOUT 3

static void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                    fmi2String category, fmi2String message, ...)
{
    (void)env; (void)name; (void)category;
    if (status != fmi2OK) fprintf(stderr, "fmi2 log %d: %s\n", (int)status, message);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message)
{
    (void)env; (void)category;
    if (status != fmi3OK) fprintf(stderr, "fmi3 log %d: %s\n", (int)status, message);
}

static const fmi2CallbackFunctions CB2 = {logger2, calloc, free, NULL, NULL};

static unsigned int vr_of(const char *name)
{
    int k;
    for (k = 0; k < SK_MODEL.nvars; k++)
        if (strcmp(SK_MODEL.vars[k].name, name) == 0) return SK_MODEL.vars[k].vr;
    fprintf(stderr, "no variable %s\n", name);
    exit(2);
}

typedef struct {
    int index, steps, failed;
    double *out;   /* (steps, NOUT) */
} run;

/* one instance's run: irregular sea (seed = index + 1), FMI 2 for even index, FMI 3 odd */
static void *one_run(void *arg)
{
    run *r = arg;
    unsigned int ivr[3] = {vr_of("sea.spectrum"), vr_of("sea.components"), vr_of("sea.seed")};
    unsigned int rvr[3] = {vr_of("sea.Hs"), vr_of("sea.Tp"), vr_of("sea.direction")};
    unsigned int ovr[NOUT] = {vr_of("motion.heave"), vr_of("motion.roll"), vr_of("motion.pitch")};
    double rval[3] = {3.0, 9.0, 0.0};
    int i;
    char name[32];
    rval[2] = 30.0 * r->index;
    snprintf(name, sizeof name, "run%d", r->index);
    if (r->index % 2 == 0) {
        int ival[3] = {1, 30, 0};
        fmi2Component c = fmi2Instantiate(name, fmi2CoSimulation, SK_MODEL.token, "", &CB2,
                                          fmi2False, fmi2False);
        ival[2] = r->index + 1;
        if (!c || fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0)
            || fmi2EnterInitializationMode(c) || fmi2SetInteger(c, ivr, 3, ival)
            || fmi2SetReal(c, rvr, 3, rval) || fmi2ExitInitializationMode(c)) {
            r->failed = 1;
            return NULL;
        }
        for (i = 0; i < r->steps; i++)
            if (fmi2DoStep(c, 0.1 * i, 0.1, fmi2True) || fmi2GetReal(c, ovr, NOUT, r->out + NOUT * i))
                r->failed = 1;
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    } else {
        int32_t ival[3] = {1, 30, 0};
        bool a, b, e;
        double last;
        fmi3Instance c = fmi3InstantiateCoSimulation(name, SK_MODEL.token, NULL, fmi3False,
                                                     fmi3False, fmi3False, fmi3False, NULL, 0,
                                                     NULL, logger3, NULL);
        ival[2] = r->index + 1;
        if (!c || fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0)
            || fmi3SetInt32(c, ivr, 3, ival, 3) || fmi3SetFloat64(c, rvr, 3, rval, 3)
            || fmi3ExitInitializationMode(c)) {
            r->failed = 1;
            return NULL;
        }
        for (i = 0; i < r->steps; i++)
            if (fmi3DoStep(c, 0.1 * i, 0.1, fmi3True, &a, &b, &e, &last)
                || fmi3GetFloat64(c, ovr, NOUT, r->out + NOUT * i, NOUT))
                r->failed = 1;
        fmi3Terminate(c);
        fmi3FreeInstance(c);
    }
    return NULL;
}

static int threads(int n, int steps)
{
    run par[MAX_THREADS], ser[MAX_THREADS];
    pthread_t th[MAX_THREADS];
    int k, identical = 0, failed = 0;
    if (n < 1 || n > MAX_THREADS || steps < 1) return 2;
    for (k = 0; k < n; k++) {
        par[k].index = ser[k].index = k;
        par[k].steps = ser[k].steps = steps;
        par[k].failed = ser[k].failed = 0;
        par[k].out = calloc((size_t)steps * NOUT, sizeof(double));
        ser[k].out = calloc((size_t)steps * NOUT, sizeof(double));
    }
    for (k = 0; k < n; k++) pthread_create(&th[k], NULL, one_run, &par[k]);
    for (k = 0; k < n; k++) pthread_join(th[k], NULL);
    for (k = 0; k < n; k++) one_run(&ser[k]);
    for (k = 0; k < n; k++) {
        failed += par[k].failed + ser[k].failed;
        if (memcmp(par[k].out, ser[k].out, (size_t)steps * NOUT * sizeof(double)) == 0
            && ser[k].out[NOUT * (steps - 1)] != 0.0)
            identical++;
        /* distinct runs must differ (a shared hidden state would make them equal) */
        if (k > 0 && memcmp(ser[k].out, ser[0].out, (size_t)steps * NOUT * sizeof(double)) == 0)
            failed++;
    }
    for (k = 0; k < n; k++) { free(par[k].out); free(ser[k].out); }
    printf("threads %d identical %d failed %d\n", n, identical, failed);
    return identical == n && failed == 0 ? 0 : 1;
}

static int cycles(int n)
{
    unsigned int amp[3] = {vr_of("wave.amplitude"), vr_of("wave.omega"), vr_of("wave.heading")};
    double wave[3] = {1.0, 0.7, 150.0};
    int k, i, bad = 0;
    for (k = 0; k < n; k++) {
        int kind = k % 3;
        if (kind < 2) {
            fmi2Component c = fmi2Instantiate("cycle", kind == 0 ? fmi2CoSimulation
                                                                  : fmi2ModelExchange,
                                              SK_MODEL.token, "", &CB2, fmi2False, fmi2False);
            fmi2FMUstate st = NULL;
            size_t size = 0;
            fmi2Byte *buf;
            if (!c) return 1;
            bad |= fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
            bad |= fmi2EnterInitializationMode(c) | fmi2SetReal(c, amp, 3, wave);
            bad |= fmi2ExitInitializationMode(c);
            if (kind == 0) {
                for (i = 0; i < 20; i++) bad |= fmi2DoStep(c, 0.1 * i, 0.1, fmi2True);
            } else {
                double x[256], dx[256];
                size_t nx = (size_t)SK_MODEL.nx, j;
                bad |= fmi2EnterContinuousTimeMode(c);
                for (i = 0; i < 20 && nx <= 256; i++) {
                    bad |= fmi2GetContinuousStates(c, x, nx) | fmi2GetDerivatives(c, dx, nx);
                    for (j = 0; j < nx; j++) x[j] += 0.01 * dx[j];
                    bad |= fmi2SetTime(c, 0.01 * (i + 1)) | fmi2SetContinuousStates(c, x, nx);
                }
            }
            bad |= fmi2GetFMUstate(c, &st) | fmi2SerializedFMUstateSize(c, st, &size);
            buf = malloc(size);
            bad |= fmi2SerializeFMUstate(c, st, buf, size);
            bad |= fmi2DeSerializeFMUstate(c, buf, size, &st) | fmi2SetFMUstate(c, st);
            free(buf);
            bad |= fmi2FreeFMUstate(c, &st) | fmi2Terminate(c);
            fmi2FreeInstance(c);
        } else {
            fmi3Instance c = fmi3InstantiateCoSimulation("cycle", SK_MODEL.token, NULL,
                                                         fmi3False, fmi3False, fmi3False,
                                                         fmi3False, NULL, 0, NULL, logger3,
                                                         NULL);
            fmi3FMUState st = NULL;
            size_t size = 0;
            fmi3Byte *buf;
            bool a, b, e;
            double last;
            if (!c) return 1;
            bad |= fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0);
            bad |= fmi3SetFloat64(c, amp, 3, wave, 3) | fmi3ExitInitializationMode(c);
            for (i = 0; i < 20; i++) bad |= fmi3DoStep(c, 0.1 * i, 0.1, fmi3True, &a, &b, &e, &last);
            bad |= fmi3GetFMUState(c, &st) | fmi3SerializedFMUStateSize(c, st, &size);
            buf = malloc(size);
            bad |= fmi3SerializeFMUState(c, st, buf, size);
            bad |= fmi3DeserializeFMUState(c, buf, size, &st) | fmi3SetFMUState(c, st);
            free(buf);
            bad |= fmi3FreeFMUState(c, &st) | fmi3Terminate(c);
            fmi3FreeInstance(c);
        }
    }
    printf("cycles %d bad %d\n", n, bad);
    return bad ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc >= 4 && strcmp(argv[1], "threads") == 0) return threads(atoi(argv[2]), atoi(argv[3]));
    if (argc >= 3 && strcmp(argv[1], "cycles") == 0) return cycles(atoi(argv[2]));
    fprintf(stderr, "usage: sk_stress threads N STEPS | cycles N\n");
    return 2;
}
