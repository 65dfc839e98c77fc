/*
 * types.c -- a tiny FMI 2.0 FMU (Co-Simulation and Model Exchange) with
 * Real, Integer, Boolean and String variables, for tests/test_fmu_import.py.
 *
 * One state x with der(x) = k*u + m*n + (b ? 1 : 0). Outputs: y = x,
 * ni = m*n, bo = b xor flip, taglen = strlen(tag), ticks = the number of
 * time events passed (one every `period` s), steps = the number of
 * fmi2CompletedIntegratorStep (ME) or fmi2DoStep (CS) calls, and the
 * String output tag_out = tag. The input s (String) is only stored.
 * Model Exchange: a step event every `every` completed steps (counted in
 * stepev), terminateSimulation once time >= stop_at, and with `jump` a
 * state reset x += 1 at each time event (valuesOfContinuousStatesChanged).
 * Co-Simulation integrates x exactly (der(x) is constant over a doStep).
 */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "fmi2Functions.h"

#define GUID "{8c5e1f35-0c1e-4b5b-9a53-0d6a2b7c1e01}"
enum { R_X, R_DX, R_U, R_K, R_PERIOD, R_STOP, N_R };  /* Real value references */
enum { I_N, I_M, I_NI, I_TAGLEN, I_TICKS, I_STEPS, I_EVERY, I_STEPEV, N_I }; /* Integer */
enum { B_B, B_FLIP, B_BO, B_JUMP, N_B };               /* Boolean */
enum { S_S, S_TAG, S_TAG_OUT, N_S };                   /* String */

typedef struct {
    double r[N_R], time;
    int i[N_I], b[N_B];
    char s[N_S][64];
    int me, step_event;
    const fmi2CallbackFunctions *cb;
} Inst;

static void compute(Inst *m) {
    m->r[R_DX] = m->r[R_K] * m->r[R_U] + m->i[I_M] * m->i[I_N] + (m->b[B_B] ? 1 : 0);
    m->i[I_NI] = m->i[I_M] * m->i[I_N];
    m->b[B_BO] = (m->b[B_B] != 0) != (m->b[B_FLIP] != 0);
    m->i[I_TAGLEN] = (int)strlen(m->s[S_TAG]);
    strcpy(m->s[S_TAG_OUT], m->s[S_TAG]);
}

static void fail(Inst *m, const char *msg) {
    if (m->cb && m->cb->logger) m->cb->logger(m->cb->componentEnvironment, "types", fmi2Error, "error", "%s", msg);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean l, size_t n, const fmi2String cat[]) {
    (void)c; (void)l; (void)n; (void)cat; return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)name; (void)res; (void)vis; (void)log;
    if (!guid || strcmp(guid, GUID) != 0) return NULL;
    Inst *m = calloc(1, sizeof(Inst));
    if (!m) return NULL;
    m->cb = cb;
    m->me = type == fmi2ModelExchange;
    m->r[R_X] = 0.5; m->r[R_K] = 2.0; m->r[R_PERIOD] = 0.25; m->r[R_STOP] = 1e30;
    m->i[I_M] = 3;
    strcpy(m->s[S_TAG], "abc");
    compute(m);
    return m;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0,
                               fmi2Boolean d, fmi2Real e) {
    (void)a; (void)b; (void)d; (void)e; ((Inst *)c)->time = t0; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Inst *m = c;
    if (m->r[R_PERIOD] <= 0) { fail(m, "period must be > 0"); return fmi2Error; }
    compute(m); return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { (void)c; return fmi2Error; }

#define GETSET(T, A, N)                                                              \
fmi2Status fmi2Get##T(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2##T v[]) { \
    Inst *m = c; compute(m);                                                        \
    for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return fmi2Error; v[k] = m->A[vr[k]]; } \
    return fmi2OK; }                                                                \
fmi2Status fmi2Set##T(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2##T v[]) { \
    Inst *m = c;                                                                    \
    for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return fmi2Error; m->A[vr[k]] = v[k]; } \
    return fmi2OK; }
GETSET(Real, r, N_R)
GETSET(Integer, i, N_I)
GETSET(Boolean, b, N_B)

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Inst *m = c; compute(m);
    for (size_t k = 0; k < n; k++) { if (vr[k] >= N_S) return fmi2Error; v[k] = m->s[vr[k]]; }
    return fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    Inst *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_S || strlen(v[k]) >= 64) return fmi2Error;
        strcpy(m->s[vr[k]], v[k]);
    }
    return fmi2OK;
}

/* Model Exchange */
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e) {
    Inst *m = c;
    double next = (m->i[I_TICKS] + 1) * m->r[R_PERIOD];
    int jumped = 0;
    if (m->time >= next - 1e-9) {
        m->i[I_TICKS]++;
        next += m->r[R_PERIOD];
        if (m->b[B_JUMP]) { m->r[R_X] += 1.0; jumped = 1; }  /* a state reset */
    }
    if (m->step_event) { m->i[I_STEPEV]++; m->step_event = 0; }
    e->newDiscreteStatesNeeded = fmi2False; e->terminateSimulation = fmi2False;
    e->nominalsOfContinuousStatesChanged = fmi2False;
    e->valuesOfContinuousStatesChanged = jumped ? fmi2True : fmi2False;
    e->nextEventTimeDefined = fmi2True; e->nextEventTime = next;
    return fmi2OK;
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean a, fmi2Boolean *ev, fmi2Boolean *stop) {
    Inst *m = c; (void)a;
    m->i[I_STEPS]++;
    /* a step event every `every` steps; terminate once time >= stop_at */
    m->step_event = m->i[I_EVERY] > 0 && m->i[I_STEPS] % m->i[I_EVERY] == 0;
    *ev = m->step_event ? fmi2True : fmi2False;
    *stop = m->time >= m->r[R_STOP] ? fmi2True : fmi2False;
    return fmi2OK;
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Inst *)c)->time = t; return fmi2OK; }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
    if (n != 1) return fmi2Error;
    ((Inst *)c)->r[R_X] = x[0];
    return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
    Inst *m = c; if (n != 1) return fmi2Error; compute(m); dx[0] = m->r[R_DX]; return fmi2OK;
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
    (void)c; (void)z; return n == 0 ? fmi2OK : fmi2Error;
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    if (n != 1) return fmi2Error;
    x[0] = ((Inst *)c)->r[R_X];
    return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    (void)c; if (n != 1) return fmi2Error; x[0] = 1.0; return fmi2OK;
}

/* Co-Simulation */
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean a) {
    Inst *m = c; (void)a;
    compute(m);
    m->r[R_X] += h * m->r[R_DX];
    m->time = t + h;
    m->i[I_TICKS] = (int)floor(m->time / m->r[R_PERIOD] + 1e-9);
    m->i[I_STEPS]++;
    compute(m);
    return fmi2OK;
}

/* not provided */
#define NO(decl) decl { return fmi2Error; }
NO(fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s))
NO(fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s))
NO(fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s))
NO(fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n))
NO(fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n))
NO(fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s))
NO(fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference a[], size_t na,
   const fmi2ValueReference b[], size_t nb, const fmi2Real s[], fmi2Real d[]))
NO(fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference v[], size_t n,
   const fmi2Integer o[], const fmi2Real x[]))
NO(fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference v[], size_t n,
   const fmi2Integer o[], fmi2Real x[]))
NO(fmi2Status fmi2CancelStep(fmi2Component c))
NO(fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v))
NO(fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v))
NO(fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v))
NO(fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v))
NO(fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v))
