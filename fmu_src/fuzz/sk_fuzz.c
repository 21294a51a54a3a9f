/* sk_fuzz.c -- a seeded random driver of the FMU's C API (FMI 2.0 and FMI 3.0, Co-Simulation
 * and Model Exchange), linked statically with one FMU's sources (fmi2.c AND fmi3.c over the
 * same model_data.c) and meant to run under -fsanitize=address,undefined.
 *
 *     sk_fuzz CALLS SEED      issue CALLS random FMI calls; exit 0 when every invariant held
 *
 * Up to SLOTS instances live at once, each of a random kind (FMI 2 CS/ME, FMI 3 CS/ME).  Each
 * call is picked at random among the FMI functions -- in or out of order -- with random and
 * bad value references (unknown, wrong type, computed variables), values (NaN, +-Inf, huge,
 * negative, denormal, just outside min/max), steps (0, negative, NaN, huge, wrong
 * communication point), NULL arrays, FMU states saved/restored/serialised and deserialised
 * from corrupted bytes, reset, terminate and free.  The contract a conforming importer keeps
 * is kept (array lengths match the counts, pointers are live), everything else is random.
 *
 * Invariants checked (each violation is printed and counted; exit status 1 if any):
 *   - every non-OK status (Warning/Discard/Error/Fatal) comes with at least one log message
 *     to the instance's logger during that call;
 *   - after an OK doStep / getter, the Float64/Real values read are finite;
 *   - a call never takes longer than MAX_CALL_S seconds (a hang shows as a timeout);
 *   - no crash and no sanitizer report (the sanitizers abort the process).
 * The summary line "calls N ok N warning N discard N error N fatal N unlogged N
 * violations N instances N max_call_ms X" is what tests/test_robustness*.py parses.
 */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2Functions.h"
#include "fmi3Functions.h"
#include "sk_instance.h"
#include "sk_model.h"

#define SLOTS 4
#define MAX_CALL_S 5.0
#define MAX_NV 8

/* ---- random numbers (splitmix64) ---------------------------------------------------- */
static uint64_t rng_state;
#ifdef SK_LIBFUZZER
/* under libFuzzer the input bytes make the choices (one byte each, coverage-guided); the
 * values come from splitmix64 seeded by the input; when the bytes run out the run ends */
static const uint8_t *fz_data;
static size_t fz_size, fz_pos;
#endif
static uint64_t rnd(void)
{
    uint64_t z = (rng_state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}
static int rint_below(int n)
{
#ifdef SK_LIBFUZZER
    if (fz_pos < fz_size && n <= 256) return fz_data[fz_pos++] % n;
#endif
    return (int)(rnd() % (uint64_t)n);
}
static double runif(void) { return (double)(rnd() >> 11) * (1.0 / 9007199254740992.0); }
static int chance(double p)
{
#ifdef SK_LIBFUZZER
    if (fz_pos < fz_size) return (double)fz_data[fz_pos++] < p * 256.0;
#endif
    return runif() < p;
}

/* ---- bookkeeping ---------------------------------------------------------------------- */
enum { K_FMI2_CS, K_FMI2_ME, K_FMI3_CS, K_FMI3_ME, K_COUNT };
static const char *KIND_NAME[K_COUNT] = {"fmi2 CS", "fmi2 ME", "fmi3 CS", "fmi3 ME"};

typedef struct {
    int used, kind;
    void *c;                 /* fmi2Component or fmi3Instance */
    double t;                /* the time the harness believes the instance is at */
    void *state[2];          /* saved FMU states */
    char *ser;               /* serialised bytes of a state */
    size_t ser_size;
    int messages;            /* log messages received during the current call */
    int last;                /* status of the last call */
    fmi2CallbackFunctions cb;
} slot;

static slot slots[SLOTS];
static long n_calls, n_status[5], n_unlogged, n_violations, n_instances;
static double max_call_s;
/* OK calls of the functions that reach deep states (coverage of the random sequences) */
static const char *DEEP[] = {"fmi2ExitInitializationMode", "fmi3ExitInitializationMode",
                             "fmi2DoStep", "fmi3DoStep", "fmi2SetFMUstate", "fmi3SetFMUState",
                             "fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState",
                             "fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"};
#define NDEEP (sizeof DEEP / sizeof DEEP[0])
static long n_deep_ok[NDEEP];
static const char *current_fn = "";
static int verbose;

static void count_message(void *env, int status, const char *message)
{
    slot *s = env;
    if (s) s->messages++;
    if (verbose > 1) fprintf(stderr, "  log[%d] %s\n", status, message);
}

static void logger2(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                 fmi2String category, fmi2String message, ...)
{
    (void)name; (void)category;
    count_message(env, (int)status, message);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                 fmi3String message)
{
    (void)category;
    count_message(env, (int)status, message);
}

static void violation(const char *what)
{
    n_violations++;
    if (n_violations <= 50) fprintf(stderr, "VIOLATION in %s (call %ld): %s\n", current_fn,
                                    n_calls, what);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* every call goes through BEGIN/END: count it, time it, check the log invariant */
static double call_t0;
static void begin(slot *s, const char *fn)
{
    current_fn = fn;
    if (s) s->messages = 0;
    n_calls++;
    call_t0 = now_s();
}

static int end(slot *s, int status, int loggable)
{
    double dt = now_s() - call_t0;
    if (dt > max_call_s) max_call_s = dt;
    if (dt > MAX_CALL_S) violation("call took longer than MAX_CALL_S");
    if (status >= 0 && status <= 4) n_status[status]++;
    if (s) s->last = status;
    if (status == 0) {
        size_t k;
        for (k = 0; k < NDEEP; k++) if (strcmp(current_fn, DEEP[k]) == 0) n_deep_ok[k]++;
    }
    if (status != 0 && loggable && s && s->messages == 0) {
        n_unlogged++;
        if (n_unlogged <= 50)
            fprintf(stderr, "UNLOGGED status %d from %s (call %ld)\n", status, current_fn,
                    n_calls);
    }
    if (verbose) fprintf(stderr, "%ld %s -> %d\n", n_calls, current_fn, status);
    return status;
}

/* the FMI state of an instance, read from the core (both wrappers start with sk_instance *) */
static int fmi_state(const slot *s) { return (*(sk_instance *const *)s->c)->state; }

/* ---- random arguments ------------------------------------------------------------------- */
static const sk_var *sk_find_pub(unsigned int vr)
{
    int k;
    for (k = 0; k < SK_MODEL.nvars; k++) if (SK_MODEL.vars[k].vr == vr) return &SK_MODEL.vars[k];
    return NULL;
}

static const sk_var *random_var(void) { return &SK_MODEL.vars[rint_below(SK_MODEL.nvars)]; }

static unsigned int random_vr(int want_type)
{
    int k;
    switch (rint_below(10)) {
    case 0: return (unsigned int)rnd();                        /* anything */
    case 1: return 0u;                                         /* FMI 3: time */
    case 2: return SK_MODEL.vars[SK_MODEL.nvars - 1].vr + 1u;  /* just past the end */
    case 3: return 0xFFFFFFFFu;
    default:
        for (k = 0; k < 8; k++) {                              /* mostly of the right type */
            const sk_var *v = random_var();
            if (v->type == want_type || chance(0.15)) return v->vr;
        }
        return random_var()->vr;
    }
}

static double random_value(const sk_var *v)
{
    switch (rint_below(16)) {
    case 0: return NAN;
    case 1: return HUGE_VAL;
    case 2: return -HUGE_VAL;
    case 3: return chance(0.5) ? 1e300 : -1e300;
    case 4: return chance(0.5) ? DBL_MIN / 4.0 : -0.0;         /* denormal, negative zero */
    case 5: return -1.0;
    case 6: return 0.0;
    case 7: return v && isfinite(v->min) ? v->min - 1e-9 * (1.0 + fabs(v->min)) : -1e6;
    case 8: return v && isfinite(v->max) ? v->max + 1e-9 * (1.0 + fabs(v->max)) : 1e6;
    case 9: return v && isfinite(v->min) ? v->min : 1.0;
    case 10: return v && isfinite(v->max) ? v->max : 2.0;
    case 11: return (runif() - 0.5) * 1e4;
    default: /* a plausible value near the start value */
        return v ? v->start + (runif() - 0.5) * (1.0 + fabs(v->start)) : runif();
    }
}

static int random_int(const sk_var *v)
{
    switch (rint_below(8)) {
    case 0: return INT32_MIN;
    case 1: return INT32_MAX;
    case 2: return -1;
    case 3: return 0;
    case 4: return (int)(uint32_t)rnd();
    default:
        return v ? (int)v->start + rint_below(5) - 2 : rint_below(10);
    }
}

static double random_step(slot *s, double *t)
{
    *t = s->t;
    switch (rint_below(14)) {
    case 0: return 0.0;
    case 1: return -0.1;
    case 2: return NAN;
    case 3: return HUGE_VAL;
    case 4: return 1e300;
    case 5: return DBL_MIN;                       /* tiny but > 0: one substep */
    case 6: *t = s->t + 1.0; return 0.1;          /* wrong communication point */
    case 7: *t = NAN; return 0.1;
    case 8: return 2.0 + 3.0 * runif();           /* several substeps */
    default: return 0.01 + 0.49 * runif();        /* the system-level range */
    }
}

/* value references and values of nv variables for a get/set */
static size_t fill_vrs(unsigned int *vr, int type)
{
    size_t n = (size_t)rint_below(MAX_NV + 1), i;
    for (i = 0; i < n; i++) vr[i] = random_vr(type);
    return n;
}

static size_t integer_vrs(unsigned int *vr)
{
    size_t n = 0;
    int k;
    for (k = 0; k < SK_MODEL.nvars && n < MAX_NV; k++)
        if (SK_MODEL.vars[k].type == SK_T_INTEGER) vr[n++] = SK_MODEL.vars[k].vr;
    return n;
}

static void check_finite(const double *v, size_t n, const unsigned int *vr)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            char msg[128];
            snprintf(msg, sizeof msg, "OK getter returned a non-finite value (vr %u)", vr[i]);
            violation(msg);
        }
}

/* corrupt a copy of serialised bytes: flip bytes, truncate, or extend */
static char *corrupt(const char *src, size_t size, size_t *out_size)
{
    size_t n = size, i;
    char *b;
    int how = rint_below(5);
    if (how == 1 && n > 0) n = (size_t)rint_below((int)n);        /* truncated */
    if (how == 2) n = size + 1 + (size_t)rint_below(64);           /* extended */
    b = malloc(n ? n : 1);
    if (!b) return NULL;
    memset(b, 0xA5, n ? n : 1);
    memcpy(b, src, n < size ? n : size);
    if (how == 0 || how == 3)
        for (i = 0; i < 1 + (size_t)rint_below(8) && n > 0; i++) {
            size_t at = how == 3 && n > 64 ? 32 + (size_t)rint_below((int)(n - 32))
                                           : (size_t)rint_below((int)n);
            b[at] = (char)rnd();
        }
    if (how == 4 && n >= 64) {   /* an extreme double over one 8-byte slot of the payload */
        static const double EXTREME[5] = {NAN, HUGE_VAL, -1e300, 1e300, 4.5e15};
        /* white box: sk_instance.c's state header is 40 bytes, then the value array; half
         * of the time hit the slot of a random variable (an Integer one is the worst case) */
        const sk_var *v = random_var();
        size_t at = chance(0.5) && 40 + 8 * (size_t)v->offset + 8 <= n
                        ? 40 + 8 * (size_t)v->offset : 8 * (size_t)rint_below((int)(n / 8));
        memcpy(b + at, &EXTREME[rint_below(5)], sizeof(double));
    }
    *out_size = n;
    return b;
}

/* a legal value for a variable (to drive sequences deep into the stepping states) */
static double good_value(const sk_var *v)
{
    double x, u = runif();
    if (v->type == SK_T_BOOLEAN) return (double)rint_below(2);
    if (v->type == SK_T_INTEGER) {
        if (strstr(v->name, "components")) return (double)(1 + rint_below(40));
        if (strstr(v->name, "spectrum")) return (double)rint_below(4);
        if (strstr(v->name, "seed")) return (double)rint_below(1000);
        return v->start;
    }
    if (!strcmp(v->name, "sea.Hs")) return 5.0 * u;
    if (!strcmp(v->name, "sea.Tp")) return 4.0 + 11.0 * u;
    if (!strcmp(v->name, "solver.max_step")) return 0.01 + 0.1 * u;
    if (!strcmp(v->name, "wave.omega")) return 0.2 + 1.3 * u;
    if (!strcmp(v->name, "wave.amplitude")) return 2.0 * u;
    if (!strcmp(v->name, "wave.heading") || !strcmp(v->name, "sea.direction")) return 360.0 * u;
    if (!strcmp(v->name, "ship.speed")) return 10.0 * u;
    if (!strncmp(v->name, "force.external", 14)) return 2e6 * (u - 0.5);
    x = v->start + 0.2 * (u - 0.5) * (1.0 + fabs(v->start));
    if (x < v->min) x = v->min;
    if (x > v->max) x = v->max;
    return x;
}


/* ---- instances -------------------------------------------------------------------------- */
static void do_free(slot *s)
{
    int k;
    for (k = 0; k < 2; k++) {
        if (!s->state[k]) continue;
        if (s->kind <= K_FMI2_ME) fmi2FreeFMUstate(s->c, (fmi2FMUstate *)&s->state[k]);
        else fmi3FreeFMUState(s->c, (fmi3FMUState *)&s->state[k]);
        s->state[k] = NULL;
    }
    begin(s, "FreeInstance");
    if (s->kind <= K_FMI2_ME) fmi2FreeInstance(s->c); else fmi3FreeInstance(s->c);
    end(s, 0, 0);
    free(s->ser);
    memset(s, 0, sizeof *s);
}

static void do_instantiate(slot *s)
{
    int kind = rint_below(K_COUNT), bad = rint_below(12);
    const char *token = bad == 0 ? "{not-the-token}" : bad == 1 ? NULL : SK_MODEL.token;
    char name[32];
    void *c;
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->cb.logger = logger2;
    s->cb.allocateMemory = calloc;
    s->cb.freeMemory = free;
    s->cb.componentEnvironment = s;
    snprintf(name, sizeof name, "fuzz%ld", n_instances);
    begin(s, kind <= K_FMI2_ME ? "fmi2Instantiate" : "fmi3Instantiate");
    if (kind <= K_FMI2_ME) {
        fmi2Type type = bad == 2 ? (fmi2Type)7 : kind == K_FMI2_CS ? fmi2CoSimulation
                                                                    : fmi2ModelExchange;
        c = fmi2Instantiate(bad == 3 ? NULL : name, type, token, "file:///nowhere", &s->cb,
                            fmi2False, chance(0.5));
    } else if (kind == K_FMI3_CS) {
        c = fmi3InstantiateCoSimulation(bad == 3 ? NULL : name, token, NULL, fmi3False,
                                        chance(0.5), chance(0.3), fmi3False, NULL, 0, s, logger3,
                                        NULL);
    } else {
        c = fmi3InstantiateModelExchange(bad == 3 ? NULL : name, token, NULL, fmi3False,
                                         chance(0.5), s, logger3);
    }
    /* a refused instantiation returns NULL with a message (the only "status" it has) */
    end(s, c ? 0 : 3, 1);
    if ((bad <= 1 || (bad == 2 && kind <= K_FMI2_ME)) != (c == NULL)) violation("instantiate accepted a bad token/type, or "
                                             "refused a good one");
    if (!c) { memset(s, 0, sizeof *s); return; }
    s->used = 1;
    s->c = c;
    n_instances++;
}

/* ---- one random FMI 2 call -------------------------------------------------------------- */
static void fuzz2_op(slot *s, int op)
{
    fmi2Component c = s->c;
    unsigned int vr[MAX_NV];
    double rv[MAX_NV], t, h;
    int iv[MAX_NV], bv[MAX_NV], st = 0;
    size_t n, i;
    switch (op) {
    case 0: case 1:
        t = chance(0.1) ? NAN : chance(0.5) ? 0.0 : 100.0 * runif();
        begin(s, "fmi2SetupExperiment");
        st = fmi2SetupExperiment(c, fmi2False, 0.0, t, fmi2False, 0.0);
        if (st == 0) s->t = t;
        break;
    case 2: case 3:
        begin(s, "fmi2EnterInitializationMode"); st = fmi2EnterInitializationMode(c); break;
    case 4: case 5:
        begin(s, "fmi2ExitInitializationMode"); st = fmi2ExitInitializationMode(c); break;
    case 6: case 7: case 8: case 9: {
        double tt;
        h = random_step(s, &tt);
        begin(s, "fmi2DoStep");
        st = fmi2DoStep(c, tt, h, fmi2True);
        if (st == 0) s->t += h;
        break;
    }
    case 10: case 11:
        n = fill_vrs(vr, SK_T_REAL);
        for (i = 0; i < n; i++) { const sk_var *v = sk_find_pub(vr[i]); rv[i] = random_value(v); }
        begin(s, "fmi2SetReal");
        st = fmi2SetReal(c, chance(0.03) ? NULL : vr, n, rv);
        break;
    case 12: case 13:
        n = fill_vrs(vr, SK_T_REAL);
        begin(s, "fmi2GetReal");
        st = fmi2GetReal(c, vr, n, rv);
        if (st == 0) check_finite(rv, n, vr);
        break;
    case 14:
        n = fill_vrs(vr, SK_T_INTEGER);
        for (i = 0; i < n; i++) iv[i] = random_int(sk_find_pub(vr[i]));
        begin(s, "fmi2SetInteger"); st = fmi2SetInteger(c, vr, n, iv); break;
    case 15:
        n = fill_vrs(vr, SK_T_INTEGER);
        begin(s, "fmi2GetInteger"); st = fmi2GetInteger(c, vr, n, iv); break;
    case 16:
        n = fill_vrs(vr, SK_T_BOOLEAN);
        for (i = 0; i < n; i++) bv[i] = rint_below(3) - (chance(0.1) ? 7 : 0);
        begin(s, "fmi2SetBoolean"); st = fmi2SetBoolean(c, vr, n, bv); break;
    case 17:
        n = fill_vrs(vr, SK_T_BOOLEAN);
        begin(s, "fmi2GetBoolean"); st = fmi2GetBoolean(c, vr, n, bv); break;
    case 18: {
        int k = rint_below(2);
        size_t size;
        begin(s, "fmi2GetFMUstate");
        if (chance(0.05)) st = fmi2GetFMUstate(c, NULL);
        else if (chance(0.05)) { begin(s, "fmi2SerializedFMUstateSize(NULL)");
            st = fmi2SerializedFMUstateSize(c, s->state[k], chance(0.5) ? NULL : &size); }
        else if (chance(0.05)) { begin(s, "fmi2SetFMUstate(NULL)"); st = fmi2SetFMUstate(c, NULL); }
        else if (chance(0.05)) { begin(s, "fmi2DeSerializeFMUstate(NULL)");
            st = fmi2DeSerializeFMUstate(c, NULL, 16, (fmi2FMUstate *)&s->state[k]); }
        else st = fmi2GetFMUstate(c, (fmi2FMUstate *)&s->state[k]);
        break;
    }
    case 19: {
        int k = rint_below(2);
        if (!s->state[k]) return;
        begin(s, "fmi2SetFMUstate");
        st = fmi2SetFMUstate(c, s->state[k]);
        if (st == 0) {
            fmi2Real tt;
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &tt);
            s->t = tt;
            end(s, st, 1);
            n = integer_vrs(vr);   /* read the Integers of the restored state */
            begin(s, "fmi2GetInteger after fmi2SetFMUstate");
            st = fmi2GetInteger(c, vr, n, iv);
        }
        break;
    }
    case 20: {
        int k = rint_below(2);
        size_t size = 0;
        if (!s->state[k]) return;
        begin(s, "fmi2SerializedFMUstateSize");
        st = fmi2SerializedFMUstateSize(c, s->state[k], &size);
        end(s, st, 1);
        if (st != 0) return;
        free(s->ser);
        s->ser = malloc(size);
        s->ser_size = size;
        begin(s, "fmi2SerializeFMUstate");
        st = fmi2SerializeFMUstate(c, s->state[k], s->ser, chance(0.1) ? size - 1 : size);
        if (st != 0) { free(s->ser); s->ser = NULL; }
        break;
    }
    case 21: {
        int k = rint_below(2);
        size_t size;
        char *b;
        int before;
        if (!s->ser) return;
        before = fmi_state(s);
        b = chance(0.6) ? corrupt(s->ser, s->ser_size, &size) : NULL;
        begin(s, "fmi2DeSerializeFMUstate");
        if (b) st = fmi2DeSerializeFMUstate(c, b, size, (fmi2FMUstate *)&s->state[k]);
        else st = fmi2DeSerializeFMUstate(c, s->ser, s->ser_size, (fmi2FMUstate *)&s->state[k]);
        if (!b && st != 0 && before != SK_S_ERROR) violation("the FMU's own serialized state was refused");
        free(b);
        break;
    }
    case 22: begin(s, "fmi2Reset"); st = fmi2Reset(c); if (st == 0) s->t = 0.0; break;
    case 23: begin(s, "fmi2Terminate"); st = fmi2Terminate(c); break;
    case 24: /* Model Exchange calls (also on CS instances: out of order) */
        switch (rint_below(6)) {
        case 0: begin(s, "fmi2EnterEventMode"); st = fmi2EnterEventMode(c); break;
        case 1: begin(s, "fmi2EnterContinuousTimeMode"); st = fmi2EnterContinuousTimeMode(c);
            break;
        case 2: {
            fmi2EventInfo info;
            begin(s, "fmi2NewDiscreteStates");
            st = fmi2NewDiscreteStates(c, chance(0.1) ? NULL : &info);
            break;
        }
        case 3: {
            fmi2Boolean a, b;
            begin(s, "fmi2CompletedIntegratorStep");
            st = fmi2CompletedIntegratorStep(c, fmi2True, &a, &b);
            break;
        }
        case 4:
            t = chance(0.1) ? NAN : s->t + 0.05 * runif();
            begin(s, "fmi2SetTime"); st = fmi2SetTime(c, t); break;
        default: begin(s, "fmi2GetEventIndicators");
            st = fmi2GetEventIndicators(c, rv, (size_t)rint_below(2)); break;
        }
        break;
    case 25: case 26: {
        double x[256];
        size_t nx = (size_t)SK_MODEL.nx + (chance(0.1) ? 1 : 0);
        if (nx > 256) return;
        switch (rint_below(3)) {
        case 0: begin(s, "fmi2GetContinuousStates"); st = fmi2GetContinuousStates(c, x, nx);
            break;
        case 1: begin(s, "fmi2GetDerivatives"); st = fmi2GetDerivatives(c, x, nx);
            if (st == 0) check_finite(x, nx, vr);
            break;
        default:
            for (i = 0; i < nx; i++) x[i] = chance(0.02) ? NAN : 0.01 * (runif() - 0.5);
            begin(s, "fmi2SetContinuousStates"); st = fmi2SetContinuousStates(c, x, nx);
            break;
        }
        break;
    }
    case 27: {
        fmi2Status v;
        fmi2Real r;
        fmi2Boolean b;
        switch (rint_below(3)) {
        case 0: begin(s, "fmi2GetStatus"); st = fmi2GetStatus(c, fmi2DoStepStatus, &v); break;
        case 1: begin(s, "fmi2GetRealStatus");
            st = fmi2GetRealStatus(c, (fmi2StatusKind)rint_below(5), &r); break;
        default: begin(s, "fmi2GetBooleanStatus");
            st = fmi2GetBooleanStatus(c, (fmi2StatusKind)rint_below(5), &b); break;
        }
        break;
    }
    case 28: {
        unsigned int k[2];
        double dv[2] = {1.0, 0.0}, out[2];
        k[0] = random_vr(SK_T_REAL); k[1] = random_vr(SK_T_REAL);
        begin(s, "fmi2GetDirectionalDerivative");
        st = fmi2GetDirectionalDerivative(c, k, 1, k + 1, 1, dv, out);
        break;
    }
    default: {
        const char *cats[2] = {"logAll", "noSuchCategory"};
        begin(s, "fmi2SetDebugLogging");
        st = fmi2SetDebugLogging(c, chance(0.5), (size_t)rint_below(3), cats);
        break;
    }
    }
    end(s, st, 1);
}

/* ---- one random FMI 3 call -------------------------------------------------------------- */
static void fuzz3_op(slot *s, int op)
{
    fmi3Instance c = s->c;
    unsigned int vr[MAX_NV];
    double rv[MAX_NV], t, h;
    int32_t iv[MAX_NV];
    bool bv[MAX_NV];
    int st = 0;
    size_t n, i;
    switch (op) {
    case 0: case 1: case 2:
        t = chance(0.1) ? HUGE_VAL : chance(0.5) ? 0.0 : 100.0 * runif();
        begin(s, "fmi3EnterInitializationMode");
        st = fmi3EnterInitializationMode(c, fmi3False, 0.0, t, fmi3False, 0.0);
        if (st == 0) s->t = t;
        break;
    case 3: case 4:
        begin(s, "fmi3ExitInitializationMode"); st = fmi3ExitInitializationMode(c); break;
    case 5:
        begin(s, "fmi3EnterStepMode"); st = fmi3EnterStepMode(c); break;
    case 6: case 7: case 8: case 9: {
        double tt, last = 0.0;
        bool a, b, e;
        h = random_step(s, &tt);
        begin(s, "fmi3DoStep");
        st = fmi3DoStep(c, tt, h, fmi3True, &a, &b, &e, &last);
        if (st == 0) s->t += h;
        break;
    }
    case 10: case 11:
        n = fill_vrs(vr, SK_T_REAL);
        for (i = 0; i < n; i++) rv[i] = random_value(sk_find_pub(vr[i]));
        begin(s, "fmi3SetFloat64");
        st = fmi3SetFloat64(c, chance(0.03) ? NULL : vr, n, rv, chance(0.05) ? n + 1 : n);
        break;
    case 12: case 13:
        n = fill_vrs(vr, SK_T_REAL);
        begin(s, "fmi3GetFloat64");
        st = fmi3GetFloat64(c, vr, n, rv, n);
        if (st == 0) check_finite(rv, n, vr);
        break;
    case 14:
        n = fill_vrs(vr, SK_T_INTEGER);
        for (i = 0; i < n; i++) iv[i] = random_int(sk_find_pub(vr[i]));
        begin(s, "fmi3SetInt32"); st = fmi3SetInt32(c, vr, n, iv, n); break;
    case 15:
        n = fill_vrs(vr, SK_T_INTEGER);
        begin(s, "fmi3GetInt32"); st = fmi3GetInt32(c, vr, n, iv, n); break;
    case 16:
        n = fill_vrs(vr, SK_T_BOOLEAN);
        for (i = 0; i < n; i++) bv[i] = chance(0.5);
        begin(s, "fmi3SetBoolean"); st = fmi3SetBoolean(c, vr, n, bv, n); break;
    case 17:
        n = fill_vrs(vr, SK_T_BOOLEAN);
        begin(s, "fmi3GetBoolean"); st = fmi3GetBoolean(c, vr, n, bv, n); break;
    case 18: {
        int k = rint_below(2);
        size_t size;
        begin(s, "fmi3GetFMUState");
        if (chance(0.05)) st = fmi3GetFMUState(c, NULL);
        else if (chance(0.05)) { begin(s, "fmi3SerializedFMUStateSize(NULL)");
            st = fmi3SerializedFMUStateSize(c, s->state[k], chance(0.5) ? NULL : &size); }
        else if (chance(0.05)) { begin(s, "fmi3SetFMUState(NULL)"); st = fmi3SetFMUState(c, NULL); }
        else if (chance(0.05)) { begin(s, "fmi3DeserializeFMUState(NULL)");
            st = fmi3DeserializeFMUState(c, NULL, 16, (fmi3FMUState *)&s->state[k]); }
        else st = fmi3GetFMUState(c, (fmi3FMUState *)&s->state[k]);
        break;
    }
    case 19: {
        int k = rint_below(2);
        if (!s->state[k]) return;
        begin(s, "fmi3SetFMUState");
        st = fmi3SetFMUState(c, s->state[k]);
        if (st == 0) {
            unsigned int z = 0;
            double tt;
            fmi3GetFloat64(c, &z, 1, &tt, 1);
            s->t = tt;
            end(s, st, 1);
            n = integer_vrs(vr);   /* read the Integers of the restored state */
            begin(s, "fmi3GetInt32 after fmi3SetFMUState");
            st = fmi3GetInt32(c, vr, n, iv, n);
        }
        break;
    }
    case 20: {
        int k = rint_below(2);
        size_t size = 0;
        if (!s->state[k]) return;
        begin(s, "fmi3SerializedFMUStateSize");
        st = fmi3SerializedFMUStateSize(c, s->state[k], &size);
        end(s, st, 1);
        if (st != 0) return;
        free(s->ser);
        s->ser = malloc(size);
        s->ser_size = size;
        begin(s, "fmi3SerializeFMUState");
        st = fmi3SerializeFMUState(c, s->state[k], (fmi3Byte *)s->ser,
                                   chance(0.1) ? size - 1 : size);
        if (st != 0) { free(s->ser); s->ser = NULL; }
        break;
    }
    case 21: {
        int k = rint_below(2);
        size_t size;
        char *b;
        int before;
        if (!s->ser) return;
        before = fmi_state(s);
        b = chance(0.6) ? corrupt(s->ser, s->ser_size, &size) : NULL;
        begin(s, "fmi3DeserializeFMUState");
        if (b) st = fmi3DeserializeFMUState(c, (fmi3Byte *)b, size, (fmi3FMUState *)&s->state[k]);
        else st = fmi3DeserializeFMUState(c, (fmi3Byte *)s->ser, s->ser_size,
                                          (fmi3FMUState *)&s->state[k]);
        if (!b && st != 0 && before != SK_S_ERROR) violation("the FMU's own serialized state was refused");
        free(b);
        break;
    }
    case 22: begin(s, "fmi3Reset"); st = fmi3Reset(c); if (st == 0) s->t = 0.0; break;
    case 23: begin(s, "fmi3Terminate"); st = fmi3Terminate(c); break;
    case 24:
        switch (rint_below(6)) {
        case 0: begin(s, "fmi3EnterEventMode"); st = fmi3EnterEventMode(c); break;
        case 1: begin(s, "fmi3EnterContinuousTimeMode"); st = fmi3EnterContinuousTimeMode(c);
            break;
        case 2: {
            bool a, b, d, e, f;
            double g;
            begin(s, "fmi3UpdateDiscreteStates");
            st = fmi3UpdateDiscreteStates(c, &a, &b, &d, &e, &f, &g);
            break;
        }
        case 3: {
            bool a, b;
            begin(s, "fmi3CompletedIntegratorStep");
            st = fmi3CompletedIntegratorStep(c, fmi3True, &a, &b);
            break;
        }
        case 4:
            t = chance(0.1) ? -HUGE_VAL : s->t + 0.05 * runif();
            begin(s, "fmi3SetTime"); st = fmi3SetTime(c, t); break;
        default: begin(s, "fmi3GetEventIndicators");
            st = fmi3GetEventIndicators(c, rv, (size_t)rint_below(2)); break;
        }
        break;
    case 25: case 26: {
        double x[256];
        size_t nx = (size_t)SK_MODEL.nx + (chance(0.1) ? 1 : 0);
        if (nx > 256) return;
        switch (rint_below(3)) {
        case 0: begin(s, "fmi3GetContinuousStates"); st = fmi3GetContinuousStates(c, x, nx);
            break;
        case 1: begin(s, "fmi3GetContinuousStateDerivatives");
            st = fmi3GetContinuousStateDerivatives(c, x, nx);
            if (st == 0) check_finite(x, nx, vr);
            break;
        default:
            for (i = 0; i < nx; i++) x[i] = chance(0.02) ? HUGE_VAL : 0.01 * (runif() - 0.5);
            begin(s, "fmi3SetContinuousStates"); st = fmi3SetContinuousStates(c, x, nx);
            break;
        }
        break;
    }
    case 27: {
        double f32 = 0.0;
        unsigned int k = random_vr(SK_T_REAL);
        begin(s, "fmi3GetFloat32");
        st = fmi3GetFloat32(c, &k, (size_t)rint_below(2), (float *)(void *)&f32, 1);
        break;
    }
    case 28: {
        unsigned int k[2];
        double seed = 1.0, out = 0.0;
        k[0] = random_vr(SK_T_REAL); k[1] = random_vr(SK_T_REAL);
        begin(s, "fmi3GetDirectionalDerivative");
        st = fmi3GetDirectionalDerivative(c, k, 1, k + 1, 1, &seed, 1, &out, 1);
        break;
    }
    default: {
        const char *cats[2] = {"logAll", "noSuchCategory"};
        begin(s, "fmi3SetDebugLogging");
        st = fmi3SetDebugLogging(c, chance(0.5), (size_t)rint_below(3), cats);
        break;
    }
    }
    end(s, st, 1);
}

static void fuzz2(slot *s) { fuzz2_op(s, rint_below(30)); }
static void fuzz3(slot *s) { fuzz3_op(s, rint_below(30)); }

/* ---- one legal call, following the FMI state machine ------------------------------------ */
static int settable(const sk_var *v, int state)
{
    if (state & (SK_S_ERROR | SK_S_TERMINATED)) return 0;
    if (v->causality == SK_C_INPUT) return 1;
    if (v->causality == SK_C_PARAMETER)   /* tunable: not in continuous-time mode */
        return (v->variability == SK_V_TUNABLE && !(state & SK_S_CONT))
               || state & (SK_S_INSTANTIATED | SK_S_INIT);
    return 0;
}

static void legal(slot *s)
{
    int fmi2 = s->kind <= K_FMI2_ME, state = fmi_state(s), st = 0, k;
    const sk_var *v = NULL;
    for (k = 0; k < 20 && !v; k++) { v = random_var(); if (!settable(v, state)) v = NULL; }
    if (v && (state & (SK_S_INSTANTIATED | SK_S_INIT) ? chance(0.5) : chance(0.1))) {
        double x = good_value(v);
        unsigned int vr = v->vr;
        begin(s, fmi2 ? "legal fmi2Set" : "legal fmi3Set");
        if (v->type == SK_T_REAL)
            st = fmi2 ? (int)fmi2SetReal(s->c, &vr, 1, &x) : (int)fmi3SetFloat64(s->c, &vr, 1, &x, 1);
        else if (v->type == SK_T_INTEGER) {
            int i = (int)x;
            int32_t i3 = (int32_t)x;
            st = fmi2 ? (int)fmi2SetInteger(s->c, &vr, 1, &i) : (int)fmi3SetInt32(s->c, &vr, 1, &i3, 1);
        } else {
            int b = (int)x;
            bool b3 = x != 0.0;
            st = fmi2 ? (int)fmi2SetBoolean(s->c, &vr, 1, &b) : (int)fmi3SetBoolean(s->c, &vr, 1, &b3, 1);
        }
        end(s, st, 1);
        if (st != 0) violation("a legal value in a legal state was refused");
        return;
    }
    if ((state & (SK_S_STEP | SK_S_CONT | SK_S_EVENT)) && chance(0.08)) {
        /* a save / serialise / (corrupted) deserialise / restore cycle, as random calls */
        if (fmi2) { fuzz2_op(s, 18); fuzz2_op(s, 20); fuzz2_op(s, 21); fuzz2_op(s, 19); }
        else { fuzz3_op(s, 18); fuzz3_op(s, 20); fuzz3_op(s, 21); fuzz3_op(s, 19); }
        return;
    }
    switch (state) {
    case SK_S_INSTANTIATED:
        if (fmi2) {
            begin(s, "fmi2SetupExperiment"); end(s, fmi2SetupExperiment(s->c, 0, 0, 0, 0, 0), 1);
            begin(s, "fmi2EnterInitializationMode"); st = fmi2EnterInitializationMode(s->c);
        } else {
            begin(s, "fmi3EnterInitializationMode");
            st = fmi3EnterInitializationMode(s->c, 0, 0.0, 0.0, 0, 0.0);
        }
        if (st == 0) s->t = 0.0;
        break;
    case SK_S_INIT:
        begin(s, fmi2 ? "fmi2ExitInitializationMode" : "fmi3ExitInitializationMode");
        st = fmi2 ? (int)fmi2ExitInitializationMode(s->c) : (int)fmi3ExitInitializationMode(s->c);
        break;
    case SK_S_EVENT:
        if (s->kind == K_FMI3_CS) { begin(s, "fmi3EnterStepMode"); st = fmi3EnterStepMode(s->c); }
        else if (fmi2) { begin(s, "fmi2EnterContinuousTimeMode"); st = fmi2EnterContinuousTimeMode(s->c); }
        else { begin(s, "fmi3EnterContinuousTimeMode"); st = fmi3EnterContinuousTimeMode(s->c); }
        break;
    case SK_S_STEP: {
        double h = 0.01 + 0.49 * runif(), y[3];
        unsigned int vr[3];
        if (chance(0.7)) {
            bool a, b, e;
            double last;
            begin(s, fmi2 ? "fmi2DoStep" : "fmi3DoStep");
            st = fmi2 ? (int)fmi2DoStep(s->c, s->t, h, fmi2True)
                      : (int)fmi3DoStep(s->c, s->t, h, fmi3True, &a, &b, &e, &last);
            if (st == 0) s->t += h;
        } else {
            for (k = 0; k < 3; k++) {
                const sk_var *o = random_var();
                while (o->type != SK_T_REAL) o = random_var();
                vr[k] = o->vr;
            }
            begin(s, fmi2 ? "fmi2GetReal" : "fmi3GetFloat64");
            st = fmi2 ? (int)fmi2GetReal(s->c, vr, 3, y) : (int)fmi3GetFloat64(s->c, vr, 3, y, 3);
            if (st == 0) check_finite(y, 3, vr);
        }
        break;
    }
    case SK_S_CONT: {
        double x[256], dx[256];
        size_t nx = (size_t)SK_MODEL.nx, i;
        double h = 0.001 + 0.01 * runif();
        if (nx > 256) return;
        begin(s, fmi2 ? "fmi2GetDerivatives" : "fmi3GetContinuousStateDerivatives");
        st = fmi2 ? (int)fmi2GetDerivatives(s->c, dx, nx)
                  : (int)fmi3GetContinuousStateDerivatives(s->c, dx, nx);
        end(s, st, 1);
        if (st != 0) return;
        check_finite(dx, nx, NULL);
        begin(s, fmi2 ? "fmi2GetContinuousStates" : "fmi3GetContinuousStates");
        st = fmi2 ? (int)fmi2GetContinuousStates(s->c, x, nx) : (int)fmi3GetContinuousStates(s->c, x, nx);
        end(s, st, 1);
        if (st != 0) return;
        for (i = 0; i < nx; i++) x[i] += h * dx[i];   /* explicit Euler (the importer's job) */
        s->t += h;
        begin(s, fmi2 ? "fmi2SetTime" : "fmi3SetTime");
        end(s, fmi2 ? (int)fmi2SetTime(s->c, s->t) : (int)fmi3SetTime(s->c, s->t), 1);
        begin(s, fmi2 ? "fmi2SetContinuousStates" : "fmi3SetContinuousStates");
        st = fmi2 ? (int)fmi2SetContinuousStates(s->c, x, nx) : (int)fmi3SetContinuousStates(s->c, x, nx);
        break;
    }
    default:   /* Terminated or Error */
        begin(s, fmi2 ? "fmi2Reset" : "fmi3Reset");
        st = fmi2 ? (int)fmi2Reset(s->c) : (int)fmi3Reset(s->c);
        if (st == 0) s->t = 0.0;
        break;
    }
    end(s, st, 1);
}

/* one step of the random walk: pick an instance, then a legal or a random call */
static void one_iteration(void)
{
    slot *s = &slots[rint_below(SLOTS)];
    if (!s->used) { do_instantiate(s); return; }
    if (chance(0.004)) { do_free(s); return; }
    if (s->last >= 3 && chance(0.7)) {   /* leave the Error state: reset (or free) */
        int st;
        if (chance(0.1)) { do_free(s); return; }
        begin(s, "Reset");
        st = s->kind <= K_FMI2_ME ? (int)fmi2Reset(s->c) : (int)fmi3Reset(s->c);
        end(s, st, 1);
        if (st == 0) s->t = 0.0;
        return;
    }
    if (chance(0.75)) legal(s);
    else if (s->kind <= K_FMI2_ME) fuzz2(s);
    else fuzz3(s);
}

#ifdef SK_LIBFUZZER
/* clang -fsanitize=fuzzer,address,undefined: each input is one sequence of up to 2 000 calls
 * on fresh instances; an unlogged refusal or a violated invariant aborts (a finding) */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int k;
    uint64_t seed = 1469598103934665603u;
    size_t i;
    for (i = 0; i < size; i++) seed = (seed ^ data[i]) * 1099511628211u;   /* FNV-1a */
    rng_state = seed;
    fz_data = data;
    fz_size = size;
    fz_pos = 0;
    n_calls = 0;
    while (fz_pos < fz_size && n_calls < 2000) one_iteration();
    for (k = 0; k < SLOTS; k++) if (slots[k].used) do_free(&slots[k]);
    if (n_unlogged || n_violations) abort();
    (void)KIND_NAME;
    return 0;
}
#else
int main(int argc, char **argv)
{
    long calls, k;
    if (argc < 3) {
        fprintf(stderr, "usage: sk_fuzz CALLS SEED [-v|-vv]\n");
        return 2;
    }
    calls = atol(argv[1]);
    rng_state = (uint64_t)strtoull(argv[2], NULL, 10);
    verbose = argc > 3 ? (int)strlen(argv[3]) - 1 : 0;
    while (n_calls < calls) one_iteration();
    for (k = 0; k < SLOTS; k++) if (slots[k].used) do_free(&slots[k]);
    printf("calls %ld ok %ld warning %ld discard %ld error %ld fatal %ld unlogged %ld "
           "violations %ld instances %ld max_call_ms %.3f\n", n_calls, n_status[0], n_status[1],
           n_status[2], n_status[3], n_status[4], n_unlogged, n_violations, n_instances,
           1e3 * max_call_s);
    for (k = 0; k < (long)NDEEP; k++) printf("ok %s %ld\n", DEEP[k], n_deep_ok[k]);
    (void)KIND_NAME;
    return n_unlogged || n_violations ? 1 : 0;
}
#endif
