/*
 * cosimulation.c -- the FMI-version-independent part of divesim's FMUs
 * (see cosimulation.h): one implementation behind fmi2Functions.c and
 * fmi3Functions.c. Memory comes from calloc/malloc/free
 * (canNotUseMemoryManagementFunctions), and a NULL logger is tolerated.
 */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cosimulation.h"

static const char *const NAMES[N_REAL] = REAL_NAMES;
static const int KINDS[N_REAL] = REAL_KINDS;

/* ---------------------------------------------------------------- logging */

void cs_log(const ModelInstance *inst, CsStatus status, const char *category,
            const char *format, ...) {
    char text[1024];
    va_list args;
    if (!inst || !inst->logger) return;
    if (status == CS_OK && !inst->loggingOn) return;
    va_start(args, format);
    vsnprintf(text, sizeof(text), format, args);
    va_end(args);
    inst->version->emit(inst, status, category, text);
}

/* ------------------------------------------------------------------ checks */

CsStatus cs_fail(ModelInstance *inst) {
    inst->state = Error;
    return CS_ERROR;
}

int cs_invalid_state(ModelInstance *inst, const char *function, int allowed) {
    if (!inst) return 1;
    if (!((int)inst->state & allowed)) {
        logError(inst, "%s must not be called in the current state", function);
        cs_fail(inst);
        return 1;
    }
    if (inst->loggingOn) logCall(inst, "%s", function);  /* tested here: every call passes */
    return 0;
}

int cs_null_pointer(ModelInstance *inst, const char *function, const char *arg, const void *p) {
    if (p) return 0;
    logError(inst, "%s: argument %s must not be NULL", function, arg);
    cs_fail(inst);
    return 1;
}

int cs_wrong_interface(ModelInstance *inst, const char *function, CsInterface required) {
    if (!inst || inst->type == required) return 0;
    if (required == CS_MODEL_EXCHANGE)
        logError(inst, "%s is a Model Exchange function; this instance is Co-Simulation",
                 function);
    else
        logError(inst, "%s is a Co-Simulation function; this instance is Model Exchange",
                 function);
    cs_fail(inst);
    return 1;
}

/* 1 and an error unless n is the number of continuous states and p is set. */
static int invalidStateVector(ModelInstance *inst, const char *function, int allowed, size_t n,
                              const char *arg, const void *p) {
    if (cs_invalid_state(inst, function, allowed)
        || cs_wrong_interface(inst, function, CS_MODEL_EXCHANGE)) return 1;
    if (n != NX) {
        logError(inst, "%s: %s must be %d, got %lu", function, inst->version->nStatesArg, NX,
                 (unsigned long)n);
        cs_fail(inst);
        return 1;
    }
    return cs_null_pointer(inst, function, arg, p);
}

/* ------------------------------------------------------ instance lifecycle */

static void resetInstance(ModelInstance *inst) {
    inst->state = Instantiated;
    inst->time = 0.0;
    inst->stopTimeDefined = 0;
    inst->stopTime = 0.0;
    model_set_start_values(inst->r);
    model_apply_initial_state(inst->r);
}

void cs_bind(ModelInstance *caller, const CsVersion *version, const char *instanceName,
             int loggingOn, void *environment, CsCallback logger) {
    memset(caller, 0, sizeof(*caller));
    caller->version = version;
    caller->instanceName = (char *)(instanceName ? instanceName : MODEL_IDENTIFIER_STRING);
    caller->logger = logger;
    caller->environment = environment;
    caller->loggingOn = loggingOn;
}

ModelInstance *cs_instantiate(const ModelInstance *caller, const char *function, int type,
                              const char *token) {
    ModelInstance *inst;
    if (!token || strcmp(token, INSTANTIATION_TOKEN) != 0) {
        logError(caller, "%s: %s mismatch: the importer passed '%s', this binary was built "
                 "for '%s'", function, caller->version->tokenName, token ? token : "(null)",
                 INSTANTIATION_TOKEN);
        return NULL;
    }
    if (type != CS_MODEL_EXCHANGE && type != CS_CO_SIMULATION) {
        logError(caller, "%s: unknown fmuType %d", function, type);
        return NULL;
    }
    inst = (ModelInstance *)calloc(1, sizeof(ModelInstance));
    if (inst) {
        *inst = *caller;
        inst->instanceName = (char *)malloc(strlen(caller->instanceName) + 1);
        if (!inst->instanceName) {
            free(inst);
            inst = NULL;
        }
    }
    if (!inst) {
        logError(caller, "%s: out of memory", function);
        return NULL;
    }
    strcpy(inst->instanceName, caller->instanceName);
    inst->type = (CsInterface)type;
    resetInstance(inst);
    logCall(inst, "%s", function);
    return inst;
}

void cs_free(ModelInstance *inst, const char *function) {
    if (!inst) return;
    logCall(inst, "%s", function);
    free(inst->instanceName);
    free(inst);
}

CsStatus cs_set_debug_logging(ModelInstance *inst, const char *function, int loggingOn,
                              size_t nCategories, const char *const categories[]) {
    size_t i;
    if (cs_invalid_state(inst, function, CS_ANY)) return CS_ERROR;
    if (nCategories > 0 && cs_null_pointer(inst, function, "categories", categories))
        return CS_ERROR;
    for (i = 0; i < nCategories; i++) {
        const char *cat = categories[i];
        if (!cat || (strcmp(cat, "logStatusError") && strcmp(cat, "logStatusWarning")
                     && strcmp(cat, "logAll"))) {
            logError(inst, "%s: unknown log category '%s'", function, cat ? cat : "(null)");
            return cs_fail(inst);
        }
    }
    inst->loggingOn = loggingOn;
    return CS_OK;
}

/* The experiment part of setting up, after the state check. */
static CsStatus setupExperiment(ModelInstance *inst, const char *function, double startTime,
                                int stopTimeDefined, double stopTime) {
    if (!isfinite(startTime)) {
        logError(inst, "%s: startTime is not finite", function);
        return cs_fail(inst);
    }
    inst->time = startTime;
    inst->stopTimeDefined = stopTimeDefined;
    inst->stopTime = stopTime;
    return CS_OK;
}

static void enterInitializationMode(ModelInstance *inst) {
    model_apply_initial_state(inst->r);
    inst->state = InitializationMode;
}

CsStatus cs_setup_experiment(ModelInstance *inst, const char *function, double startTime,
                             int stopTimeDefined, double stopTime) {
    if (cs_invalid_state(inst, function, Instantiated)) return CS_ERROR;
    return setupExperiment(inst, function, startTime, stopTimeDefined, stopTime);
}

CsStatus cs_enter_initialization_mode(ModelInstance *inst, const char *function) {
    if (cs_invalid_state(inst, function, Instantiated)) return CS_ERROR;
    enterInitializationMode(inst);
    return CS_OK;
}

CsStatus cs_setup_and_enter_initialization_mode(ModelInstance *inst, const char *function,
                                                double startTime, int stopTimeDefined,
                                                double stopTime) {
    if (cs_invalid_state(inst, function, Instantiated)
        || setupExperiment(inst, function, startTime, stopTimeDefined, stopTime) != CS_OK)
        return CS_ERROR;
    enterInitializationMode(inst);
    return CS_OK;
}

CsStatus cs_exit_initialization_mode(ModelInstance *inst, const char *function) {
    char msg[512];
    ModelStatus status;
    if (cs_invalid_state(inst, function, InitializationMode)) return CS_ERROR;
    status = model_validate(inst->r, msg, sizeof(msg));
    if (status == MODEL_ERROR) {
        logError(inst, "invalid parameters: %s", msg);
        return cs_fail(inst);
    }
    model_apply_initial_state(inst->r);
    inst->state = inst->type == CS_MODEL_EXCHANGE ? EventMode : StepMode;
    if (status == MODEL_WARNING) {
        logWarning(inst, "%s", msg);
        return CS_WARNING;
    }
    return CS_OK;
}

CsStatus cs_terminate(ModelInstance *inst, const char *function) {
    if (cs_invalid_state(inst, function, CS_INITIALIZED)) return CS_ERROR;
    inst->state = Terminated;
    return CS_OK;
}

CsStatus cs_reset(ModelInstance *inst, const char *function) {
    if (cs_invalid_state(inst, function, CS_ANY)) return CS_ERROR;
    resetInstance(inst);
    return CS_OK;
}

/* ---------------------------------------------------------------- variables */

/* 1 and an error unless the arrays of a get or set of nvr > 0 reals are valid. */
static int badRealArguments(ModelInstance *inst, const char *function,
                            const CsValueReference vr[], size_t nvr, const void *values,
                            size_t nValues) {
    if (cs_null_pointer(inst, function, inst->version->vrArg, vr)
        || cs_null_pointer(inst, function, inst->version->valuesArg, values)) return 1;
    if (nValues == nvr) return 0;
    logError(inst, "%s: nValues must equal nValueReferences (scalars only)", function);
    cs_fail(inst);
    return 1;
}

CsStatus cs_get_reals(ModelInstance *inst, const char *function, const CsValueReference vr[],
                      size_t nvr, double values[], size_t nValues) {
    size_t i;
    if (cs_invalid_state(inst, function, CS_READABLE)) return CS_ERROR;
    if (nvr == 0) return CS_OK;
    if (badRealArguments(inst, function, vr, nvr, values, nValues)) return CS_ERROR;
    if (inst->state == InitializationMode) model_apply_initial_state(inst->r);
    model_update_derivatives(inst->r);
    for (i = 0; i < nvr; i++) {
        if (vr[i] < N_REAL)
            values[i] = inst->r[vr[i]];
        else if (vr[i] == VR_TIME && inst->version->timeIsVariable)
            values[i] = inst->time;
        else {
            logError(inst, "%s: unknown value reference %u", function, vr[i]);
            return cs_fail(inst);
        }
    }
    return CS_OK;
}

CsStatus cs_set_reals(ModelInstance *inst, const char *function, const CsValueReference vr[],
                      size_t nvr, const double values[], size_t nValues) {
    const int beforeExit = Instantiated | InitializationMode;
    size_t i;
    if (cs_invalid_state(inst, function, CS_SETTABLE)) return CS_ERROR;
    if (nvr == 0) return CS_OK;
    if (badRealArguments(inst, function, vr, nvr, values, nValues)) return CS_ERROR;
    for (i = 0; i < nvr; i++) {
        const CsValueReference v = vr[i];
        if (v >= N_REAL) {
            if (v == VR_TIME && inst->version->timeIsVariable)
                logError(inst, "%s: time cannot be set", function);
            else
                logError(inst, "%s: unknown value reference %u", function, v);
            return cs_fail(inst);
        }
        if (KINDS[v] == KIND_STATE || KINDS[v] == KIND_DERIVATIVE) {
            logError(inst, "%s: %s is calculated and cannot be set", function, NAMES[v]);
            return cs_fail(inst);
        }
        if (KINDS[v] == KIND_PARAMETER && !(inst->state & beforeExit)) {
            logError(inst, "%s: parameter %s is fixed and can only be set before %s", function,
                     NAMES[v], inst->version->exitInitializationMode);
            return cs_fail(inst);
        }
        if (!isfinite(values[i])) {
            logError(inst, "%s: value of %s is not finite", function, NAMES[v]);
            return cs_fail(inst);
        }
        inst->r[v] = values[i];
    }
    if (inst->state & beforeExit) model_apply_initial_state(inst->r);
    return CS_OK;
}

CsStatus cs_no_variables(ModelInstance *inst, const char *function, size_t nvr) {
    if (cs_invalid_state(inst, function, CS_ANY)) return CS_ERROR;
    if (nvr == 0) return CS_OK;
    logError(inst, "%s: the model has no variables of this type", function);
    return cs_fail(inst);
}

/* ------------------------------------------------------------ Co-Simulation */

CsStatus cs_do_step(ModelInstance *inst, const char *function, double t, double H) {
    if (!(H >= 0.0) || !isfinite(H)) {
        logError(inst, "%s: communicationStepSize must be >= 0, got %g", function, H);
        return cs_fail(inst);
    }
    if (fabs(t - inst->time) > 1e-9 * (1.0 + fabs(inst->time))) {
        logError(inst, "%s: currentCommunicationPoint %.17g does not match the FMU time %.17g "
                 "(use %s to go back)", function, t, inst->time, inst->version->setFMUState);
        return cs_fail(inst);
    }
    if (H > 0.0) {
        const long n = model_do_step(inst->r, H);
        if (n == MODEL_STEP_NOT_MULTIPLE) {
            logError(inst, "%s: communicationStepSize %g is not a whole number of the "
                     "model's fixed steps", function, H);
            return cs_fail(inst);
        }
        if (n < 0) {
            logError(inst, "%s: the state became non-finite at t = %g", function,
                     inst->time + H);
            return cs_fail(inst);
        }
    }
    inst->time = t + H;
    return CS_OK;
}

/* ----------------------------------------------------------- Model Exchange */

CsStatus cs_enter_continuous_time_mode(ModelInstance *inst, const char *function) {
    if (cs_invalid_state(inst, function, EventMode)
        || cs_wrong_interface(inst, function, CS_MODEL_EXCHANGE)) return CS_ERROR;
    inst->state = ContinuousTimeMode;
    return CS_OK;
}

CsStatus cs_set_time(ModelInstance *inst, const char *function, double time) {
    if (cs_invalid_state(inst, function, EventMode | ContinuousTimeMode)
        || cs_wrong_interface(inst, function, CS_MODEL_EXCHANGE)) return CS_ERROR;
    inst->time = time;
#ifdef VR_MODEL_TIME
    inst->r[VR_MODEL_TIME] = time;  /* a model whose equations read the time (config.h) */
#endif
    return CS_OK;
}

CsStatus cs_set_continuous_states(ModelInstance *inst, const char *function, const double x[],
                                  size_t n, const char *arg) {
    if (invalidStateVector(inst, function, ContinuousTimeMode, n, arg, x)) return CS_ERROR;
    memcpy(&inst->r[VR_STATES], x, NX * sizeof(double));
    return CS_OK;
}

CsStatus cs_get_continuous_states(ModelInstance *inst, const char *function, double x[],
                                  size_t n, const char *arg) {
    if (invalidStateVector(inst, function, CS_READABLE, n, arg, x)) return CS_ERROR;
    if (inst->state == InitializationMode) model_apply_initial_state(inst->r);
    memcpy(x, &inst->r[VR_STATES], NX * sizeof(double));
    return CS_OK;
}

CsStatus cs_get_derivatives(ModelInstance *inst, const char *function, double dx[], size_t n,
                            const char *arg) {
    if (invalidStateVector(inst, function, CS_READABLE, n, arg, dx)) return CS_ERROR;
    if (inst->state == InitializationMode) model_apply_initial_state(inst->r);
    model_update_derivatives(inst->r);
    memcpy(dx, &inst->r[VR_DERIVATIVES], NX * sizeof(double));
    return CS_OK;
}

CsStatus cs_get_nominals(ModelInstance *inst, const char *function, double nominals[],
                         size_t n, const char *arg) {
    size_t i;
    if (invalidStateVector(inst, function, CS_ANY, n, arg, nominals)) return CS_ERROR;
    for (i = 0; i < NX; i++) nominals[i] = 1.0;
    return CS_OK;
}

CsStatus cs_get_event_indicators(ModelInstance *inst, const char *function, size_t n) {
    if (cs_invalid_state(inst, function, CS_READABLE)
        || cs_wrong_interface(inst, function, CS_MODEL_EXCHANGE)) return CS_ERROR;
    if (n == 0) return CS_OK;
    logError(inst, "%s: the model has no event indicators", function);
    return cs_fail(inst);
}

/* ---------------------------------------------------------------- FMU state */

/* Everything that evolves, for the FMU state and its serialization. */
#define SNAPSHOT_MAGIC "DVFMSNAP"
typedef struct {
    char magic[8];
    char token[48];
    int32_t nReal;
    int32_t state;
    int32_t stopTimeDefined;
    int32_t reserved;
    double time;
    double stopTime;
    double r[N_REAL];
} Snapshot;

static void takeSnapshot(const ModelInstance *inst, Snapshot *s) {
    memset(s, 0, sizeof(*s));
    memcpy(s->magic, SNAPSHOT_MAGIC, sizeof(s->magic));
    strncpy(s->token, INSTANTIATION_TOKEN, sizeof(s->token) - 1);
    s->nReal = N_REAL;
    s->state = (int32_t)inst->state;
    s->stopTimeDefined = (int32_t)inst->stopTimeDefined;
    s->time = inst->time;
    s->stopTime = inst->stopTime;
    memcpy(s->r, inst->r, sizeof(s->r));
}

static int snapshotValid(const Snapshot *s) {
    return memcmp(s->magic, SNAPSHOT_MAGIC, sizeof(s->magic)) == 0
        && strncmp(s->token, INSTANTIATION_TOKEN, sizeof(s->token)) == 0
        && s->nReal == N_REAL;
}

/* *state, or a new snapshot if *state is NULL (NULL and an error if out of memory). */
static Snapshot *snapshotStorage(ModelInstance *inst, const char *function, void *const *state) {
    Snapshot *s = (Snapshot *)*state;
    if (!s && !(s = (Snapshot *)malloc(sizeof(Snapshot)))) {
        logError(inst, "%s: out of memory", function);
        cs_fail(inst);
    }
    return s;
}

CsStatus cs_get_fmu_state(ModelInstance *inst, const char *function, void **state) {
    Snapshot *s;
    if (cs_invalid_state(inst, function, CS_ANY)
        || cs_null_pointer(inst, function, inst->version->fmuStateArg, state)
        || !(s = snapshotStorage(inst, function, state))) return CS_ERROR;
    takeSnapshot(inst, s);
    *state = s;
    return CS_OK;
}

CsStatus cs_set_fmu_state(ModelInstance *inst, const char *function, const void *state) {
    const Snapshot *s = (const Snapshot *)state;
    if (cs_invalid_state(inst, function, CS_ANY)
        || cs_null_pointer(inst, function, inst->version->fmuStateArg, state)) return CS_ERROR;
    if (!snapshotValid(s)) {
        logError(inst, "%s: not an FMU state of this model", function);
        return cs_fail(inst);
    }
    inst->state = (CsState)s->state;
    inst->stopTimeDefined = (int)s->stopTimeDefined;
    inst->time = s->time;
    inst->stopTime = s->stopTime;
    memcpy(inst->r, s->r, sizeof(inst->r));
    return CS_OK;
}

CsStatus cs_free_fmu_state(ModelInstance *inst, const char *function, void **state) {
    if (cs_invalid_state(inst, function, CS_ANY)) return CS_ERROR;
    if (state) {
        free(*state);
        *state = NULL;
    }
    return CS_OK;
}

CsStatus cs_serialized_fmu_state_size(ModelInstance *inst, const char *function, size_t *size) {
    if (cs_invalid_state(inst, function, CS_ANY)
        || cs_null_pointer(inst, function, "size", size)) return CS_ERROR;
    *size = sizeof(Snapshot);
    return CS_OK;
}

CsStatus cs_serialize_fmu_state(ModelInstance *inst, const char *function, const void *state,
                                void *bytes, size_t size) {
    if (cs_invalid_state(inst, function, CS_ANY)
        || cs_null_pointer(inst, function, inst->version->fmuStateArg, state)
        || cs_null_pointer(inst, function, "serializedState", bytes)) return CS_ERROR;
    if (size < sizeof(Snapshot)) {
        logError(inst, "%s: buffer of %lu bytes is too small (%lu needed)", function,
                 (unsigned long)size, (unsigned long)sizeof(Snapshot));
        return cs_fail(inst);
    }
    memcpy(bytes, state, sizeof(Snapshot));
    return CS_OK;
}

CsStatus cs_deserialize_fmu_state(ModelInstance *inst, const char *function, const void *bytes,
                                  size_t size, void **state) {
    Snapshot *s;
    if (cs_invalid_state(inst, function, CS_ANY)
        || cs_null_pointer(inst, function, "serializedState", bytes)
        || cs_null_pointer(inst, function, inst->version->fmuStateArg, state)) return CS_ERROR;
    if (size != sizeof(Snapshot)) {
        logError(inst, "%s: expected %lu bytes, got %lu", function,
                 (unsigned long)sizeof(Snapshot), (unsigned long)size);
        return cs_fail(inst);
    }
    if (!(s = snapshotStorage(inst, function, state))) return CS_ERROR;
    memcpy(s, bytes, sizeof(Snapshot));
    if (!snapshotValid(s)) {
        if (!*state) free(s);
        logError(inst, "%s: not a serialized state of this model", function);
        return cs_fail(inst);
    }
    *state = s;
    return CS_OK;
}

/* -------------------------------------------------------------- derivatives */

CsStatus cs_derivatives(ModelInstance *inst, const char *function,
                        const CsValueReference unknowns[], size_t nUnknowns,
                        const CsValueReference knowns[], size_t nKnowns,
                        const double seed[], double sensitivity[], int adjoint) {
    double P[N_REAL * N_REAL];
    size_t i, j;
    if ((nUnknowns > 0 && cs_null_pointer(inst, function, "unknowns", unknowns))
        || (nKnowns > 0 && cs_null_pointer(inst, function, "knowns", knowns))) return CS_ERROR;
    for (i = 0; i < nUnknowns; i++) {
        if (!model_is_unknown(unknowns[i])) {
            logError(inst, "%s: value reference %u is not an output or a state derivative",
                     function, unknowns[i]);
            return cs_fail(inst);
        }
    }
    for (j = 0; j < nKnowns; j++) {
        if (!model_is_known(knowns[j])) {
            logError(inst, "%s: value reference %u is not a state, an input or a parameter",
                     function, knowns[j]);
            return cs_fail(inst);
        }
    }
    if (inst->state == InitializationMode) model_apply_initial_state(inst->r);
    model_partials(inst->r, inst->state == InitializationMode, P);
    if (!adjoint) {
        for (i = 0; i < nUnknowns; i++) {
            double sum = 0.0;
            for (j = 0; j < nKnowns; j++) sum += P[unknowns[i] * N_REAL + knowns[j]] * seed[j];
            sensitivity[i] = sum;
        }
    } else {
        for (j = 0; j < nKnowns; j++) {
            double sum = 0.0;
            for (i = 0; i < nUnknowns; i++) sum += seed[i] * P[unknowns[i] * N_REAL + knowns[j]];
            sensitivity[j] = sum;
        }
    }
    return CS_OK;
}
