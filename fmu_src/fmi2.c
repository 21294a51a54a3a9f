/* fmi2.c -- FMI 2.0 Co-Simulation and Model Exchange over the instance core (sk_instance.c).
 * The binary serves both interface types; fmi2Instantiate's fmuType picks one. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "sk_derivatives.h"
#include "sk_events.h"
#include "sk_instance.h"

typedef struct {
    sk_instance *s;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    fmi2Real start_time;
    char name[128];
} fmi2_wrapper;

/* the FMI 2 logger takes a printf format: escape '%' in the message */
static void fmi2_log(void *env, int status, const char *category, const char *message)
{
    fmi2_wrapper *w = env;
    char buf[2048];
    size_t i, j = 0;
    if (!w || !w->logger) return;
    for (i = 0; message[i] && j + 2 < sizeof buf; i++) {
        if (message[i] == '%') buf[j++] = '%';
        buf[j++] = message[i];
    }
    buf[j] = '\0';
    w->logger(w->env, w->name, (fmi2Status)status, category, buf);
}

#define W(c) ((fmi2_wrapper *)(c))
#define CHECK(fn, mask)                                                 \
    do {                                                                \
        if (!c) return fmi2Error;                                       \
        if (sk_allowed(W(c)->s, fn, (mask)) != SK_OK) return fmi2Error; \
    } while (0)
#define ARRAYS(fn, n, a, b)                                                               \
    do {                                                                                  \
        if ((n) > 0 && (!(a) || !(b))) {                                                  \
            sk_log(W(c)->s, SK_ERROR, "logStatusError", "%s: NULL array argument", fn);    \
            return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);                                 \
        }                                                                                 \
    } while (0)

#define GET_STATES (SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED | SK_S_ERROR)
#define SET_STATES (SK_S_INSTANTIATED | SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT)

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    fmi2_wrapper *w;
    const char *name = instanceName ? instanceName : "";
    (void)fmuResourceLocation;
    (void)visible;
    if (!functions || !functions->logger) return NULL;
    if (!fmuGUID || strcmp(fmuGUID, SK_MODEL.token) != 0) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "fmi2Instantiate: wrong GUID (the modelDescription.xml does not "
                          "belong to this binary)");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "fmi2Instantiate: unknown fmuType");
        return NULL;
    }
    w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->logger = functions->logger;
    w->env = functions->componentEnvironment;
    strncpy(w->name, name, sizeof w->name - 1);
    w->s = sk_new(&SK_MODEL, name, fmuType == fmi2CoSimulation, fmi2_log, w, loggingOn ? 1 : 0);
    if (!w->s) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "fmi2Instantiate: out of memory");
        free(w);
        return NULL;
    }
    return w;
}

void fmi2FreeInstance(fmi2Component c)
{
    if (!c) return;
    sk_free(W(c)->s);
    free(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    size_t i;
    CHECK("fmi2SetDebugLogging", SK_S_ANY);
    W(c)->s->logging_on = loggingOn ? 1 : 0;
    for (i = 0; i < nCategories; i++) {
        const char *k = categories ? categories[i] : NULL;
        if (!k || (strcmp(k, "logStatusError") && strcmp(k, "logStatusWarning")
                   && strcmp(k, "logStatusDiscard") && strcmp(k, "logAll"))) {
            sk_log(W(c)->s, SK_WARNING, "logStatusWarning",
                   "fmi2SetDebugLogging: unknown log category '%s' ignored", k ? k : "(null)");
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    CHECK("fmi2SetupExperiment", SK_S_INSTANTIATED);
    if (!isfinite(startTime)) {
        sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2SetupExperiment: startTime %g is not "
               "finite", startTime);
        return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
    }
    W(c)->start_time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    CHECK("fmi2EnterInitializationMode", SK_S_INSTANTIATED);
    return (fmi2Status)sk_enter_init(W(c)->s, W(c)->start_time);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    CHECK("fmi2ExitInitializationMode", SK_S_INIT);
    return (fmi2Status)sk_exit_init(W(c)->s);
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    CHECK("fmi2Terminate", SK_S_STEP | SK_S_EVENT | SK_S_CONT);
    sk_log_statistics(W(c)->s);
    W(c)->s->state = SK_S_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    CHECK("fmi2Reset", SK_S_ANY);
    W(c)->start_time = 0.0;
    return (fmi2Status)sk_reset(W(c)->s);
}

/* ---- get / set ------------------------------------------------------------------------ */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    size_t i;
    CHECK("fmi2GetReal", GET_STATES);
    ARRAYS("fmi2GetReal", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        int st = sk_get(W(c)->s, "fmi2GetReal", vr[i], SK_T_REAL, &value[i]);
        if (st != SK_OK) return (fmi2Status)st;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    size_t i;
    CHECK("fmi2GetInteger", GET_STATES);
    ARRAYS("fmi2GetInteger", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        double d;
        int st = sk_get(W(c)->s, "fmi2GetInteger", vr[i], SK_T_INTEGER, &d);
        if (st != SK_OK) return (fmi2Status)st;
        value[i] = (fmi2Integer)d;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    size_t i;
    CHECK("fmi2GetBoolean", GET_STATES);
    ARRAYS("fmi2GetBoolean", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        double d;
        int st = sk_get(W(c)->s, "fmi2GetBoolean", vr[i], SK_T_BOOLEAN, &d);
        if (st != SK_OK) return (fmi2Status)st;
        value[i] = d != 0.0 ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)value;
    CHECK("fmi2GetString", GET_STATES);
    if (nvr == 0) return fmi2OK;
    sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2GetString: unknown value reference %u "
           "(this FMU has no String variables)", vr ? vr[0] : 0u);
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    size_t i;
    CHECK("fmi2SetReal", SET_STATES);
    ARRAYS("fmi2SetReal", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        int st = sk_set(W(c)->s, "fmi2SetReal", vr[i], SK_T_REAL, value[i]);
        if (st != SK_OK) return (fmi2Status)st;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    size_t i;
    CHECK("fmi2SetInteger", SET_STATES);
    ARRAYS("fmi2SetInteger", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        int st = sk_set(W(c)->s, "fmi2SetInteger", vr[i], SK_T_INTEGER, (double)value[i]);
        if (st != SK_OK) return (fmi2Status)st;
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    size_t i;
    CHECK("fmi2SetBoolean", SET_STATES);
    ARRAYS("fmi2SetBoolean", nvr, vr, value);
    for (i = 0; i < nvr; i++) {
        int st = sk_set(W(c)->s, "fmi2SetBoolean", vr[i], SK_T_BOOLEAN, value[i] ? 1.0 : 0.0);
        if (st != SK_OK) return (fmi2Status)st;
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)value;
    CHECK("fmi2SetString", SET_STATES);
    if (nvr == 0) return fmi2OK;
    sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2SetString: unknown value reference %u "
           "(this FMU has no String variables)", vr ? vr[0] : 0u);
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

/* ---- FMU state ------------------------------------------------------------------------ */

static fmi2Status null_argument(fmi2Component c, const char *fn)
{
    sk_log(W(c)->s, SK_ERROR, "logStatusError", "%s: NULL pointer argument", fn);
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    CHECK("fmi2GetFMUstate", SK_S_ANY & ~SK_S_ERROR);
    if (!state) return null_argument(c, "fmi2GetFMUstate");
    *state = sk_state_update(W(c)->s, *state);
    return *state ? fmi2OK : fmi2Error;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    CHECK("fmi2SetFMUstate", SK_S_ANY & ~SK_S_ERROR);
    if (!state) {
        sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2SetFMUstate: NULL state");
        return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
    }
    return (fmi2Status)sk_state_restore(W(c)->s, state);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    if (!c) return fmi2Error;
    if (state) { sk_state_free(*state); *state = NULL; }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    CHECK("fmi2SerializedFMUstateSize", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !size) return null_argument(c, "fmi2SerializedFMUstateSize");
    memcpy(size, state, sizeof *size);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[],
                                 size_t size)
{
    CHECK("fmi2SerializeFMUstate", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !serializedState) return null_argument(c, "fmi2SerializeFMUstate");
    return (fmi2Status)sk_state_serialize(W(c)->s, state, serializedState, size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *state)
{
    void *snap;
    CHECK("fmi2DeSerializeFMUstate", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !serializedState) return null_argument(c, "fmi2DeSerializeFMUstate");
    snap = sk_state_deserialize(W(c)->s, serializedState, size);
    if (!snap) return fmi2Error;
    if (*state) sk_state_free(*state);
    *state = snap;
    return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    /* partial derivatives from the CasADi Jacobians (sk_derivatives.h) */
    CHECK("fmi2GetDirectionalDerivative",
          SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    return (fmi2Status)sk_partial_derivatives(W(c)->s, &SK_JACOBIANS,
                                              "fmi2GetDirectionalDerivative", vUnknown_ref,
                                              nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown,
                                              0);
}

/* ---- Model Exchange ------------------------------------------------------------------- */

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    CHECK("fmi2EnterEventMode", SK_S_EVENT | SK_S_CONT);
    W(c)->s->state = SK_S_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info)
{
    CHECK("fmi2NewDiscreteStates", SK_S_EVENT);
    if (!info) return null_argument(c, "fmi2NewDiscreteStates");
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return (fmi2Status)sk_events_update(W(c)->s);   /* event counters: a sample */
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    CHECK("fmi2EnterContinuousTimeMode", SK_S_EVENT);
    W(c)->s->state = SK_S_CONT;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK("fmi2CompletedIntegratorStep", SK_S_CONT);
    if (enterEventMode) *enterEventMode = fmi2False;
    if (terminateSimulation) *terminateSimulation = fmi2False;
    return (fmi2Status)sk_events_update(W(c)->s);   /* event counters: a sample */
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    CHECK("fmi2SetTime", SK_S_INIT | SK_S_EVENT | SK_S_CONT);
    return (fmi2Status)sk_set_time(W(c)->s, time);
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    CHECK("fmi2SetContinuousStates", SK_S_EVENT | SK_S_CONT);
    ARRAYS("fmi2SetContinuousStates", nx, x, x);
    return (fmi2Status)sk_set_states(W(c)->s, x, nx);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    CHECK("fmi2GetDerivatives", SK_S_INIT | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    ARRAYS("fmi2GetDerivatives", nx, derivatives, derivatives);
    return (fmi2Status)sk_get_derivatives(W(c)->s, derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    (void)eventIndicators;
    CHECK("fmi2GetEventIndicators", SK_S_INIT | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    if (ni != 0) {
        sk_log(W(c)->s, SK_ERROR, "logStatusError",
               "fmi2GetEventIndicators: ni = %lu, the model has 0", (unsigned long)ni);
        return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
    }
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    CHECK("fmi2GetContinuousStates", SK_S_INIT | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    ARRAYS("fmi2GetContinuousStates", nx, x, x);
    return (fmi2Status)sk_get_states(W(c)->s, x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    size_t i;
    CHECK("fmi2GetNominalsOfContinuousStates", SK_S_ANY & ~SK_S_ERROR);
    ARRAYS("fmi2GetNominalsOfContinuousStates", nx, x_nominal, x_nominal);
    for (i = 0; i < nx; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}

/* ---- Co-Simulation -------------------------------------------------------------------- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    CHECK("fmi2SetRealInputDerivatives", SK_S_ANY);
    if (nvr == 0) return fmi2OK;
    sk_log(W(c)->s, SK_ERROR, "logStatusError",
           "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=false)");
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr; (void)order; (void)value;
    CHECK("fmi2GetRealOutputDerivatives", SK_S_ANY);
    if (nvr == 0) return fmi2OK;
    sk_log(W(c)->s, SK_ERROR, "logStatusError",
           "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=0)");
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK("fmi2DoStep", SK_S_STEP);
    if (!W(c)->s->is_cs) {
        sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2DoStep: instantiated as Model Exchange");
        return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
    }
    return (fmi2Status)sk_do_step(W(c)->s, currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    CHECK("fmi2CancelStep", SK_S_STEP);
    sk_log(W(c)->s, SK_ERROR, "logStatusError", "fmi2CancelStep: steps are never asynchronous");
    return (fmi2Status)sk_fail(W(c)->s, SK_ERROR);
}

/* the status kinds this FMU does not have (steps are never asynchronous): Discard, logged */
static fmi2Status no_status(fmi2Component c, const char *fn, fmi2StatusKind s)
{
    sk_log(W(c)->s, SK_DISCARD, "logStatusDiscard", "%s: status kind %d is not available "
           "(steps are never asynchronous)", fn, (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)value;
    CHECK("fmi2GetStatus", SK_S_ANY);
    return no_status(c, "fmi2GetStatus", s);
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    CHECK("fmi2GetRealStatus", SK_S_ANY);
    if (s == fmi2LastSuccessfulTime && value) { *value = W(c)->s->time; return fmi2OK; }
    return no_status(c, "fmi2GetRealStatus", s);
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)value;
    CHECK("fmi2GetIntegerStatus", SK_S_ANY);
    return no_status(c, "fmi2GetIntegerStatus", s);
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    CHECK("fmi2GetBooleanStatus", SK_S_ANY);
    if (s == fmi2Terminated && value) { *value = fmi2False; return fmi2OK; }
    return no_status(c, "fmi2GetBooleanStatus", s);
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)value;
    CHECK("fmi2GetStringStatus", SK_S_ANY);
    return no_status(c, "fmi2GetStringStatus", s);
}
