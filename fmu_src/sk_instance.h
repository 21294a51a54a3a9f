/* sk_instance.h -- one FMU instance, independent of the FMI version: values, the FMI state
 * machine, checked get/set by value reference, the wave runtime, stepping, state save and
 * restore.  fmi2.c and fmi3.c are thin adapters over this. */
#ifndef SK_INSTANCE_H
#define SK_INSTANCE_H

#include <stddef.h>

#include "sk_excitation.h"
#include "sk_integrator.h"
#include "sk_model.h"

/* status codes: equal to fmi2Status and fmi3Status */
enum { SK_OK = 0, SK_WARNING = 1, SK_DISCARD = 2, SK_ERROR = 3, SK_FATAL = 4 };

/* the FMI states (one bit each, so allowed sets are masks) */
enum {
    SK_S_INSTANTIATED = 1 << 0,
    SK_S_INIT = 1 << 1,          /* initialization mode */
    SK_S_STEP = 1 << 2,          /* CS: step complete / step mode */
    SK_S_EVENT = 1 << 3,         /* ME: event mode */
    SK_S_CONT = 1 << 4,          /* ME: continuous-time mode */
    SK_S_TERMINATED = 1 << 5,
    SK_S_ERROR = 1 << 6
};
#define SK_S_ANY (SK_S_INSTANTIATED | SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT \
                  | SK_S_TERMINATED | SK_S_ERROR)

typedef void (*sk_log_fn)(void *env, int status, const char *category, const char *message);

typedef struct sk_instance {
    const sk_model *m;
    char *name;
    int is_cs;               /* 1: Co-Simulation, 0: Model Exchange */
    int state;               /* one of SK_S_* */
    int logging_on;
    sk_log_fn log;
    void *log_env;

    double time;
    double t0;               /* start time of the experiment (origin of the excitation ramp) */
    double *v;               /* the values, layout in sk_model.h */
    double *start_v;         /* start values (for reset) */
    double travel_ref, travel_t;   /* ship travel X(t) = travel_ref + U (t - travel_t) */
    int dirty;               /* 1: outputs and derivatives stale at (time, x, u, p); 2: the
                              * outputs current, the derivatives not; 0: both current */
    int fill_valid;          /* the wave runtime's values in v are those of time fill_t */
    double fill_t;
    long n_fill;             /* statistics: fills computed (not kept from the same time) */
    /* statistics: model evaluations by the runtime and the integrator callbacks (ode, out,
     * out_ode: sk_model.h), and ROS2 first stages that took xdot from the out_ode cache */
    long n_ode, n_out, n_out_ode, n_out_ode_zero, n_cached_stage;
    long n_ev_samples, n_ev_from_y;   /* event samples (sk_events.h), of them from y */
    /* sk_do_step: the communication step's end, and whether its last substep's event sample
     * waits for the outputs there (sk_model.events_y) */
    double step_end;
    int events_pending;
    sk_sea sea;

    /* CasADi work memory (sized for the largest of ode, jac_x, out) */
    const double **arg;
    double **res;
    long long *iw;
    double *w;
    double *jac_buf;         /* dense CasADi output of jac_x */
    double *xdot_buf;

    sk_sdirk sdirk;
    void *stations;          /* the nonlinear model's station-sea data (sk_station_waves.h) */
} sk_instance;

sk_instance *sk_new(const sk_model *m, const char *name, int is_cs, sk_log_fn log, void *env,
                    int logging_on);
void sk_free(sk_instance *s);
void sk_log(sk_instance *s, int status, const char *category, const char *fmt, ...);

/* Check the call is allowed in the current state; logs and returns SK_ERROR if not. */
int sk_allowed(sk_instance *s, const char *fn, int mask);
/* Record a failure: Error/Fatal move the instance to the error state. Returns status. */
int sk_fail(sk_instance *s, int status);

int sk_reset(sk_instance *s);
int sk_enter_init(sk_instance *s, double start_time);
int sk_exit_init(sk_instance *s);

/* type: SK_T_REAL / INTEGER / BOOLEAN; fn: the FMI function name for messages */
int sk_get(sk_instance *s, const char *fn, unsigned int vr, int type, double *value);
int sk_set(sk_instance *s, const char *fn, unsigned int vr, int type, double value);
const sk_var *sk_find(const sk_model *m, unsigned int vr);

/* Model Exchange */
int sk_set_time(sk_instance *s, double t);
int sk_set_states(sk_instance *s, const double *x, size_t nx);
int sk_get_states(sk_instance *s, double *x, size_t nx);
int sk_get_derivatives(sk_instance *s, double *dx, size_t nx);

/* Co-Simulation: integrate from current time (must equal t) over h > 0 */
int sk_do_step(sk_instance *s, double t, double h);

/* Log (category logAll, when logging is on) the integrator's statistics since
 * instantiation: steps, right-hand sides, Jacobians, factorisations, wave fills, then the
 * model evaluations (out_ode, ode, out; ROS2 first stages served from the cache).  Called by
 * fmiTerminate. */
void sk_log_statistics(sk_instance *s);

/* The start-up ramp factor of the wave excitation at time t (parameter sea.ramp_time,
 * 0.5 (1 - cos(pi (t - t0) / T)) for t - t0 < T, else 1): fill() multiplies the excitation.*
 * internal inputs by it, and so must anything else that calls sk_sea_fill. */
double sk_excitation_ramp(const sk_instance *s, double t);

/* State save/restore.  A saved state is an opaque heap block. */
void *sk_state_new(sk_instance *s);                         /* snapshot, NULL on failure */
void *sk_state_update(sk_instance *s, void *snapshot);     /* overwrite or replace one */
int sk_state_restore(sk_instance *s, const void *snapshot);
void sk_state_free(void *snapshot);
size_t sk_state_size(const sk_instance *s);
int sk_state_serialize(sk_instance *s, const void *snapshot, char *buf, size_t size);
void *sk_state_deserialize(sk_instance *s, const char *buf, size_t size);

#endif
