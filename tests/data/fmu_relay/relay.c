/*
 * relay.c -- a tiny Model Exchange FMU (FMI 2.0 and 3.0 in one binary: the
 * modelDescription picks the API) that asks for step events, for
 * tests/test_fmu_step_events.py.
 *
 * One state x with der(x) = s u, s = +1 or -1 (output s). At
 * completedIntegratorStep it asks for an event once x >= hi while rising or
 * x <= lo while falling; at that event s flips (a relay: x is a triangle wave
 * between lo and hi) and `switches` counts it. Parameters: with reset = 1 an
 * event at hi sets x = lo instead (valuesOfContinuousStatesChanged); with
 * tick > 0 the first step event starts time events every tick s, with
 * tick < 0 they run every -tick s from the start (counted in `ticks`); with
 * stop_after = n > 0 the n-th step event asks to terminate.
 * Only the functions a host calls here are real; the others fail.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define GUID "{3d0b7c52-9a41-4c6e-b8f2-71e5a0c4d9b6}"
enum { OK = 0, ERR = 3 };
enum { V_X, V_DX, V_U, V_S, V_HI, V_LO, V_RESET, V_TICK, V_STOP, V_TICKS, V_SWITCHES, V_TIME,
       NV };

typedef struct {
    double v[NV];
    double next;  /* the next time event, < 0: none */
    int pending;  /* a step event was asked for */
} M;

static M *make(const char *guid) {
    if (!guid || strcmp(guid, GUID) != 0) return NULL;
    M *m = calloc(1, sizeof(M));
    if (!m) return NULL;
    m->v[V_U] = 1.0; m->v[V_S] = 1.0; m->v[V_HI] = 1.0;
    m->next = -1.0;
    return m;
}

static int get(M *m, const unsigned vr[], size_t n, double v[]) {
    m->v[V_DX] = m->v[V_S] * m->v[V_U];
    for (size_t k = 0; k < n; k++) { if (vr[k] >= NV) return ERR; v[k] = m->v[vr[k]]; }
    return OK;
}

static int set(M *m, const unsigned vr[], size_t n, const double v[]) {
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= NV || vr[k] == V_DX || vr[k] == V_S || vr[k] >= V_TICKS) return ERR;
        m->v[vr[k]] = v[k];
    }
    return OK;
}

static void completed(M *m, int *event) {
    const double x = m->v[V_X];
    m->pending = m->v[V_S] > 0 ? x >= m->v[V_HI] : x <= m->v[V_LO];
    *event = m->pending;
}

/* one round of the event iteration: *changed (the state), *stop, *next (< 0: none) */
static void update(M *m, int *changed, int *stop, double *next) {
    const double tick = m->v[V_TICK], period = tick < 0 ? -tick : tick;
    *changed = 0; *stop = 0;
    if (tick < 0 && m->next < 0) m->next = m->v[V_TIME] + period;
    if (m->pending) {
        m->pending = 0;
        if (m->v[V_S] > 0 && m->v[V_RESET] != 0) { m->v[V_X] = m->v[V_LO]; *changed = 1; }
        else m->v[V_S] = -m->v[V_S];
        m->v[V_SWITCHES] += 1;
        if (tick > 0 && m->next < 0) m->next = m->v[V_TIME] + period;
        if (m->v[V_STOP] > 0 && m->v[V_SWITCHES] >= m->v[V_STOP]) *stop = 1;
    }
    if (m->next >= 0 && m->v[V_TIME] >= m->next - 1e-9) {
        m->v[V_TICKS] += 1;
        m->next += period;
    }
    *next = m->next;
}

static int set_states(M *m, const double x[], size_t n) {
    if (n != 1) return ERR;
    m->v[V_X] = x[0];
    return OK;
}

static int get_states(M *m, double x[], size_t n) {
    if (n != 1) return ERR;
    x[0] = m->v[V_X];
    return OK;
}

static int derivatives(M *m, double dx[], size_t n) {
    if (n != 1) return ERR;
    dx[0] = m->v[V_S] * m->v[V_U];
    return OK;
}

/* ------------------------------------------------------------------ FMI 2.0 */
typedef struct {
    int needed, stop, nominals_changed, values_changed, next_defined;
    double next;
} EventInfo2;

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
int fmi2SetDebugLogging(void *c, int on, size_t n, const char *const cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return OK;
}
void *fmi2Instantiate(const char *name, int type, const char *guid, const char *res,
                      const void *cb, int vis, int log) {
    (void)name; (void)res; (void)cb; (void)vis; (void)log;
    return type == 0 ? make(guid) : NULL;  /* fmi2ModelExchange only */
}
void fmi2FreeInstance(void *c) { free(c); }
int fmi2SetupExperiment(void *c, int a, double tol, double t0, int d, double stop) {
    (void)a; (void)tol; (void)d; (void)stop; ((M *)c)->v[V_TIME] = t0; return OK;
}
int fmi2EnterInitializationMode(void *c) { (void)c; return OK; }
int fmi2ExitInitializationMode(void *c) { (void)c; return OK; }
int fmi2Terminate(void *c) { (void)c; return OK; }
int fmi2Reset(void *c) { (void)c; return ERR; }
int fmi2GetReal(void *c, const unsigned vr[], size_t n, double v[]) { return get(c, vr, n, v); }
int fmi2SetReal(void *c, const unsigned vr[], size_t n, const double v[]) {
    return set(c, vr, n, v);
}
int fmi2EnterEventMode(void *c) { (void)c; return OK; }
int fmi2NewDiscreteStates(void *c, EventInfo2 *e) {
    int changed, stop;
    double next;
    update(c, &changed, &stop, &next);
    e->needed = 0; e->stop = stop; e->nominals_changed = 0; e->values_changed = changed;
    e->next_defined = next >= 0; e->next = next >= 0 ? next : 0.0;
    return OK;
}
int fmi2EnterContinuousTimeMode(void *c) { (void)c; return OK; }
int fmi2CompletedIntegratorStep(void *c, int nsp, int *event, int *stop) {
    (void)nsp; completed(c, event); *stop = 0; return OK;
}
int fmi2SetTime(void *c, double t) { ((M *)c)->v[V_TIME] = t; return OK; }
int fmi2SetContinuousStates(void *c, const double x[], size_t n) { return set_states(c, x, n); }
int fmi2GetDerivatives(void *c, double dx[], size_t n) { return derivatives(c, dx, n); }
int fmi2GetEventIndicators(void *c, double z[], size_t n) { (void)c; (void)z; return n ? ERR : OK; }
int fmi2GetContinuousStates(void *c, double x[], size_t n) { return get_states(c, x, n); }
int fmi2GetNominalsOfContinuousStates(void *c, double x[], size_t n) {
    (void)c; if (n != 1) return ERR; x[0] = 1.0; return OK;
}

/* ------------------------------------------------------------------ FMI 3.0 */
const char *fmi3GetVersion(void) { return "3.0"; }
int fmi3SetDebugLogging(void *c, bool on, size_t n, const char *const cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return OK;
}
void *fmi3InstantiateModelExchange(const char *name, const char *token, const char *res,
                                   bool vis, bool log, void *env, void *logger) {
    (void)name; (void)res; (void)vis; (void)log; (void)env; (void)logger;
    return make(token);
}
void fmi3FreeInstance(void *c) { free(c); }
int fmi3EnterInitializationMode(void *c, bool td, double tol, double t0, bool sd, double stop) {
    (void)td; (void)tol; (void)sd; (void)stop; ((M *)c)->v[V_TIME] = t0; return OK;
}
int fmi3ExitInitializationMode(void *c) { (void)c; return OK; }
int fmi3EnterEventMode(void *c) { (void)c; return OK; }
int fmi3EnterContinuousTimeMode(void *c) { (void)c; return OK; }
int fmi3Terminate(void *c) { (void)c; return OK; }
int fmi3Reset(void *c) { (void)c; return ERR; }
int fmi3GetFloat64(void *c, const unsigned vr[], size_t n, double v[], size_t nv) {
    (void)nv; return get(c, vr, n, v);
}
int fmi3SetFloat64(void *c, const unsigned vr[], size_t n, const double v[], size_t nv) {
    (void)nv; return set(c, vr, n, v);
}
int fmi3UpdateDiscreteStates(void *c, bool *more, bool *stop, bool *nom, bool *val, bool *def,
                             double *next) {
    int changed, st;
    double t;
    update(c, &changed, &st, &t);
    *more = false; *stop = st; *nom = false; *val = changed;
    *def = t >= 0; *next = t >= 0 ? t : 0.0;
    return OK;
}
int fmi3CompletedIntegratorStep(void *c, bool nsp, bool *event, bool *stop) {
    int e;
    (void)nsp; completed(c, &e); *event = e; *stop = false; return OK;
}
int fmi3SetTime(void *c, double t) { ((M *)c)->v[V_TIME] = t; return OK; }
int fmi3SetContinuousStates(void *c, const double x[], size_t n) { return set_states(c, x, n); }
int fmi3GetContinuousStateDerivatives(void *c, double dx[], size_t n) {
    return derivatives(c, dx, n);
}
int fmi3GetContinuousStates(void *c, double x[], size_t n) { return get_states(c, x, n); }
int fmi3GetNominalsOfContinuousStates(void *c, double x[], size_t n) {
    (void)c; if (n != 1) return ERR; x[0] = 1.0; return OK;
}
int fmi3GetEventIndicators(void *c, double z[], size_t n) { (void)c; (void)z; return n ? ERR : OK; }
int fmi3GetNumberOfContinuousStates(void *c, size_t *n) { (void)c; *n = 1; return OK; }
int fmi3GetNumberOfEventIndicators(void *c, size_t *n) { (void)c; *n = 0; return OK; }

/* not provided (the symbols exist for hosts that resolve every function) */
#define NO(name) int name(void) { return ERR; }
NO(fmi2GetInteger) NO(fmi2SetInteger) NO(fmi2GetBoolean) NO(fmi2SetBoolean) NO(fmi2GetString)
NO(fmi2SetString) NO(fmi2GetFMUstate) NO(fmi2SetFMUstate) NO(fmi2FreeFMUstate)
NO(fmi2SerializedFMUstateSize) NO(fmi2SerializeFMUstate) NO(fmi2DeSerializeFMUstate)
NO(fmi2GetDirectionalDerivative)
NO(fmi3InstantiateCoSimulation) NO(fmi3InstantiateScheduledExecution) NO(fmi3EnterStepMode)
NO(fmi3DoStep) NO(fmi3GetFloat32) NO(fmi3SetFloat32) NO(fmi3GetInt8) NO(fmi3SetInt8)
NO(fmi3GetUInt8) NO(fmi3SetUInt8) NO(fmi3GetInt16) NO(fmi3SetInt16) NO(fmi3GetUInt16)
NO(fmi3SetUInt16) NO(fmi3GetInt32) NO(fmi3SetInt32) NO(fmi3GetUInt32) NO(fmi3SetUInt32)
NO(fmi3GetInt64) NO(fmi3SetInt64) NO(fmi3GetUInt64) NO(fmi3SetUInt64) NO(fmi3GetBoolean)
NO(fmi3SetBoolean) NO(fmi3GetString) NO(fmi3SetString) NO(fmi3GetBinary) NO(fmi3SetBinary)
NO(fmi3GetClock) NO(fmi3SetClock)
NO(fmi3GetNumberOfVariableDependencies) NO(fmi3GetVariableDependencies)
NO(fmi3GetFMUState) NO(fmi3SetFMUState) NO(fmi3FreeFMUState) NO(fmi3SerializedFMUStateSize)
NO(fmi3SerializeFMUState) NO(fmi3DeserializeFMUState) NO(fmi3GetDirectionalDerivative)
NO(fmi3GetAdjointDerivative) NO(fmi3EnterConfigurationMode) NO(fmi3ExitConfigurationMode)
NO(fmi3GetIntervalDecimal) NO(fmi3GetIntervalFraction) NO(fmi3GetShiftDecimal)
NO(fmi3GetShiftFraction) NO(fmi3SetIntervalDecimal) NO(fmi3SetIntervalFraction)
NO(fmi3SetShiftDecimal) NO(fmi3SetShiftFraction) NO(fmi3EvaluateDiscreteStates)
NO(fmi3GetOutputDerivatives) NO(fmi3ActivateModelPartition)
