/* fmi3.c -- FMI 3.0 Co-Simulation and Model Exchange over the instance core (sk_instance.c).
 * Value reference 0 is the independent variable `time`.  Only Float64, Int32 and Boolean
 * variables exist; the getters/setters of the other types, clocks, configuration mode and
 * scheduled execution return fmi3Error with a message (every function is exported). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "sk_derivatives.h"
#include "sk_events.h"
#include "sk_instance.h"

typedef struct {
    sk_instance *s;
    fmi3LogMessageCallback logger;
    fmi3InstanceEnvironment env;
    int event_mode_used;
} fmi3_wrapper;

static void fmi3_log(void *env, int status, const char *category, const char *message)
{
    fmi3_wrapper *w = env;
    if (w && w->logger) w->logger(w->env, (fmi3Status)status, category, message);
}

#define W(c) ((fmi3_wrapper *)(c))
#define CHECK(fn, mask)                                                 \
    do {                                                                \
        if (!c) return fmi3Error;                                       \
        if (sk_allowed(W(c)->s, fn, (mask)) != SK_OK) return fmi3Error; \
    } while (0)
#define FAIL(fmt, ...) \
    (sk_log(W(c)->s, SK_ERROR, "logStatusError", fmt, __VA_ARGS__), \
     (fmi3Status)sk_fail(W(c)->s, SK_ERROR))
#define ARRAYS(fn, n, a, b) \
    do { if ((n) > 0 && (!(a) || !(b))) return FAIL("%s: NULL array argument", fn); } while (0)
#define NVALUES(fn, nvr, nv)                                                              \
    do {                                                                                  \
        if ((nvr) != (nv))                                                                \
            return FAIL("%s: nValues = %lu differs from nValueReferences = %lu (all "      \
                        "variables are scalars)", fn, (unsigned long)(nv), (unsigned long)(nvr)); \
    } while (0)

#define GET_STATES (SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED | SK_S_ERROR)
#define SET_STATES (SK_S_INSTANTIATED | SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT)

const char *fmi3GetVersion(void) { return fmi3Version; }

static fmi3Instance instantiate(fmi3String instanceName, fmi3String token, int is_cs,
                                fmi3Boolean loggingOn, fmi3InstanceEnvironment env,
                                fmi3LogMessageCallback logMessage, int event_mode_used)
{
    fmi3_wrapper *w;
    if (!token || strcmp(token, SK_MODEL.token) != 0) {
        if (logMessage)
            logMessage(env, fmi3Error, "logStatusError", "fmi3Instantiate: wrong "
                       "instantiationToken (the modelDescription.xml does not belong to this "
                       "binary)");
        return NULL;
    }
    w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->logger = logMessage;
    w->env = env;
    w->event_mode_used = event_mode_used;
    w->s = sk_new(&SK_MODEL, instanceName ? instanceName : "", is_cs, fmi3_log, w,
                  loggingOn ? 1 : 0);
    if (!w->s) {
        if (logMessage) logMessage(env, fmi3Error, "logStatusError", "fmi3Instantiate: out of memory");
        free(w);
        return NULL;
    }
    return w;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible,
                                          fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage)
{
    (void)resourcePath; (void)visible;
    return instantiate(instanceName, instantiationToken, 0, loggingOn, instanceEnvironment,
                       logMessage, 0);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible,
                                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate)
{
    (void)resourcePath; (void)visible; (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables;
    (void)intermediateUpdate;
    return instantiate(instanceName, instantiationToken, 1, loggingOn, instanceEnvironment,
                       logMessage, eventModeUsed ? 1 : 0);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName,
                                               fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible,
                                               fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage,
                                               fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instanceName; (void)instantiationToken; (void)resourcePath; (void)visible;
    (void)loggingOn; (void)clockUpdate; (void)lockPreemption; (void)unlockPreemption;
    if (logMessage)
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   "fmi3InstantiateScheduledExecution: not supported by this FMU");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance c)
{
    if (!c) return;
    sk_free(W(c)->s);
    free(c);
}

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    size_t i;
    CHECK("fmi3SetDebugLogging", SK_S_ANY);
    W(c)->s->logging_on = loggingOn ? 1 : 0;
    for (i = 0; i < nCategories; i++) {
        const char *k = categories ? categories[i] : NULL;
        if (!k || (strcmp(k, "logStatusError") && strcmp(k, "logStatusWarning")
                   && strcmp(k, "logStatusDiscard") && strcmp(k, "logAll")))
            sk_log(W(c)->s, SK_WARNING, "logStatusWarning",
                   "fmi3SetDebugLogging: unknown log category '%s' ignored", k ? k : "(null)");
    }
    return fmi3OK;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    CHECK("fmi3EnterInitializationMode", SK_S_INSTANTIATED);
    if (!isfinite(startTime))
        return FAIL("fmi3EnterInitializationMode: startTime %g is not finite", startTime);
    return (fmi3Status)sk_enter_init(W(c)->s, startTime);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c)
{
    int st;
    CHECK("fmi3ExitInitializationMode", SK_S_INIT);
    st = sk_exit_init(W(c)->s);
    if (st == SK_OK && W(c)->s->is_cs && W(c)->event_mode_used) W(c)->s->state = SK_S_EVENT;
    return (fmi3Status)st;
}

fmi3Status fmi3EnterEventMode(fmi3Instance c)
{
    CHECK("fmi3EnterEventMode", SK_S_EVENT | SK_S_CONT | SK_S_STEP);
    W(c)->s->state = SK_S_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance c)
{
    CHECK("fmi3Terminate", SK_S_STEP | SK_S_EVENT | SK_S_CONT);
    sk_log_statistics(W(c)->s);
    W(c)->s->state = SK_S_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance c)
{
    CHECK("fmi3Reset", SK_S_ANY);
    return (fmi3Status)sk_reset(W(c)->s);
}

/* ---- get / set ------------------------------------------------------------------------ */

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3GetFloat64", GET_STATES);
    ARRAYS("fmi3GetFloat64", nvr, vr, values);
    NVALUES("fmi3GetFloat64", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        int st;
        if (vr[i] == 0) { values[i] = W(c)->s->time; continue; }
        st = sk_get(W(c)->s, "fmi3GetFloat64", vr[i], SK_T_REAL, &values[i]);
        if (st != SK_OK) return (fmi3Status)st;
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3SetFloat64", SET_STATES);
    ARRAYS("fmi3SetFloat64", nvr, vr, values);
    NVALUES("fmi3SetFloat64", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        int st;
        if (vr[i] == 0)
            return FAIL("fmi3SetFloat64: variable 'time' (value reference 0) is the independent "
                        "variable and cannot be set%s", "");
        st = sk_set(W(c)->s, "fmi3SetFloat64", vr[i], SK_T_REAL, values[i]);
        if (st != SK_OK) return (fmi3Status)st;
    }
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int32 values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3GetInt32", GET_STATES);
    ARRAYS("fmi3GetInt32", nvr, vr, values);
    NVALUES("fmi3GetInt32", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        double d;
        int st = sk_get(W(c)->s, "fmi3GetInt32", vr[i], SK_T_INTEGER, &d);
        if (st != SK_OK) return (fmi3Status)st;
        values[i] = (fmi3Int32)d;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int32 values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3SetInt32", SET_STATES);
    ARRAYS("fmi3SetInt32", nvr, vr, values);
    NVALUES("fmi3SetInt32", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        int st = sk_set(W(c)->s, "fmi3SetInt32", vr[i], SK_T_INTEGER, (double)values[i]);
        if (st != SK_OK) return (fmi3Status)st;
    }
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Boolean values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3GetBoolean", GET_STATES);
    ARRAYS("fmi3GetBoolean", nvr, vr, values);
    NVALUES("fmi3GetBoolean", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        double d;
        int st = sk_get(W(c)->s, "fmi3GetBoolean", vr[i], SK_T_BOOLEAN, &d);
        if (st != SK_OK) return (fmi3Status)st;
        values[i] = d != 0.0 ? fmi3True : fmi3False;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues)
{
    size_t i;
    CHECK("fmi3SetBoolean", SET_STATES);
    ARRAYS("fmi3SetBoolean", nvr, vr, values);
    NVALUES("fmi3SetBoolean", nvr, nValues);
    for (i = 0; i < nvr; i++) {
        int st = sk_set(W(c)->s, "fmi3SetBoolean", vr[i], SK_T_BOOLEAN, values[i] ? 1.0 : 0.0);
        if (st != SK_OK) return (fmi3Status)st;
    }
    return fmi3OK;
}

/* types with no variables: any value reference is unknown */
#define NO_VARIABLES(fn, vr, nvr)                                                        \
    do {                                                                                 \
        if (!c) return fmi3Error;                                                        \
        if ((nvr) == 0) return fmi3OK;                                                   \
        return FAIL("%s: unknown value reference %u (this FMU has no variables of this " \
                    "type)", fn, (vr) ? (vr)[0] : 0u);                                    \
    } while (0)

#define GETTER(NAME, T)                                                                   \
    fmi3Status NAME(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, T values[], \
                    size_t nValues)                                                       \
    {                                                                                     \
        (void)values; (void)nValues;                                                      \
        NO_VARIABLES(#NAME, vr, nvr);                                                     \
    }
#define SETTER(NAME, T)                                                                   \
    fmi3Status NAME(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,            \
                    const T values[], size_t nValues)                                     \
    {                                                                                     \
        (void)values; (void)nValues;                                                      \
        NO_VARIABLES(#NAME, vr, nvr);                                                     \
    }

GETTER(fmi3GetFloat32, fmi3Float32)
GETTER(fmi3GetInt8, fmi3Int8)
GETTER(fmi3GetUInt8, fmi3UInt8)
GETTER(fmi3GetInt16, fmi3Int16)
GETTER(fmi3GetUInt16, fmi3UInt16)
GETTER(fmi3GetUInt32, fmi3UInt32)
GETTER(fmi3GetInt64, fmi3Int64)
GETTER(fmi3GetUInt64, fmi3UInt64)
GETTER(fmi3GetString, fmi3String)
SETTER(fmi3SetFloat32, fmi3Float32)
SETTER(fmi3SetInt8, fmi3Int8)
SETTER(fmi3SetUInt8, fmi3UInt8)
SETTER(fmi3SetInt16, fmi3Int16)
SETTER(fmi3SetUInt16, fmi3UInt16)
SETTER(fmi3SetUInt32, fmi3UInt32)
SETTER(fmi3SetInt64, fmi3Int64)
SETTER(fmi3SetUInt64, fmi3UInt64)
SETTER(fmi3SetString, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         size_t valueSizes[], fmi3Binary values[], size_t nValues)
{
    (void)valueSizes; (void)values; (void)nValues;
    NO_VARIABLES("fmi3GetBinary", vr, nvr);
}

fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         const size_t valueSizes[], const fmi3Binary values[], size_t nValues)
{
    (void)valueSizes; (void)values; (void)nValues;
    NO_VARIABLES("fmi3SetBinary", vr, nvr);
}

fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Clock values[])
{
    (void)values;
    NO_VARIABLES("fmi3GetClock", vr, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Clock values[])
{
    (void)values;
    NO_VARIABLES("fmi3SetClock", vr, nvr);
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{
    (void)valueReference; (void)nDependencies;
    CHECK("fmi3GetNumberOfVariableDependencies", SK_S_ANY);
    return FAIL("fmi3GetNumberOfVariableDependencies: not supported; see the ModelStructure "
                "of modelDescription.xml%s", "");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[],
                                       fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies)
{
    (void)dependent; (void)elementIndicesOfDependent; (void)independents;
    (void)elementIndicesOfIndependents; (void)dependencyKinds; (void)nDependencies;
    CHECK("fmi3GetVariableDependencies", SK_S_ANY);
    return FAIL("fmi3GetVariableDependencies: not supported; see the ModelStructure of "
                "modelDescription.xml%s", "");
}

/* ---- FMU state ------------------------------------------------------------------------ */

fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState *state)
{
    CHECK("fmi3GetFMUState", SK_S_ANY & ~SK_S_ERROR);
    if (!state) return FAIL("fmi3GetFMUState: NULL argument%s", "");
    *state = sk_state_update(W(c)->s, *state);
    return *state ? fmi3OK : fmi3Error;
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState state)
{
    CHECK("fmi3SetFMUState", SK_S_ANY & ~SK_S_ERROR);
    if (!state) return FAIL("fmi3SetFMUState: NULL state%s", "");
    return (fmi3Status)sk_state_restore(W(c)->s, state);
}

fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState *state)
{
    if (!c) return fmi3Error;
    if (state) { sk_state_free(*state); *state = NULL; }
    return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState state, size_t *size)
{
    CHECK("fmi3SerializedFMUStateSize", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !size) return FAIL("fmi3SerializedFMUStateSize: NULL argument%s", "");
    memcpy(size, state, sizeof *size);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState state, fmi3Byte serializedState[],
                                 size_t size)
{
    CHECK("fmi3SerializeFMUState", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !serializedState) return FAIL("fmi3SerializeFMUState: NULL argument%s", "");
    return (fmi3Status)sk_state_serialize(W(c)->s, state, (char *)serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *state)
{
    void *snap;
    CHECK("fmi3DeserializeFMUState", SK_S_ANY & ~SK_S_ERROR);
    if (!state || !serializedState) return FAIL("fmi3DeserializeFMUState: NULL argument%s", "");
    snap = sk_state_deserialize(W(c)->s, (const char *)serializedState, size);
    if (!snap) return fmi3Error;
    if (*state) sk_state_free(*state);
    *state = snap;
    return fmi3OK;
}

/* partial derivatives from the CasADi Jacobians (sk_derivatives.h) */
static fmi3Status partials(fmi3Instance c, const char *fn, const fmi3ValueReference unknowns[],
                           size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                           const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                           size_t nSensitivity, int adjoint)
{
    size_t want_seed = adjoint ? nUnknowns : nKnowns, want_sens = adjoint ? nKnowns : nUnknowns;
    if (nSeed != want_seed || nSensitivity != want_sens)
        return FAIL("%s: nSeed = %lu and nSensitivity = %lu, expected %lu and %lu (all "
                    "variables are scalars)", fn, (unsigned long)nSeed,
                    (unsigned long)nSensitivity, (unsigned long)want_seed,
                    (unsigned long)want_sens);
    return (fmi3Status)sk_partial_derivatives(W(c)->s, &SK_JACOBIANS, fn, unknowns, nUnknowns,
                                              knowns, nKnowns, seed, sensitivity, adjoint);
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[],
                                        size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
                                        fmi3Float64 sensitivity[], size_t nSensitivity)
{
    CHECK("fmi3GetDirectionalDerivative",
          SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    return partials(c, "fmi3GetDirectionalDerivative", unknowns, nUnknowns, knowns, nKnowns,
                    seed, nSeed, sensitivity, nSensitivity, 0);
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference unknowns[],
                                    size_t nUnknowns, const fmi3ValueReference knowns[],
                                    size_t nKnowns, const fmi3Float64 seed[], size_t nSeed,
                                    fmi3Float64 sensitivity[], size_t nSensitivity)
{
    CHECK("fmi3GetAdjointDerivative",
          SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    return partials(c, "fmi3GetAdjointDerivative", unknowns, nUnknowns, knowns, nKnowns, seed,
                    nSeed, sensitivity, nSensitivity, 1);
}

/* ---- configuration, clocks: none -------------------------------------------------------- */

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c)
{
    CHECK("fmi3EnterConfigurationMode", SK_S_ANY);
    return FAIL("fmi3EnterConfigurationMode: the FMU has no structural parameters%s", "");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance c)
{
    CHECK("fmi3ExitConfigurationMode", SK_S_ANY);
    return FAIL("fmi3ExitConfigurationMode: called out of order (no configuration mode)%s", "");
}

#define NO_CLOCKS(fn)                                                   \
    do {                                                                \
        if (!c) return fmi3Error;                                       \
        return FAIL("%s: the FMU has no clocks", fn);                   \
    } while (0)

fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{
    (void)vr; (void)nvr; (void)intervals; (void)qualifiers;
    NO_CLOCKS("fmi3GetIntervalDecimal");
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[])
{
    (void)vr; (void)nvr; (void)counters; (void)resolutions; (void)qualifiers;
    NO_CLOCKS("fmi3GetIntervalFraction");
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[])
{
    (void)vr; (void)nvr; (void)shifts;
    NO_CLOCKS("fmi3GetShiftDecimal");
}

fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{
    (void)vr; (void)nvr; (void)counters; (void)resolutions;
    NO_CLOCKS("fmi3GetShiftFraction");
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[])
{
    (void)vr; (void)nvr; (void)intervals;
    NO_CLOCKS("fmi3SetIntervalDecimal");
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr; (void)nvr; (void)counters; (void)resolutions;
    NO_CLOCKS("fmi3SetIntervalFraction");
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[])
{
    (void)vr; (void)nvr; (void)shifts;
    NO_CLOCKS("fmi3SetShiftDecimal");
}

fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr; (void)nvr; (void)counters; (void)resolutions;
    NO_CLOCKS("fmi3SetShiftFraction");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c)
{
    CHECK("fmi3EvaluateDiscreteStates", SK_S_EVENT | SK_S_STEP);
    return fmi3OK;   /* no discrete states */
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation,
                                    fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged,
                                    fmi3Boolean *nextEventTimeDefined, fmi3Float64 *nextEventTime)
{
    CHECK("fmi3UpdateDiscreteStates", SK_S_EVENT);
    if (discreteStatesNeedUpdate) *discreteStatesNeedUpdate = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    if (nominalsOfContinuousStatesChanged) *nominalsOfContinuousStatesChanged = fmi3False;
    if (valuesOfContinuousStatesChanged) *valuesOfContinuousStatesChanged = fmi3False;
    if (nextEventTimeDefined) *nextEventTimeDefined = fmi3False;
    if (nextEventTime) *nextEventTime = 0.0;
    return (fmi3Status)sk_events_update(W(c)->s);   /* event counters: a sample */
}

/* ---- Model Exchange ------------------------------------------------------------------- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c)
{
    CHECK("fmi3EnterContinuousTimeMode", SK_S_EVENT);
    if (W(c)->s->is_cs) return FAIL("fmi3EnterContinuousTimeMode: instantiated as "
                                    "Co-Simulation%s", "");
    W(c)->s->state = SK_S_CONT;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode,
                                       fmi3Boolean *terminateSimulation)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK("fmi3CompletedIntegratorStep", SK_S_CONT);
    if (enterEventMode) *enterEventMode = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    return (fmi3Status)sk_events_update(W(c)->s);   /* event counters: a sample */
}

fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 time)
{
    CHECK("fmi3SetTime", SK_S_EVENT | SK_S_CONT);
    return (fmi3Status)sk_set_time(W(c)->s, time);
}

fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[], size_t nx)
{
    CHECK("fmi3SetContinuousStates", SK_S_CONT);
    ARRAYS("fmi3SetContinuousStates", nx, x, x);
    return (fmi3Status)sk_set_states(W(c)->s, x, nx);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 derivatives[], size_t nx)
{
    CHECK("fmi3GetContinuousStateDerivatives", SK_S_INIT | SK_S_EVENT | SK_S_CONT
          | SK_S_TERMINATED);
    ARRAYS("fmi3GetContinuousStateDerivatives", nx, derivatives, derivatives);
    return (fmi3Status)sk_get_derivatives(W(c)->s, derivatives, nx);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 eventIndicators[], size_t ni)
{
    (void)eventIndicators;
    CHECK("fmi3GetEventIndicators", SK_S_INIT | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    if (ni != 0) return FAIL("fmi3GetEventIndicators: %lu requested, the model has 0",
                             (unsigned long)ni);
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t nx)
{
    CHECK("fmi3GetContinuousStates", SK_S_INIT | SK_S_EVENT | SK_S_CONT | SK_S_TERMINATED);
    ARRAYS("fmi3GetContinuousStates", nx, x, x);
    return (fmi3Status)sk_get_states(W(c)->s, x, nx);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 nominals[], size_t nx)
{
    size_t i;
    CHECK("fmi3GetNominalsOfContinuousStates", SK_S_ANY & ~SK_S_ERROR);
    ARRAYS("fmi3GetNominalsOfContinuousStates", nx, nominals, nominals);
    for (i = 0; i < nx; i++) nominals[i] = 1.0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t *nEventIndicators)
{
    CHECK("fmi3GetNumberOfEventIndicators", SK_S_ANY);
    if (nEventIndicators) *nEventIndicators = 0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t *nContinuousStates)
{
    CHECK("fmi3GetNumberOfContinuousStates", SK_S_ANY);
    if (nContinuousStates) *nContinuousStates = (size_t)W(c)->s->m->nx;
    return fmi3OK;
}

/* ---- Co-Simulation -------------------------------------------------------------------- */

fmi3Status fmi3EnterStepMode(fmi3Instance c)
{
    CHECK("fmi3EnterStepMode", SK_S_EVENT);
    if (!W(c)->s->is_cs) return FAIL("fmi3EnterStepMode: instantiated as Model Exchange%s", "");
    W(c)->s->state = SK_S_STEP;
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr; (void)orders; (void)values; (void)nValues;
    CHECK("fmi3GetOutputDerivatives", SK_S_ANY);
    if (nvr == 0) return fmi3OK;
    return FAIL("fmi3GetOutputDerivatives: not supported (maxOutputDerivativeOrder=0)%s", "");
}

fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    int st;
    (void)noSetFMUStatePriorToCurrentPoint;
    CHECK("fmi3DoStep", SK_S_STEP);
    if (!W(c)->s->is_cs) return FAIL("fmi3DoStep: instantiated as Model Exchange%s", "");
    st = sk_do_step(W(c)->s, currentCommunicationPoint, communicationStepSize);
    if (eventHandlingNeeded) *eventHandlingNeeded = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    if (earlyReturn) *earlyReturn = fmi3False;
    if (lastSuccessfulTime) *lastSuccessfulTime = W(c)->s->time;
    return (fmi3Status)st;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    (void)clockReference; (void)activationTime;
    NO_CLOCKS("fmi3ActivateModelPartition");
}
