/*
 * types3.c -- a tiny FMI 3.0 FMU (Co-Simulation and Model Exchange) with a
 * variable of every FMI 3.0 scalar type, for tests/test_fmu_import.py.
 *
 * Inputs x32 (Float32), i8 ... u64 (Int8 ... UInt64), flag (Boolean), text
 * (String) and blob (Binary). Parameters gain (Int16), name (String), key
 * (Binary). One state s with der(s) = sum. Outputs: s, y32 = 2 x32 (Float32),
 * sum = gain (i8 + u8 + i16 + u16 + i32 + u32 + i64 + u64) + flag (Float64),
 * o_i8 = -i8 (Int8), o_u64 = u64 + 1 (UInt64), o_flag = !flag (Boolean),
 * plen = strlen(name) + size of key (UInt32).
 * Only the functions a host calls here are real; the others return fmi3Error.
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3PlatformTypes.h"

#define TOKEN "{6f1d2a7e-3b9c-4e0f-8d21-5a7c9e0b4f13}"
enum { OK = 0, ERR = 3 };
enum { V_TIME, V_X32, V_I8, V_U8, V_I16, V_U16, V_I32, V_U32, V_I64, V_U64, V_FLAG,
       V_TEXT, V_BLOB, V_GAIN, V_NAME, V_KEY,
       V_S = 20, V_DS, V_Y32, V_SUM, V_OI8, V_OU64, V_OFLAG, V_PLEN, NV };

typedef struct {
    double time, s, ds, sum;
    float x32, y32;
    int8_t i8, oi8; uint8_t u8; int16_t i16, gain; uint16_t u16;
    int32_t i32; uint32_t u32, plen; int64_t i64; uint64_t u64, ou64;
    bool flag, oflag;
    char text[64], name[64];
    uint8_t blob[16], key[16];
    size_t nblob, nkey;
} M;

static void compute(M *m) {
    m->y32 = 2.0f * m->x32;
    m->sum = (double)m->gain * ((double)m->i8 + m->u8 + m->i16 + m->u16 + m->i32 + m->u32
                                + (double)m->i64 + (double)m->u64) + (m->flag ? 1.0 : 0.0);
    m->ds = m->sum;
    m->oi8 = (int8_t)(-m->i8);
    m->ou64 = m->u64 + 1u;
    m->oflag = !m->flag;
    m->plen = (uint32_t)(strlen(m->name) + m->nkey);
}

static M *make(const char *token) {
    if (!token || strcmp(token, TOKEN) != 0) return NULL;
    M *m = calloc(1, sizeof(M));
    if (!m) return NULL;
    m->gain = 1;
    strcpy(m->name, "x");
    m->key[0] = 0x0a; m->key[1] = 0x0b; m->nkey = 2;
    compute(m);
    return m;
}

const char *fmi3GetVersion(void) { return "3.0"; }
int fmi3SetDebugLogging(void *c, bool on, size_t n, const char *const cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return OK;
}
void *fmi3InstantiateModelExchange(const char *name, const char *token, const char *res,
                                   bool vis, bool log, void *env, void *logger) {
    (void)name; (void)res; (void)vis; (void)log; (void)env; (void)logger;
    return make(token);
}
void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *res,
                                  bool vis, bool log, bool evm, bool early,
                                  const unsigned *req, size_t nreq, void *env, void *logger,
                                  void *update) {
    (void)name; (void)res; (void)vis; (void)log; (void)evm; (void)early; (void)req;
    (void)nreq; (void)env; (void)logger; (void)update;
    return make(token);
}
void fmi3FreeInstance(void *c) { free(c); }
int fmi3EnterInitializationMode(void *c, bool td, double tol, double t0, bool sd, double stop) {
    (void)td; (void)tol; (void)sd; (void)stop; ((M *)c)->time = t0; return OK;
}
int fmi3ExitInitializationMode(void *c) { compute(c); return OK; }
int fmi3EnterEventMode(void *c) { (void)c; return OK; }
int fmi3EnterStepMode(void *c) { (void)c; return OK; }
int fmi3EnterContinuousTimeMode(void *c) { (void)c; return OK; }
int fmi3Terminate(void *c) { (void)c; return OK; }
int fmi3Reset(void *c) { (void)c; return ERR; }

/* get/set of one numeric type: the variables of that type by value reference */
#define NUMERIC(T, CT, CASES)                                                        \
int fmi3Get##T(void *c, const unsigned vr[], size_t n, CT v[], size_t nv) {          \
    M *m = c; (void)nv; compute(m);                                                 \
    for (size_t k = 0; k < n; k++) switch (vr[k]) { CASES(v[k] =, ) default: return ERR; } \
    return OK; }                                                                    \
int fmi3Set##T(void *c, const unsigned vr[], size_t n, const CT v[], size_t nv) {    \
    M *m = c; (void)nv;                                                             \
    for (size_t k = 0; k < n; k++) switch (vr[k]) { CASES(, = v[k]) default: return ERR; } \
    return OK; }
#define C1(A, B, VR, F) case VR: A m->F B; break;
#define F64(A, B) C1(A, B, V_TIME, time) C1(A, B, V_S, s) C1(A, B, V_DS, ds) C1(A, B, V_SUM, sum)
#define F32(A, B) C1(A, B, V_X32, x32) C1(A, B, V_Y32, y32)
#define I8(A, B) C1(A, B, V_I8, i8) C1(A, B, V_OI8, oi8)
#define U8(A, B) C1(A, B, V_U8, u8)
#define I16(A, B) C1(A, B, V_I16, i16) C1(A, B, V_GAIN, gain)
#define U16(A, B) C1(A, B, V_U16, u16)
#define I32(A, B) C1(A, B, V_I32, i32)
#define U32(A, B) C1(A, B, V_U32, u32) C1(A, B, V_PLEN, plen)
#define I64(A, B) C1(A, B, V_I64, i64)
#define U64(A, B) C1(A, B, V_U64, u64) C1(A, B, V_OU64, ou64)
#define BOOL(A, B) C1(A, B, V_FLAG, flag) C1(A, B, V_OFLAG, oflag)
NUMERIC(Float64, double, F64)
NUMERIC(Float32, float, F32)
NUMERIC(Int8, int8_t, I8)
NUMERIC(UInt8, uint8_t, U8)
NUMERIC(Int16, int16_t, I16)
NUMERIC(UInt16, uint16_t, U16)
NUMERIC(Int32, int32_t, I32)
NUMERIC(UInt32, uint32_t, U32)
NUMERIC(Int64, int64_t, I64)
NUMERIC(UInt64, uint64_t, U64)
NUMERIC(Boolean, bool, BOOL)

int fmi3GetString(void *c, const unsigned vr[], size_t n, const char *v[], size_t nv) {
    M *m = c; (void)nv;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == V_TEXT) v[k] = m->text; else if (vr[k] == V_NAME) v[k] = m->name; else return ERR;
    }
    return OK;
}
int fmi3SetString(void *c, const unsigned vr[], size_t n, const char *const v[], size_t nv) {
    M *m = c; (void)nv;
    for (size_t k = 0; k < n; k++) {
        char *dst = vr[k] == V_TEXT ? m->text : vr[k] == V_NAME ? m->name : NULL;
        if (!dst || strlen(v[k]) >= 64) return ERR;
        strcpy(dst, v[k]);
    }
    return OK;
}
int fmi3GetBinary(void *c, const unsigned vr[], size_t n, size_t sizes[], const uint8_t *v[],
                  size_t nv) {
    M *m = c; (void)nv;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == V_BLOB) { v[k] = m->blob; sizes[k] = m->nblob; }
        else if (vr[k] == V_KEY) { v[k] = m->key; sizes[k] = m->nkey; }
        else return ERR;
    }
    return OK;
}
int fmi3SetBinary(void *c, const unsigned vr[], size_t n, const size_t sizes[],
                  const uint8_t *const v[], size_t nv) {
    M *m = c; (void)nv;
    for (size_t k = 0; k < n; k++) {
        uint8_t *dst = vr[k] == V_BLOB ? m->blob : vr[k] == V_KEY ? m->key : NULL;
        if (!dst || sizes[k] > 16) return ERR;
        memcpy(dst, v[k], sizes[k]);
        if (vr[k] == V_BLOB) m->nblob = sizes[k]; else m->nkey = sizes[k];
    }
    return OK;
}

/* Model Exchange */
int fmi3UpdateDiscreteStates(void *c, bool *more, bool *stop, bool *nom, bool *val, bool *def,
                             double *next) {
    (void)c; *more = *stop = *nom = *val = *def = false; *next = 0.0; return OK;
}
int fmi3CompletedIntegratorStep(void *c, bool nsp, bool *event, bool *stop) {
    (void)c; (void)nsp; *event = *stop = false; return OK;
}
int fmi3SetTime(void *c, double t) { ((M *)c)->time = t; return OK; }
int fmi3SetContinuousStates(void *c, const double x[], size_t n) {
    if (n != 1) return ERR;
    ((M *)c)->s = x[0];
    return OK;
}
int fmi3GetContinuousStateDerivatives(void *c, double dx[], size_t n) {
    if (n != 1) return ERR;
    compute(c);
    dx[0] = ((M *)c)->ds;
    return OK;
}
int fmi3GetContinuousStates(void *c, double x[], size_t n) {
    if (n != 1) return ERR;
    x[0] = ((M *)c)->s;
    return OK;
}
int fmi3GetNominalsOfContinuousStates(void *c, double x[], size_t n) {
    (void)c; if (n != 1) return ERR;
    x[0] = 1.0;
    return OK;
}
int fmi3GetEventIndicators(void *c, double z[], size_t n) { (void)c; (void)z; return n ? ERR : OK; }
int fmi3GetNumberOfContinuousStates(void *c, size_t *n) { (void)c; *n = 1; return OK; }
int fmi3GetNumberOfEventIndicators(void *c, size_t *n) { (void)c; *n = 0; return OK; }

/* Co-Simulation: der(s) is constant over a step (inputs held), so s is exact */
int fmi3DoStep(void *c, double t, double h, bool nsp, bool *event, bool *stop, bool *early,
               double *last) {
    M *m = c; (void)nsp;
    compute(m);
    m->s += h * m->ds;
    m->time = t + h;
    *event = *stop = *early = false;
    *last = m->time;
    return OK;
}

/* not provided (the symbols must exist for hosts that resolve every function) */
#define NO(name) int name(void) { return ERR; }
NO(fmi3InstantiateScheduledExecution) NO(fmi3GetClock) NO(fmi3SetClock)
NO(fmi3GetNumberOfVariableDependencies) NO(fmi3GetVariableDependencies)
NO(fmi3GetFMUState) NO(fmi3SetFMUState) NO(fmi3FreeFMUState) NO(fmi3SerializedFMUStateSize)
NO(fmi3SerializeFMUState) NO(fmi3DeserializeFMUState) NO(fmi3GetDirectionalDerivative)
NO(fmi3GetAdjointDerivative) NO(fmi3EnterConfigurationMode) NO(fmi3ExitConfigurationMode)
NO(fmi3GetIntervalDecimal) NO(fmi3GetIntervalFraction) NO(fmi3GetShiftDecimal)
NO(fmi3GetShiftFraction) NO(fmi3SetIntervalDecimal) NO(fmi3SetIntervalFraction)
NO(fmi3SetShiftDecimal) NO(fmi3SetShiftFraction) NO(fmi3EvaluateDiscreteStates)
NO(fmi3GetOutputDerivatives) NO(fmi3ActivateModelPartition)
