/*
 * model.h -- the model that cosimulation.c drives (one model.c per FMU implements
 * it: the hand-written plant's, or the one divesim fmu export generates),
 * independent of any FMI version.
 *
 * All real variables of the model live in one array r[N_REAL] indexed by
 * value reference (see params.h). The FMI wrappers own that array; the
 * functions below only compute with it.
 */
#ifndef DIVESIM_MODEL_H
#define DIVESIM_MODEL_H

#include <stddef.h>
#include "config.h"

#if defined(__GNUC__)
#pragma GCC visibility push(hidden)  /* only the fmi2* / fmi3* functions are exported */
#endif

typedef enum {
    MODEL_OK = 0,
    MODEL_WARNING = 1,
    MODEL_ERROR = 2
} ModelStatus;

/* r := start values of every variable (as in modelDescription.xml). */
void model_set_start_values(double r[N_REAL]);

/* States z, theta, q := parameters z0, theta0, q0. */
void model_apply_initial_state(double r[N_REAL]);

/* Check the parameters; on a problem write a message into msg. */
ModelStatus model_validate(const double r[N_REAL], char *msg, size_t size);

/* dx = f(x, u; p) for the state x (3 values), with inputs and parameters
 * taken from r. */
void model_derivatives(const double r[N_REAL], const double x[NX], double dx[NX]);

/* r[der(*)] := f(r[states], r[inputs]; r[parameters]). */
void model_update_derivatives(double r[N_REAL]);

/* Partial derivatives of the unknowns (outputs z, theta, q and the state
 * derivatives) with respect to the knowns, analytically:
 * P[i * N_REAL + j] = d r[i] / d r[j]. Rows and columns of variables that
 * are neither unknowns nor knowns are zero. When initial is nonzero the
 * states are taken as calculated from z0, theta0, q0 (Initialization Mode),
 * so those parameters get the columns of the states. */
void model_partials(const double r[N_REAL], int initial, double P[N_REAL * N_REAL]);

/* 1 if value reference vr may be an unknown / a known of a directional
 * derivative, else 0. */
int model_is_unknown(unsigned int vr);
int model_is_known(unsigned int vr);

/* One classic fourth-order Runge-Kutta step of size h on the states in r,
 * inputs held constant. */
void model_rk4_step(double r[N_REAL], double h);

/* Advance the states over a communication step H with n = ceil(H / h_int)
 * equal RK4 substeps of H / n (a relative slack of 1e-9 keeps H = k h_int
 * at k substeps despite rounding). Returns the number of substeps taken, or
 * -1 if the state became non-finite. */
long model_do_step(double r[N_REAL], double H);

/* What model_do_step returns for a step H its fixed-step model cannot take
 * (a generated diagram FMU: H not a whole number of the diagram's steps). */
#define MODEL_STEP_NOT_MULTIPLE (-2L)

/* Number of substeps model_do_step takes for a step H. */
long model_substeps(double H, double h_int);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#endif /* DIVESIM_MODEL_H */
