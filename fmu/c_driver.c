/* divesim: an FMU's Co-Simulation step and Model Exchange calls driven from the C
   backend's loop (fmu/c_driver.py passes the FMU's function pointers and instances) */
#include <math.h>
#include <stdint.h>
#include <stddef.h>
#include <stdbool.h>

typedef int (*set2_t)(void *, const uint32_t *, size_t, const double *);
typedef int (*get2_t)(void *, const uint32_t *, size_t, double *);
typedef int (*step2_t)(void *, double, double, int);
typedef int (*set3_t)(void *, const uint32_t *, size_t, const double *, size_t);
typedef int (*get3_t)(void *, const uint32_t *, size_t, double *, size_t);
typedef int (*step3_t)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef void (*any_t)(void);

typedef struct {
  int64_t v3, n_in, n_out;
  any_t set, get, step;
  void *const *comp;                 /* one instance per variant */
  const uint32_t *vr_in, *vr_out;
  double h;
  double *u_last;                    /* n_in per variant: the inputs last set */
  int64_t *fresh;                    /* per variant: set the inputs at the next step */
  int64_t bad_lane, bad_what, bad_status;  /* what: 1 set, 2 doStep, 3 terminate, 4 get */
  double bad_t;
  const double *u_py; double *y_py;  /* the inputs and outputs of dv_fmu_cs_py */
} dv_fmu_cs;

static int dv_fail(dv_fmu_cs *c, int64_t lane, int64_t what, int status, double t) {
  c->bad_lane = lane; c->bad_what = what; c->bad_status = status; c->bad_t = t;
  c->fresh[lane] = 1;
  return 1;
}

int dv_fmu_cs_update(void *ctx, int64_t lane, double t, const double *x, const double *u,
                     double *y) {
  dv_fmu_cs *c = (dv_fmu_cs *)ctx;
  (void)x;
  void *comp = c->comp[lane];
  const size_t ni = (size_t)c->n_in, no = (size_t)c->n_out;
  int s;
  if (ni) {
    double *last = c->u_last + (size_t)lane * ni;
    int changed = c->fresh[lane] != 0;
    for (size_t i = 0; i < ni && !changed; i++) changed = u[i] != last[i];
    if (changed) {
      s = c->v3 ? ((set3_t)c->set)(comp, c->vr_in, ni, u, ni)
                : ((set2_t)c->set)(comp, c->vr_in, ni, u);
      if (s > 1) return dv_fail(c, lane, 1, s, t);
      for (size_t i = 0; i < ni; i++) last[i] = u[i];
      c->fresh[lane] = 0;
    }
  }
  if (c->v3) {
    bool event = false, stop = false, early = false;
    double reached = t;
    s = ((step3_t)c->step)(comp, t, c->h, true, &event, &stop, &early, &reached);
    if (s > 1) return dv_fail(c, lane, 2, s, t);
    if (stop) return dv_fail(c, lane, 3, s, t);
    s = ((get3_t)c->get)(comp, c->vr_out, no, y, no);
  } else {
    s = ((step2_t)c->step)(comp, t, c->h, 1);
    if (s > 1) return dv_fail(c, lane, 2, s, t);
    s = ((get2_t)c->get)(comp, c->vr_out, no, y);
  }
  if (s > 1) return dv_fail(c, lane, 4, s, t);
  return 0;
}

/* ------------------------------------------------------------ Model Exchange */
typedef int (*time_t2)(void *, double);
typedef int (*states_t)(void *, const double *, size_t);
typedef int (*deriv_t)(void *, double *, size_t);
typedef int (*done2_t)(void *, int, int *, int *);
typedef int (*done3_t)(void *, bool, bool *, bool *);
typedef int (*mode_t1)(void *);
typedef struct {                     /* fmi2EventInfo */
  int needed, stop, nominals_changed, values_changed, next_defined;
  double next;
} dv_event_info2;
typedef int (*new2_t)(void *, dv_event_info2 *);
typedef int (*update3_t)(void *, bool *, bool *, bool *, bool *, bool *, double *);

typedef struct {
  int64_t v3, n_in, n_out, n_x, n_stages;
  any_t set, get, set_time, set_x, get_dx, done;
  any_t enter, update, resume;       /* enterEventMode, new/updateDiscreteStates, */
  void *const *comp;                 /* enterContinuousTimeMode */
  const uint32_t *vr_in, *vr_out;
  double *last;                      /* per variant: t, x[n_x], u[n_in] last set */
  int64_t *fresh;                    /* per variant: 1 time and states, 2 inputs not set yet */
  int64_t *calls;                    /* per variant: derivative calls since the last step */
  double *next;                      /* per variant: the next time event (NAN: none) */
  double due;                        /* a time event is due at t >= next - due */
  int64_t bad_lane, bad_what, bad_status;  /* what: 1 set inputs, 4 get outputs, 5 setTime, */
  double bad_t;                      /* 6 setContinuousStates, 7 derivatives, 8 completed, */
} dv_fmu_me;                         /* 9 terminate, 11 the event iteration, 12 terminate at
                                        an event, 13 the event changed the states */

static int dv_me_fail(dv_fmu_me *c, int64_t lane, int64_t what, int status, double t) {
  c->bad_lane = lane; c->bad_what = what; c->bad_status = status; c->bad_t = t;
  c->fresh[lane] = 3;
  return 1;
}

/* time, states and inputs (u NULL: not known here) into the FMU, each only if it changed */
static int dv_me_set(dv_fmu_me *c, int64_t lane, double t, const double *x, const double *u) {
  void *comp = c->comp[lane];
  const size_t nx = (size_t)c->n_x, ni = (size_t)c->n_in;
  double *last = c->last + (size_t)lane * (1 + nx + ni);
  const int64_t fresh = c->fresh[lane];
  int s, changed;
  if ((fresh & 1) || t != last[0]) {
    s = ((time_t2)c->set_time)(comp, t);
    if (s > 1) return dv_me_fail(c, lane, 5, s, t);
    last[0] = t;
  }
  changed = (fresh & 1) != 0;
  for (size_t i = 0; i < nx && !changed; i++) changed = x[i] != last[1 + i];
  if (changed) {
    s = ((states_t)c->set_x)(comp, x, nx);
    if (s > 1) return dv_me_fail(c, lane, 6, s, t);
    for (size_t i = 0; i < nx; i++) last[1 + i] = x[i];
  }
  c->fresh[lane] = fresh & 2;
  if (u && ni) {
    changed = (fresh & 2) != 0;
    for (size_t i = 0; i < ni && !changed; i++) changed = u[i] != last[1 + nx + i];
    if (changed) {
      s = c->v3 ? ((set3_t)c->set)(comp, c->vr_in, ni, u, ni)
                : ((set2_t)c->set)(comp, c->vr_in, ni, u);
      if (s > 1) return dv_me_fail(c, lane, 1, s, t);
      for (size_t i = 0; i < ni; i++) last[1 + nx + i] = u[i];
    }
    c->fresh[lane] = 0;
  }
  return 0;
}

/* Event Mode at a step boundary (a step or time event): the discrete states iterated
   until settled, then back to Continuous-Time Mode, as FmuBlock._step_done does */
static int dv_me_event(dv_fmu_me *c, int64_t lane, double t) {
  void *comp = c->comp[lane];
  int s = ((mode_t1)c->enter)(comp), changed = 0, more = 1, defined = 0;
  double next = 0.0;
  if (s > 1) return dv_me_fail(c, lane, 11, s, t);
  for (int round = 0; round < 1000 && more; round++) {
    int stop;
    if (c->v3) {
      bool m = false, st = false, nom = false, val = false, def = false;
      s = ((update3_t)c->update)(comp, &m, &st, &nom, &val, &def, &next);
      more = m; stop = st; changed |= val; defined = def;
    } else {
      dv_event_info2 e = {0, 0, 0, 0, 0, 0.0};
      s = ((new2_t)c->update)(comp, &e);
      more = e.needed; stop = e.stop; changed |= e.values_changed != 0;
      defined = e.next_defined; next = e.next;
    }
    if (s > 1) return dv_me_fail(c, lane, 11, s, t);
    if (stop) return dv_me_fail(c, lane, 12, s, t);
  }
  if (more) return dv_me_fail(c, lane, 11, 0, t);  /* not settled in 1000 rounds */
  s = ((mode_t1)c->resume)(comp);
  if (s > 1) return dv_me_fail(c, lane, 11, s, t);
  if (changed) return dv_me_fail(c, lane, 13, s, t);
  c->next[lane] = defined ? next : NAN;
  c->fresh[lane] = 3;                /* set time, states and inputs again */
  return 0;
}

int dv_fmu_me_output(void *ctx, int64_t lane, double t, const double *x, const double *u,
                     double *y) {
  dv_fmu_me *c = (dv_fmu_me *)ctx;
  void *comp = c->comp[lane];
  const size_t no = (size_t)c->n_out;
  int s;
  if (dv_me_set(c, lane, t, x, u)) return 1;
  if (c->calls[lane] >= c->n_stages) {  /* the first output after the last stage: a step */
    c->calls[lane] = 0;
    int enter, stop;
    if (c->v3) {
      bool e = false, st = false;
      s = ((done3_t)c->done)(comp, true, &e, &st);
      enter = e; stop = st;
    } else {
      enter = 0; stop = 0;
      s = ((done2_t)c->done)(comp, 1, &enter, &stop);
    }
    if (s > 1) return dv_me_fail(c, lane, 8, s, t);
    if (stop) return dv_me_fail(c, lane, 9, s, t);
    const double next = c->next[lane];
    if (enter || (!isnan(next) && t >= next - c->due)) {
      if (dv_me_event(c, lane, t)) return 1;
    }
  }
  s = c->v3 ? ((get3_t)c->get)(comp, c->vr_out, no, y, no)
            : ((get2_t)c->get)(comp, c->vr_out, no, y);
  if (s > 1) return dv_me_fail(c, lane, 4, s, t);
  return 0;
}

int dv_fmu_me_derivatives(void *ctx, int64_t lane, double t, const double *x, const double *u,
                          double *dx) {
  dv_fmu_me *c = (dv_fmu_me *)ctx;
  if (dv_me_set(c, lane, t, x, u)) return 1;
  c->calls[lane]++;
  const int s = ((deriv_t)c->get_dx)(c->comp[lane], dx, (size_t)c->n_x);
  if (s > 1) return dv_me_fail(c, lane, 7, s, t);
  return 0;
}

/* the Python backend's single run: inputs and outputs in the context's buffers */
int dv_fmu_cs_py(void *ctx, double t) {
  dv_fmu_cs *c = (dv_fmu_cs *)ctx;
  return dv_fmu_cs_update(ctx, 0, t, (const double *)0, c->u_py, c->y_py);
}
