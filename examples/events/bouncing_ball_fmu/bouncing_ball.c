/*
 * bouncing_ball.c -- a bouncing ball as an FMI 2.0 Model Exchange FMU with a state
 * event, for examples/events (written for divesim, after the model the
 * Reference-FMUs' BouncingBall describes: h' = v, v' = -g; at h = 0 falling,
 * v := -e v; below v_min the ball rests).
 *
 * Event indicator z = h while the ball flies (1 once it rests). At an event
 * (fmi2NewDiscreteStates) the impact resets v: valuesOfContinuousStatesChanged.
 */
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

#define GUID "{3a1f0c2e-5b7d-4e19-8c6a-b0a1d2c3e4f5}"
enum { R_H, R_DH, R_V, R_DV, R_G, R_E, R_VMIN, R_H0, N_R };  /* value references */

typedef struct {
    double r[N_R], time;
    int resting, impacts;
} Ball;

static void compute(Ball *m) {
    m->r[R_DH] = m->resting ? 0.0 : m->r[R_V];
    m->r[R_DV] = m->resting ? 0.0 : -m->r[R_G];
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean l, size_t n, const fmi2String cat[]) {
    (void)c; (void)l; (void)n; (void)cat; return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)name; (void)res; (void)cb; (void)vis; (void)log;
    if (!guid || strcmp(guid, GUID) != 0 || type != fmi2ModelExchange) return NULL;
    Ball *m = calloc(1, sizeof(Ball));
    if (!m) return NULL;
    m->r[R_H0] = 1.0; m->r[R_G] = 9.81; m->r[R_E] = 0.7; m->r[R_VMIN] = 0.1;
    m->r[R_H] = m->r[R_H0];
    compute(m);
    return m;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real t0,
                               fmi2Boolean d, fmi2Real e) {
    (void)a; (void)b; (void)d; (void)e; ((Ball *)c)->time = t0; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Ball *m = c;
    m->r[R_H] = m->r[R_H0];
    m->r[R_V] = 0.0;
    m->resting = 0;
    compute(m);
    return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) {
    Ball *m = c;
    m->r[R_H0] = 1.0; m->r[R_G] = 9.81; m->r[R_E] = 0.7; m->r[R_VMIN] = 0.1;
    m->r[R_H] = 1.0; m->r[R_V] = 0.0; m->resting = 0; m->impacts = 0; m->time = 0.0;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Ball *m = c; compute(m);
    for (size_t k = 0; k < n; k++) { if (vr[k] >= N_R) return fmi2Error; v[k] = m->r[vr[k]]; }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Ball *m = c;
    for (size_t k = 0; k < n; k++) { if (vr[k] >= N_R) return fmi2Error; m->r[vr[k]] = v[k]; }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}

/* Model Exchange */
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e) {
    Ball *m = c;
    int changed = 0;
    if (!m->resting && m->r[R_H] <= 0.0 && m->r[R_V] < 0.0) {  /* an impact */
        m->r[R_H] = 0.0;
        m->r[R_V] = -m->r[R_E] * m->r[R_V];
        if (m->r[R_V] < m->r[R_VMIN]) { m->r[R_V] = 0.0; m->resting = 1; }
        m->impacts++;
        changed = 1;
    }
    compute(m);
    e->newDiscreteStatesNeeded = fmi2False; e->terminateSimulation = fmi2False;
    e->nominalsOfContinuousStatesChanged = fmi2False;
    e->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    e->nextEventTimeDefined = fmi2False; e->nextEventTime = 0.0;
    return fmi2OK;
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean a, fmi2Boolean *ev, fmi2Boolean *stop) {
    (void)c; (void)a; *ev = fmi2False; *stop = fmi2False; return fmi2OK;
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Ball *)c)->time = t; return fmi2OK; }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
    Ball *m = c;
    if (n != 2) return fmi2Error;
    m->r[R_H] = x[0]; m->r[R_V] = x[1];
    return fmi2OK;
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    Ball *m = c;
    if (n != 2) return fmi2Error;
    x[0] = m->r[R_H]; x[1] = m->r[R_V];
    return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
    Ball *m = c;
    if (n != 2) return fmi2Error;
    compute(m); dx[0] = m->r[R_DH]; dx[1] = m->r[R_DV];
    return fmi2OK;
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
    Ball *m = c;
    if (n != 1) return fmi2Error;
    z[0] = m->resting ? 1.0 : m->r[R_H];
    return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    (void)c; if (n != 2) return fmi2Error; x[0] = 1.0; x[1] = 1.0; return fmi2OK;
}

/* not provided */
#define NO(decl) decl { return fmi2Error; }
NO(fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean a))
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
