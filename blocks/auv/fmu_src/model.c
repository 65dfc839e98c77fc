/*
 * model.c -- equations of the AUV diving plane (Lakhekar, Waghmare &
 * Vaidyanathan, eqs (55)-(57), with the disturbance moment d_q of eq (7) and
 * a variation factor on every coefficient):
 *
 *   z'     = -u0 sin(theta)
 *   theta' = q
 *   q'     = (k_B B_zCB sin(theta) + k_Mq C_Mq u0 q
 *             + k_Mds C_Mds u0^2 delta + d_q) / (k_Iy I_y - k_Mqdot C_Mqdot)
 *
 * z is depth (positive down), theta pitch (positive nose-up), q pitch rate,
 * delta the stern-plane angle and d_q a disturbance pitch moment.
 * Nothing here depends on the FMI version: cosimulation.c calls these
 * functions, behind the FMI adapters fmi2Functions.c and fmi3Functions.c.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"

static const double START_VALUES[N_REAL] = REAL_START_VALUES;
static const char *const NAMES[N_REAL] = REAL_NAMES;
static const int KINDS[N_REAL] = REAL_KINDS;

#define R(name) r[VR_##name]

void model_set_start_values(double r[N_REAL]) {
    memcpy(r, START_VALUES, sizeof(START_VALUES));
}

void model_apply_initial_state(double r[N_REAL]) {
    R(z) = R(z0);
    R(theta) = R(theta0);
    R(q) = R(q0);
}

static double effective_inertia(const double r[N_REAL]) {
    return R(k_Iy) * R(I_y) - R(k_Mqdot) * R(C_Mqdot);
}

ModelStatus model_validate(const double r[N_REAL], char *msg, size_t size) {
    int i;
    double J;
    for (i = 0; i < N_REAL; i++) {
        if (KINDS[i] != KIND_DERIVATIVE && !isfinite(r[i])) {
            snprintf(msg, size, "%s is not finite (%g)", NAMES[i], r[i]);
            return MODEL_ERROR;
        }
    }
    if (!(R(u0) > 0.0)) {
        snprintf(msg, size, "forward speed u0 must be > 0 m/s, got %g", R(u0));
        return MODEL_ERROR;
    }
    if (!(R(h_int) > 0.0)) {
        snprintf(msg, size, "internal step h_int must be > 0 s, got %g", R(h_int));
        return MODEL_ERROR;
    }
    J = effective_inertia(r);
    if (!(J > 0.0) || !isfinite(1.0 / J)) {
        /* zero would divide by zero; negative is unphysical (and the native
         * auv_plant block rejects it too) */
        snprintf(msg, size, "effective pitch inertia k_Iy*I_y - k_Mqdot*C_Mqdot "
                 "must be > 0, got %g*%g - %g*%g = %g",
                 R(k_Iy), R(I_y), R(k_Mqdot), R(C_Mqdot), J);
        return MODEL_ERROR;
    }
    return MODEL_OK;
}

void model_derivatives(const double r[N_REAL], const double x[NX], double dx[NX]) {
    const double u0 = R(u0);
    const double theta = x[1];
    const double q = x[2];
    const double J = effective_inertia(r);
    dx[0] = -u0 * sin(theta);
    dx[1] = q;
    dx[2] = (R(k_B) * R(B_zCB) * sin(theta)
             + R(k_Mq) * R(C_Mq) * u0 * q
             + R(k_Mds) * R(C_Mds) * u0 * u0 * R(delta)
             + R(d_q)) / J;
}

void model_update_derivatives(double r[N_REAL]) {
    model_derivatives(r, &R(z), &R(der_z));
}

int model_is_unknown(unsigned int vr) {
    return vr < N_REAL && (KINDS[vr] == KIND_STATE || KINDS[vr] == KIND_DERIVATIVE);
}

int model_is_known(unsigned int vr) {
    return vr < N_REAL && KINDS[vr] != KIND_DERIVATIVE;
}

void model_partials(const double r[N_REAL], int initial, double P[N_REAL * N_REAL]) {
#define D(i, j) P[(VR_##i) * N_REAL + (VR_##j)]
    const double u0 = R(u0), theta = R(theta), q = R(q), delta = R(delta);
    const double s = sin(theta), c = cos(theta);
    const double J = effective_inertia(r);
    const double qdot = (R(k_B) * R(B_zCB) * s + R(k_Mq) * R(C_Mq) * u0 * q
                         + R(k_Mds) * R(C_Mds) * u0 * u0 * delta + R(d_q)) / J;
    int i;

    memset(P, 0, sizeof(double) * N_REAL * N_REAL);

    /* the outputs are the states */
    D(z, z) = 1.0;
    D(theta, theta) = 1.0;
    D(q, q) = 1.0;

    /* z' = -u0 sin(theta) */
    D(der_z, theta) = -u0 * c;
    D(der_z, u0) = -s;

    /* theta' = q */
    D(der_theta, q) = 1.0;

    /* q' = N / J: states and inputs */
    D(der_q, theta) = R(k_B) * R(B_zCB) * c / J;
    D(der_q, q) = R(k_Mq) * R(C_Mq) * u0 / J;
    D(der_q, delta) = R(k_Mds) * R(C_Mds) * u0 * u0 / J;
    D(der_q, d_q) = 1.0 / J;
    /* ... and parameters */
    D(der_q, u0) = (R(k_Mq) * R(C_Mq) * q + 2.0 * R(k_Mds) * R(C_Mds) * u0 * delta) / J;
    D(der_q, B_zCB) = R(k_B) * s / J;
    D(der_q, k_B) = R(B_zCB) * s / J;
    D(der_q, C_Mq) = R(k_Mq) * u0 * q / J;
    D(der_q, k_Mq) = R(C_Mq) * u0 * q / J;
    D(der_q, C_Mds) = R(k_Mds) * u0 * u0 * delta / J;
    D(der_q, k_Mds) = R(C_Mds) * u0 * u0 * delta / J;
    D(der_q, I_y) = -qdot * R(k_Iy) / J;
    D(der_q, k_Iy) = -qdot * R(I_y) / J;
    D(der_q, C_Mqdot) = qdot * R(k_Mqdot) / J;
    D(der_q, k_Mqdot) = qdot * R(C_Mqdot) / J;

    if (initial) {
        /* in Initialization Mode the states are calculated from z0, theta0, q0 */
        for (i = 0; i < N_REAL; i++) {
            P[i * N_REAL + VR_z0] = P[i * N_REAL + VR_z];
            P[i * N_REAL + VR_theta0] = P[i * N_REAL + VR_theta];
            P[i * N_REAL + VR_q0] = P[i * N_REAL + VR_q];
        }
    }
#undef D
}

void model_rk4_step(double r[N_REAL], double h) {
    double *x = &R(z);
    double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
    int i;
    model_derivatives(r, x, k1);
    for (i = 0; i < NX; i++) xt[i] = x[i] + 0.5 * h * k1[i];
    model_derivatives(r, xt, k2);
    for (i = 0; i < NX; i++) xt[i] = x[i] + 0.5 * h * k2[i];
    model_derivatives(r, xt, k3);
    for (i = 0; i < NX; i++) xt[i] = x[i] + h * k3[i];
    model_derivatives(r, xt, k4);
    for (i = 0; i < NX; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

long model_substeps(double H, double h_int) {
    double n = ceil(H / h_int * (1.0 - 1e-9));
    return n < 1.0 ? 1 : (long)n;
}

long model_do_step(double r[N_REAL], double H) {
    const long n = model_substeps(H, R(h_int));
    const double h = H / (double)n;
    long k;
    for (k = 0; k < n; k++) model_rk4_step(r, h);
    if (!isfinite(R(z)) || !isfinite(R(theta)) || !isfinite(R(q))) return -1;
    return n;
}
