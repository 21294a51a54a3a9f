/* sk_model.h -- what the generated model data (model_data.c, written by build_fmu) gives the
 * hand-written runtime: dimensions, the variable table, the CasADi functions and the
 * excitation tables.  Everything here is const data; the runtime keeps no global state.
 *
 * Storage: an instance holds one array of doubles `v` laid out as
 *     [ x (nx) | xdot (nx) | u (nu) | p (np) | y (ny) | r (nr) ]
 * where x are the states, u the CasADi inputs (FMU inputs and internal inputs filled by the
 * wave runtime), p the CasADi parameters, y the outputs and r the runtime-only variables
 * (sea state, solver settings, wave inputs the CasADi model does not use).  Every FMU
 * variable is one slot `offset` of `v`; Integer and Boolean variables are stored as doubles
 * (exact for |n| < 2^53).
 */
#ifndef SK_MODEL_H
#define SK_MODEL_H

/* causality */
enum { SK_C_PARAMETER = 0, SK_C_INPUT = 1, SK_C_OUTPUT = 2, SK_C_LOCAL = 3 };
/* variability */
enum { SK_V_CONTINUOUS = 0, SK_V_FIXED = 1, SK_V_TUNABLE = 2, SK_V_DISCRETE = 3 };
/* type */
enum { SK_T_REAL = 0, SK_T_INTEGER = 1, SK_T_BOOLEAN = 2 };
/* what a local variable is */
enum { SK_L_NONE = 0, SK_L_STATE = 1, SK_L_DERIVATIVE = 2, SK_L_INTERNAL = 3 };

typedef struct {
    unsigned int vr;       /* value reference (table sorted by it) */
    const char *name;      /* structured name, e.g. "motion.heave" */
    int causality, variability, type, local;
    int offset;            /* slot in the instance's value array */
    double start, min, max; /* min/max: -HUGE_VAL / HUGE_VAL when unbounded */
} sk_var;

/* Roles the runtime reads or writes; each is an offset in `v` or -1 when absent. */
enum {
    SK_ROLE_WAVE_AMPLITUDE = 0, SK_ROLE_WAVE_OMEGA, SK_ROLE_WAVE_HEADING, SK_ROLE_SHIP_SPEED,
    SK_ROLE_SEA_SPECTRUM, SK_ROLE_SEA_HS, SK_ROLE_SEA_TP, SK_ROLE_SEA_GAMMA,
    SK_ROLE_SEA_DIRECTION, SK_ROLE_SEA_SPREADING, SK_ROLE_SEA_COMPONENTS, SK_ROLE_SEA_SEED,
    SK_ROLE_SEA_DURATION, SK_ROLE_MAX_STEP, SK_ROLE_WAVE_ELEVATION, SK_ROLE_SEA_RAMP_TIME,
    SK_ROLE_COUNT
};

/* A CasADi-generated function (casadi_int = long long, casadi_real = double). */
typedef struct {
    int (*eval)(const double **arg, double **res, long long *iw, double *w, int mem);
    int (*work)(long long *sz_arg, long long *sz_res, long long *sz_iw, long long *sz_w);
    const long long *(*sparsity_out)(long long i);
} sk_function;

typedef struct {
    const char *model_name;
    const char *token;           /* FMI2 guid / FMI3 instantiationToken */
    int nx, nu, np, ny, nr, nvalues;
    int nvars;
    const sk_var *vars;
    int role[SK_ROLE_COUNT];
    int excitation_offset[6];    /* excitation.force.x/y/z, moment.k/m/n in v, or -1 */
    int npoints;                 /* named points with an internal wave.elevation.<point> */
    const int *point_offset;     /* (npoints,) slot of wave.elevation.<point> */
    const double *point_xy;      /* (npoints, 2) x, y of the point, m */
    /* excitation table: complex force per unit wave amplitude, index ((s*nh + h)*nw + w)*6 + j */
    int nw, nh, ns;
    const double *omega;         /* (nw,) rad/s */
    const double *heading_deg;   /* (nh,) deg */
    const double *speed;         /* (ns,) m/s */
    const double *exc_re, *exc_im;
    double g, depth;             /* m/s^2; water depth m (HUGE_VAL = deep) */
    sk_function ode, jac_x, out;
    /* The model is affine in the state (ode_jac_x independent of x, and of every input but
     * ship.speed, whose changes refresh the Newton matrix) when the parameters
     * p[affine_zero[i]], i < naffine_zero, are all 0; naffine_zero = 0: always, -1: never.
     * Found exactly from the CasADi expression by build_fmu/codegen.py; used by the
     * integrator to accept one Newton iteration with the exact matrix (sk_integrator.h). */
    int naffine_zero;
    const int *affine_zero;
    /* Event counters and peaks (fmu_src/sk_events.h), nev_flags = 0: none. codegen.py sets
     * these by designated initializers (.events = ...): append any new field after them and
     * initialise it by name too. events(x, u, p) gives the nev_flags flags (0/1) then the
     * ungated peak quantities; events_gated(x, u, p) the gated ones, evaluated only at a
     * sample where their gate flag is 1. */
    sk_function events, events_gated;
    int nev_flags, nev_peaks;
    const int *ev_count_offset;  /* (nev_flags) slot of event.<name>.count */
    const int *ev_prev_offset;   /* (nev_flags) slot of the flag at the last sample */
    const int *ev_peak_offset;   /* (nev_peaks) slot of the peak */
    const int *ev_peak_gate;     /* (nev_peaks) index of the gating flag, -1: none */
    const int *ev_peak_row;      /* (nev_peaks) row in events (ungated) or events_gated */
    int ev_block, ev_nblock;     /* first slot and size of the block holding all of these */
    /* The nonlinear model's sea at its stations (fmu_src/sk_station_waves.h): the internal
     * inputs wave.station.* are one block of station_nbasis + 2 + station_n (3 + 5 nbasis)
     * values at station_offset (-1: none; hidden, not FMU variables), filled once per stage
     * time by stations_fill (NULL: none) from the sea's components; stations_release frees
     * the instance's *state.  Set by designated initializers (codegen.py). */
    int station_offset, station_n, station_nbasis;
    const double *station_x;     /* (station_n) x of the stations, m */
    void (*stations_fill)(void **state, const void *model, int n, const double *amp,
                          const double *omega, const double *heading_deg, const double *phase,
                          const double *k, double t, double travel, double speed,
                          double scale, double *v);
    void (*stations_release)(void **state);
    /* The Co-Simulation integrator (sk_integrator.h), chosen per model at build time from
     * model.info["integrator"] by codegen.py (designated initializer): SK_INT_SDIRK2 (the
     * default, 0), SK_INT_ROS2 or SK_INT_LAM3 (one evaluation a step; ROS2 starts it). */
    int integrator;
    /* ROS2 and LAM3 models only (codegen.py, designated initializers): out_ode(x, u, p) ->
     * (y, xdot), the outputs and the derivatives in one CasADi function (common
     * subexpressions shared: about the cost of out alone, since the outputs hold the
     * accelerations), {0, 0, 0}: none. The runtime evaluates it for the outputs and at every
     * ROS2 first stage and LAM3 step, so the outputs at a communication point and the next
     * step's first evaluation are one. w_max_age: steps ROS2 and LAM3 keep their W
     * (model.info["w_max_age"], default 20; 0: that default). */
    sk_function out_ode;
    int w_max_age;
    /* out_ode specialised to the input at value offset zero_input being 0 (codegen.py,
     * SymbolicModel.zero_input_variant: the nonlinear model without its regular-wave terms,
     * the same values), evaluated instead of out_ode while that input is 0; {0, 0, 0} and -1:
     * none. */
    sk_function out_ode_zero;
    int zero_input;
    /* events_y(y) -> the rows of events then those of events_gated, from the outputs y
     * (codegen.py; the same expressions of the same outputs): the out_ode models' Co-
     * Simulation samples the events at a communication point from the outputs it computes
     * there anyway, instead of evaluating events; {0, 0, 0}: none. */
    sk_function events_y;
} sk_model;

enum { SK_INT_SDIRK2 = 0, SK_INT_ROS2 = 1, SK_INT_LAM3 = 2 };

extern const sk_model SK_MODEL;  /* defined in the generated model_data.c (const) */

#endif
