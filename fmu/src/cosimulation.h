/*
 * cosimulation.h -- the part of divesim's FMUs that does not depend on the
 * FMI version: the instance and its state machine, logging, getting and
 * setting variables by value reference, the Co-Simulation step, FMU state
 * and its serialization, and directional / adjoint derivatives.
 *
 * fmi2Functions.c and fmi3Functions.c are thin adapters: each FMI function
 * checks what is particular to its version and calls one function here.
 * Every function below that takes `function` (the name of the FMI function
 * being called) uses it in its log messages only. Functions that return
 * CsStatus check the instance state themselves unless said otherwise.
 */
#ifndef DIVESIM_COSIMULATION_H
#define DIVESIM_COSIMULATION_H

#include <stddef.h>

#include "model.h"

#if defined(__GNUC__)
#pragma GCC visibility push(hidden)  /* only the fmi2* / fmi3* functions are exported */
#endif

/* Status codes; the values are those of fmi2Status and fmi3Status. */
typedef enum { CS_OK = 0, CS_WARNING = 1, CS_DISCARD = 2, CS_ERROR = 3 } CsStatus;

/* The interface an instance was created for (the values of fmi2Type). */
typedef enum { CS_MODEL_EXCHANGE = 0, CS_CO_SIMULATION = 1 } CsInterface;

/* States of an instance, one bit each, so that a set of states is a mask.
 * StepMode is FMI 3.0's Step Mode and FMI 2.0's stepComplete. */
typedef enum {
    Instantiated       = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode          = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepMode           = 1 << 4,
    Terminated         = 1 << 5,
    Error              = 1 << 6
} CsState;

#define CS_ANY (Instantiated | InitializationMode | EventMode | ContinuousTimeMode | StepMode | \
                Terminated | Error)
#define CS_INITIALIZED (EventMode | ContinuousTimeMode | StepMode)
#define CS_READABLE (InitializationMode | CS_INITIALIZED | Terminated | Error)
#define CS_SETTABLE (Instantiated | InitializationMode | CS_INITIALIZED)

/* FMI 3.0 only: the independent variable time has this value reference. */
#define VR_TIME N_REAL

typedef unsigned int CsValueReference;  /* fmi2ValueReference, fmi3ValueReference */
typedef void (*CsCallback)(void);        /* any function pointer, cast back before a call */

typedef struct ModelInstance ModelInstance;

/* What the shared code needs to know of an FMI version. */
typedef struct {
    /* names in log messages */
    const char *tokenName;              /* "GUID" or "instantiationToken" */
    const char *exitInitializationMode; /* the function that fixes the parameters */
    const char *setFMUState;            /* the function that goes back in time */
    const char *fmuStateArg;            /* the name of FMU state arguments */
    const char *vrArg, *valuesArg;      /* ... of the arguments of get/set functions */
    const char *nStatesArg;             /* ... of the state-vector size arguments */
    int timeIsVariable;                 /* time has value reference VR_TIME */
    /* Pass a formatted message to the importer's logger (inst->logger, not NULL). */
    void (*emit)(const ModelInstance *inst, CsStatus status, const char *category,
                 const char *message);
} CsVersion;

struct ModelInstance {
    const CsVersion *version;
    char *instanceName;
    CsInterface type;
    CsCallback logger;  /* the importer's logger (NULL: none), called by version->emit */
    void *environment;  /* passed back to the logger */
    int loggingOn;
    CsState state;
    double time;
    int stopTimeDefined;
    double stopTime;
    double r[N_REAL];   /* every real variable, indexed by value reference */
};

/* ---------------------------------------------------------------- logging */

/* Log a message if the instance has a logger; messages with status CS_OK
 * only when debug logging is on. inst may be NULL. */
void cs_log(const ModelInstance *inst, CsStatus status, const char *category,
            const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

#define logError(inst, ...) cs_log(inst, CS_ERROR, "logStatusError", __VA_ARGS__)
#define logWarning(inst, ...) cs_log(inst, CS_WARNING, "logStatusWarning", __VA_ARGS__)
#define logCall(inst, ...) cs_log(inst, CS_OK, "logAll", __VA_ARGS__)

/* ------------------------------------------------------------------ checks */

/* An error invalidates the instance until a reset or a set FMU state. */
CsStatus cs_fail(ModelInstance *inst);

/* 1 (and an error, unless inst is NULL) if inst is NULL or not in one of the
 * allowed states; otherwise log the call and return 0. */
int cs_invalid_state(ModelInstance *inst, const char *function, int allowed);

/* 1 and an error if p is NULL. */
int cs_null_pointer(ModelInstance *inst, const char *function, const char *arg, const void *p);

/* 1 and an error if the instance is not of the required interface. */
int cs_wrong_interface(ModelInstance *inst, const char *function, CsInterface required);

/* ------------------------------------------------------ instance lifecycle */

/* Fill *caller with what logging needs (instanceName NULL: the model
 * identifier), for messages before an instance exists. */
void cs_bind(ModelInstance *caller, const CsVersion *version, const char *instanceName,
             int loggingOn, void *environment, CsCallback logger);

/* A new instance like *caller (see cs_bind) of interface type, or NULL with
 * a logged error if token is not INSTANTIATION_TOKEN or out of memory. */
ModelInstance *cs_instantiate(const ModelInstance *caller, const char *function, int type,
                              const char *token);

void cs_free(ModelInstance *inst, const char *function);

CsStatus cs_set_debug_logging(ModelInstance *inst, const char *function, int loggingOn,
                              size_t nCategories, const char *const categories[]);

/* FMI 2.0: fmi2SetupExperiment, then fmi2EnterInitializationMode. */
CsStatus cs_setup_experiment(ModelInstance *inst, const char *function, double startTime,
                             int stopTimeDefined, double stopTime);
CsStatus cs_enter_initialization_mode(ModelInstance *inst, const char *function);
/* FMI 3.0: both in one call. */
CsStatus cs_setup_and_enter_initialization_mode(ModelInstance *inst, const char *function,
                                                double startTime, int stopTimeDefined,
                                                double stopTime);

/* Validate the parameters; then Event Mode (Model Exchange) or Step Mode. */
CsStatus cs_exit_initialization_mode(ModelInstance *inst, const char *function);

CsStatus cs_terminate(ModelInstance *inst, const char *function);

/* Back to just after instantiation: start values, time 0. */
CsStatus cs_reset(ModelInstance *inst, const char *function);

/* ---------------------------------------------------------------- variables */

/* Real variables by value reference (and time, where it is a variable).
 * nValues must equal nvr (no arrays). */
CsStatus cs_get_reals(ModelInstance *inst, const char *function, const CsValueReference vr[],
                      size_t nvr, double values[], size_t nValues);
CsStatus cs_set_reals(ModelInstance *inst, const char *function, const CsValueReference vr[],
                      size_t nvr, const double values[], size_t nValues);

/* Get or set variables of a type the model has none of: OK only for nvr = 0. */
CsStatus cs_no_variables(ModelInstance *inst, const char *function, size_t nvr);

/* ------------------------------------------------------------ Co-Simulation */

/* Advance from t by H (RK4 substeps, model_do_step); no state or interface
 * check (the caller has done them). */
CsStatus cs_do_step(ModelInstance *inst, const char *function, double t, double H);

/* ----------------------------------------------------------- Model Exchange */

CsStatus cs_enter_continuous_time_mode(ModelInstance *inst, const char *function);
CsStatus cs_set_time(ModelInstance *inst, const char *function, double time);
/* The state vector (n must be NX); arg names the array in messages. */
CsStatus cs_set_continuous_states(ModelInstance *inst, const char *function, const double x[],
                                  size_t n, const char *arg);
CsStatus cs_get_continuous_states(ModelInstance *inst, const char *function, double x[],
                                  size_t n, const char *arg);
CsStatus cs_get_derivatives(ModelInstance *inst, const char *function, double dx[], size_t n,
                            const char *arg);
CsStatus cs_get_nominals(ModelInstance *inst, const char *function, double nominals[],
                         size_t n, const char *arg);
CsStatus cs_get_event_indicators(ModelInstance *inst, const char *function, size_t n);

/* ---------------------------------------------------------------- FMU state */

/* *state: NULL (a new one is allocated) or one to overwrite. */
CsStatus cs_get_fmu_state(ModelInstance *inst, const char *function, void **state);
CsStatus cs_set_fmu_state(ModelInstance *inst, const char *function, const void *state);
CsStatus cs_free_fmu_state(ModelInstance *inst, const char *function, void **state);
CsStatus cs_serialized_fmu_state_size(ModelInstance *inst, const char *function, size_t *size);
CsStatus cs_serialize_fmu_state(ModelInstance *inst, const char *function, const void *state,
                                void *bytes, size_t size);
CsStatus cs_deserialize_fmu_state(ModelInstance *inst, const char *function, const void *bytes,
                                  size_t size, void **state);

/* -------------------------------------------------------------- derivatives */

/* sensitivity = J seed (adjoint = 0) or seed^T J (adjoint = 1), J the
 * partial derivatives of the unknowns with respect to the knowns. No state
 * check, and seed and sensitivity must be valid where they are read or
 * written (the caller has checked them). */
CsStatus cs_derivatives(ModelInstance *inst, const char *function,
                        const CsValueReference unknowns[], size_t nUnknowns,
                        const CsValueReference knowns[], size_t nKnowns,
                        const double seed[], double sensitivity[], int adjoint);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#endif /* DIVESIM_COSIMULATION_H */
