/* sk_instance.c -- the FMI-version-independent instance (see sk_instance.h). */
#include "sk_instance.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sk_events.h"
#ifdef SK_HAVE_WAVES
#include "sk_waves.h"
#endif

#define SK_STATE_MAGIC 0x534b5331u   /* "SKS1" */
#define SK_MAX_COMPONENTS 100000
#define SK_MAX_HALVINGS 10       /* a failed substep is retried in halves, this deep */
#define SK_MAX_SUBSTEPS 1e6      /* substeps in one doStep: a step needing more is refused (Error), so one call
                                 * stays bounded (~1 s at 81 states here) */

/* offsets of the value-array slices */
#define OFF_X(m) 0
#define OFF_DX(m) ((m)->nx)
#define OFF_U(m) (2 * (m)->nx)
#define OFF_P(m) (2 * (m)->nx + (m)->nu)
#define OFF_Y(m) (2 * (m)->nx + (m)->nu + (m)->np)

static const char *TYPE_NAME[3] = {"Real", "Integer", "Boolean"};

void sk_log(sk_instance *s, int status, const char *category, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    if (!s || !s->log) return;
    if (!s->logging_on && status == SK_OK) return;   /* errors and warnings always go out */
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    s->log(s->log_env, status, category, msg);
}

static const char *category_of(int status)
{
    return status >= SK_ERROR ? "logStatusError"
         : status == SK_DISCARD ? "logStatusDiscard"
         : status == SK_WARNING ? "logStatusWarning" : "logAll";
}

int sk_fail(sk_instance *s, int status)
{
    if (status >= SK_ERROR) s->state = SK_S_ERROR;
    return status;
}

static int error(sk_instance *s, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (s->log) s->log(s->log_env, SK_ERROR, category_of(SK_ERROR), msg);
    return sk_fail(s, SK_ERROR);
}

static const char *state_name(int state)
{
    switch (state) {
    case SK_S_INSTANTIATED: return "Instantiated";
    case SK_S_INIT: return "InitializationMode";
    case SK_S_STEP: return "StepMode";
    case SK_S_EVENT: return "EventMode";
    case SK_S_CONT: return "ContinuousTimeMode";
    case SK_S_TERMINATED: return "Terminated";
    default: return "Error";
    }
}

int sk_allowed(sk_instance *s, const char *fn, int mask)
{
    if (!s) return SK_ERROR;
    if (s->state & mask) return SK_OK;
    if (s->state == SK_S_ERROR) {   /* stay in the error state, say why nothing happens */
        sk_log(s, SK_ERROR, "logStatusError", "%s: not allowed, the instance is in the Error state",
               fn);
        return SK_ERROR;
    }
    return error(s, "%s: called out of order (instance is in state %s)", fn, state_name(s->state));
}

static void set_starts(sk_instance *s)
{
    const sk_model *m = s->m;
    memcpy(s->v, s->start_v, (size_t)m->nvalues * sizeof(double));
    s->time = 0.0;
    s->t0 = 0.0;
    s->travel_ref = 0.0;
    s->travel_t = 0.0;
    s->dirty = 1;
    s->fill_valid = 0;
    s->sea.cache_valid = 0;
    s->sea.reg_valid = 0;
    s->sea.ph_valid = s->sea.rot_valid = s->sea.an_valid = 0;
    sk_sdirk_invalidate(&s->sdirk);
}

static void free_components(sk_sea *sea)
{
    free(sea->amp); free(sea->omega); free(sea->heading_deg); free(sea->phase); free(sea->k);
    free(sea->xre); free(sea->xim); free(sea->kc); free(sea->pc); free(sea->ps);
    free(sea->cq); free(sea->sq); free(sea->cw); free(sea->sw); free(sea->rc); free(sea->rs);
    memset(sea, 0, sizeof *sea);
}

static int alloc_components(sk_sea *sea, int n, int npoints)
{
    size_t nn = (size_t)(n > 0 ? n : 1), np = (size_t)(npoints > 0 ? npoints : 1);
    free_components(sea);
    sea->amp = calloc(nn, sizeof(double));
    sea->omega = calloc(nn, sizeof(double));
    sea->heading_deg = calloc(nn, sizeof(double));
    sea->phase = calloc(nn, sizeof(double));
    sea->k = calloc(nn, sizeof(double));
    sea->xre = calloc(6 * nn, sizeof(double));
    sea->xim = calloc(6 * nn, sizeof(double));
    sea->kc = calloc(nn, sizeof(double));
    sea->pc = calloc(np * nn, sizeof(double));
    sea->ps = calloc(np * nn, sizeof(double));
    sea->cq = calloc(nn, sizeof(double));
    sea->sq = calloc(nn, sizeof(double));
    sea->cw = calloc(nn, sizeof(double));
    sea->sw = calloc(nn, sizeof(double));
    sea->rc = calloc(nn, sizeof(double));
    sea->rs = calloc(nn, sizeof(double));
    if (!sea->amp || !sea->omega || !sea->heading_deg || !sea->phase || !sea->k || !sea->xre
        || !sea->xim || !sea->kc || !sea->pc || !sea->ps || !sea->cq || !sea->sq || !sea->cw
        || !sea->sw || !sea->rc || !sea->rs) {
        free_components(sea);
        return -1;
    }
    sea->n = n;
    return 0;
}

static void grow(long long *have, long long want) { if (want > *have) *have = want; }

sk_instance *sk_new(const sk_model *m, const char *name, int is_cs, sk_log_fn log, void *env,
                    int logging_on)
{
    sk_instance *s = calloc(1, sizeof *s);
    long long na = 0, nr = 0, ni = 0, nw = 0, a, r, i, w;
    const sk_function *fns[8];
    int k;
    size_t nx = (size_t)(m->nx > 0 ? m->nx : 1);
    if (!s) return NULL;
    s->m = m;
    s->is_cs = is_cs;
    s->log = log;
    s->log_env = env;
    s->logging_on = logging_on;
    s->state = SK_S_INSTANTIATED;
    s->name = malloc(strlen(name ? name : "") + 1);
    s->v = calloc((size_t)m->nvalues, sizeof(double));
    s->start_v = calloc((size_t)m->nvalues, sizeof(double));
    s->jac_buf = calloc(nx * nx, sizeof(double));
    s->xdot_buf = calloc(nx, sizeof(double));
    fns[0] = &m->ode; fns[1] = &m->jac_x; fns[2] = &m->out;
    fns[3] = &m->events; fns[4] = &m->events_gated;    /* event counters: {0} when none */
    fns[5] = &m->out_ode;                              /* ROS2, LAM3: {0} when none */
    fns[6] = &m->out_ode_zero;                         /* {0} when none */
    fns[7] = &m->events_y;                             /* {0} when none */
    for (k = 0; k < 8; k++) {
        if (!fns[k]->work) continue;
        a = r = i = w = 0;
        fns[k]->work(&a, &r, &i, &w);
        grow(&na, a); grow(&nr, r); grow(&ni, i); grow(&nw, w);
    }
    s->arg = calloc((size_t)(na > 0 ? na : 1), sizeof(double *));
    s->res = calloc((size_t)(nr > 0 ? nr : 1), sizeof(double *));
    s->iw = calloc((size_t)(ni > 0 ? ni : 1), sizeof(long long));
    s->w = calloc((size_t)(nw > 0 ? nw : 1), sizeof(double));
    if (!s->name || !s->v || !s->start_v || !s->jac_buf || !s->xdot_buf || !s->arg || !s->res
        || !s->iw || !s->w || sk_sdirk_init(&s->sdirk, m->nx)) {
        sk_free(s);
        return NULL;
    }
    strcpy(s->name, name ? name : "");
    /* one Newton iteration per stage when the model is affine (see sk_model.h) */
    sk_sdirk_set_affine(&s->sdirk, m->naffine_zero, m->affine_zero, s->v + OFF_P(m));
    if (m->w_max_age > 0) s->sdirk.w_max_age = m->w_max_age;   /* else sk_sdirk_init's 20 */
    for (k = 0; k < m->nvars; k++) s->start_v[m->vars[k].offset] = m->vars[k].start;
    set_starts(s);
    return s;
}

void sk_free(sk_instance *s)
{
    if (!s) return;
    free(s->name); free(s->v); free(s->start_v); free(s->jac_buf); free(s->xdot_buf);
    free((void *)s->arg); free(s->res); free(s->iw); free(s->w);
    sk_sdirk_free(&s->sdirk);
    free_components(&s->sea);
    if (s->m->stations_release) s->m->stations_release(&s->stations);
    free(s);
}

int sk_reset(sk_instance *s)
{
    free_components(&s->sea);
    set_starts(s);
    s->state = SK_S_INSTANTIATED;
    return SK_OK;
}

const sk_var *sk_find(const sk_model *m, unsigned int vr)
{
    int lo = 0, hi = m->nvars - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (m->vars[mid].vr == vr) return &m->vars[mid];
        if (m->vars[mid].vr < vr) lo = mid + 1; else hi = mid - 1;
    }
    return NULL;
}

static double role(const sk_instance *s, int r, double dflt)
{
    return s->m->role[r] >= 0 ? s->v[s->m->role[r]] : dflt;
}

static double travel_at(const sk_instance *s, double t)
{
    return s->travel_ref + role(s, SK_ROLE_SHIP_SPEED, 0.0) * (t - s->travel_t);
}

/* The start-up ramp of the wave excitation: r = 0.5 (1 - cos(pi tau / T)) for 0 <= tau < T,
 * tau = t - t0 the time since the start of the experiment, 1 after (and for T = 0), 0 before.
 * Written as 0.5 + 0.5 sin(pi (tau / T - 1/2)), the same function, so that r(T/2) = 1/2,
 * r(0) = 0 and r(T) = 1 exactly. Mirrors excitation_ramp in seakeep_model/motion/timedomain.py. */
double sk_excitation_ramp(const sk_instance *s, double t)
{
    double T = role(s, SK_ROLE_SEA_RAMP_TIME, 0.0), tau = t - s->t0;
    if (!(T > 0.0) || tau >= T) return 1.0;
    if (tau <= 0.0) return 0.0;
    return 0.5 + 0.5 * sin(3.14159265358979323846 * (tau / T - 0.5));
}

/* The wave runtime's internal inputs at time t. They depend only on t and on the inputs and
 * parameters, so they are kept until t changes or anything is set (the Newton iterations of
 * one stage, and the Jacobian at the start of a step, reuse them: same values, less work). */
static void fill(sk_instance *s, double t)
{
    double r;
    int j;
    if (s->fill_valid && s->fill_t == t) return;
    s->n_fill++;
    sk_sea_fill(s->m, &s->sea, t, travel_at(s, t), s->v);
    /* the force only: wave.elevation and wave.elevation.<point> stay the sea's own */
    r = sk_excitation_ramp(s, t);
    if (r != 1.0)
        for (j = 0; j < 6; j++)
            if (s->m->excitation_offset[j] >= 0) s->v[s->m->excitation_offset[j]] *= r;
    if (s->m->stations_fill)   /* the nonlinear model's sea at its stations, ramped too */
        s->m->stations_fill(&s->stations, s->m, s->sea.n, s->sea.amp, s->sea.omega,
                            s->sea.heading_deg, s->sea.phase, s->sea.k, t, travel_at(s, t),
                            role(s, SK_ROLE_SHIP_SPEED, 0.0), r, s->v);
    s->fill_t = t;
    s->fill_valid = 1;
}

/* ---- the model functions ------------------------------------------------------------ */

static int call(sk_instance *s, const sk_function *f, const double *x, double *out)
{
    const sk_model *m = s->m;
    s->arg[0] = x;
    s->arg[1] = s->v + OFF_U(m);
    s->arg[2] = s->v + OFF_P(m);
    s->res[0] = out;
    return f->eval(s->arg, s->res, s->iw, s->w, 0);
}

/* out_ode (sk_model.h) at x and the present u, p: the outputs into y, xdot into dx; its
 * variant out_ode_zero while the input zero_input is 0 (the same values, less work) */
static int call_out_ode(sk_instance *s, const double *x, double *y, double *dx)
{
    const sk_model *m = s->m;
    const sk_function *f = m->out_ode_zero.eval && s->v[m->zero_input] == 0.0
                           ? &m->out_ode_zero : &m->out_ode;
    s->n_out_ode++;
    if (f != &m->out_ode) s->n_out_ode_zero++;
    s->arg[0] = x;
    s->arg[1] = s->v + OFF_U(m);
    s->arg[2] = s->v + OFF_P(m);
    s->res[0] = y;
    s->res[1] = dx;
    return f->eval(s->arg, s->res, s->iw, s->w, 0);
}

static int all_finite(const double *a, int n)
{
    int i;
    for (i = 0; i < n; i++) if (!isfinite(a[i])) return 0;
    return 1;
}

/* internals and outputs at the current (time, x, u, p); s->dirty: 1 all stale, 2 outputs
 * current but not the derivatives (evaluated only when asked for: a co-simulation step
 * needs the outputs, and the derivatives cost one more evaluation of the model), 0 none.
 * A model with out_ode (ROS2) gets both from it at once (dirty 0, or 2 if the derivatives
 * are not finite: update() then evaluates and reports them), the derivatives being what the
 * next ROS2 step's first stage needs at this point (rhs_first_cb). */
static int update_outputs(sk_instance *s)
{
    const sk_model *m = s->m;
    int rc;
    if (s->dirty != 1) return SK_OK;
    fill(s, s->time);
    if (m->out_ode.eval) {
        rc = call_out_ode(s, s->v + OFF_X(m), s->v + OFF_Y(m), s->v + OFF_DX(m));
    } else {
        s->n_out++;
        rc = call(s, &m->out, s->v, s->v + OFF_Y(m));
    }
    if (rc) return error(s, "model evaluation failed at t = %g s", s->time);
    if (!all_finite(s->v + OFF_Y(m), m->ny))
        return error(s, "model evaluation gave NaN or Inf at t = %g s", s->time);
    s->dirty = m->out_ode.eval && all_finite(s->v + OFF_DX(m), m->nx) ? 0 : 2;
    return SK_OK;
}

/* internals, derivatives and outputs at the current (time, x, u, p) */
static int update(sk_instance *s)
{
    const sk_model *m = s->m;
    int st;
    if (!s->dirty) return SK_OK;
    st = update_outputs(s);
    if (st != SK_OK || !s->dirty) return st;   /* out_ode: the derivatives too */
    fill(s, s->time);
    s->n_ode++;
    if (call(s, &m->ode, s->v + OFF_X(m), s->v + OFF_DX(m)))
        return error(s, "model evaluation failed at t = %g s", s->time);
    if (!all_finite(s->v + OFF_DX(m), m->nx))
        return error(s, "model evaluation gave NaN or Inf at t = %g s", s->time);
    s->dirty = 0;
    return SK_OK;
}

static int rhs_cb(void *ctx, double t, const double *x, double *f)
{
    sk_instance *s = ctx;
    fill(s, t);
    s->n_ode++;
    return call(s, &s->m->ode, x, f);
}

/* ROS2's first stage f(t, x), x the instance's state (sk_ros2_step passes that pointer).
 * With out_ode (sk_model.h) it is ALWAYS out_ode's xdot: taken from the cache when the
 * instance's outputs and derivatives are current at this very point (dirty 0 at t = time:
 * the outputs after the previous doStep, nothing set since), else evaluated, its outputs
 * kept for the current point when it is one.  So a step's result does not depend on whether
 * the outputs were asked for, bit for bit: no xdot of ode is mixed with one of out_ode. */
static int rhs_first_cb(void *ctx, double t, const double *x, double *f)
{
    sk_instance *s = ctx;
    const sk_model *m = s->m;
    int here = t == s->time && x == s->v + OFF_X(m);
    if (!m->out_ode.eval) return rhs_cb(ctx, t, x, f);
    if (here && s->dirty == 0) {
        memcpy(f, s->v + OFF_DX(m), (size_t)m->nx * sizeof(double));
        s->n_cached_stage++;
        return 0;
    }
    fill(s, t);
    if (call_out_ode(s, x, s->v + OFF_Y(m), f)) { s->dirty = 1; return 1; }
    if (here && all_finite(s->v + OFF_Y(m), m->ny) && all_finite(f, m->nx)) {
        memcpy(s->v + OFF_DX(m), f, (size_t)m->nx * sizeof(double));
        s->dirty = 0;
    } else {
        s->dirty = 1;      /* y holds the outputs of another point (a substep's start) */
    }
    return 0;
}

static int jac_cb(void *ctx, double t, const double *x, double *J)
{
    sk_instance *s = ctx;
    const sk_model *m = s->m;
    const long long *sp = m->jac_x.sparsity_out(0);
    int n = m->nx, c, k;
    fill(s, t);
    if (call(s, &m->jac_x, x, s->jac_buf)) return 1;
    memset(J, 0, (size_t)n * (size_t)n * sizeof(double));
    if (sp[2] == 1 && sp[0] * sp[1] > 1) {          /* CasADi's dense flag */
        for (c = 0; c < n; c++)
            for (k = 0; k < n; k++) J[k * n + c] = s->jac_buf[c * n + k];
    } else {                                          /* compressed column storage */
        const long long *colind = sp + 2, *row = sp + 3 + sp[1];
        for (c = 0; c < n; c++)
            for (k = (int)colind[c]; k < (int)colind[c + 1]; k++)
                J[row[k] * n + c] = s->jac_buf[k];
    }
    return 0;
}

/* Sample the event counters and peaks (sk_events.h) at time t and the current x, u, p. */
static int sample_events(sk_instance *s, double t, int first)
{
    if (s->m->nev_flags <= 0) return SK_OK;
    fill(s, t);
    if (sk_events_sample(s, first))
        return error(s, "event evaluation failed at t = %g s", t);
    return SK_OK;
}

int sk_events_update(sk_instance *s)
{
    return sample_events(s, s->time, 0);
}

/* ---- get / set ------------------------------------------------------------------------ */

int sk_get(sk_instance *s, const char *fn, unsigned int vr, int type, double *value)
{
    const sk_var *var = sk_find(s->m, vr);
    int st;
    if (!var) return error(s, "%s: unknown value reference %u", fn, vr);
    if (var->type != type)
        return error(s, "%s: variable '%s' (value reference %u) is %s, not %s", fn, var->name,
                     vr, TYPE_NAME[var->type], TYPE_NAME[type]);
    if (s->state != SK_S_INSTANTIATED && s->state != SK_S_ERROR) {
        st = var->local == SK_L_DERIVATIVE ? update(s) : update_outputs(s);
        if (st != SK_OK) return st;
    }
    *value = s->v[var->offset];
    return SK_OK;
}

/* checks for the runtime's own variables beyond their min/max */
static int check_role(sk_instance *s, const char *fn, const sk_var *var, double value)
{
    const sk_model *m = s->m;
    if (var->offset == m->role[SK_ROLE_SEA_TP] && !(value > 0.0))
        return error(s, "%s: variable '%s': peak period %g s must be > 0", fn, var->name, value);
    if (var->offset == m->role[SK_ROLE_MAX_STEP] && !(value > 0.0))
        return error(s, "%s: variable '%s': %g s must be > 0", fn, var->name, value);
    return SK_OK;
}

int sk_set(sk_instance *s, const char *fn, unsigned int vr, int type, double value)
{
    const sk_model *m = s->m;
    const sk_var *var = sk_find(m, vr);
    int ok_states;
    if (!var) return error(s, "%s: unknown value reference %u", fn, vr);
    if (var->type != type)
        return error(s, "%s: variable '%s' (value reference %u) is %s, not %s", fn, var->name,
                     vr, TYPE_NAME[var->type], TYPE_NAME[type]);
    if (var->causality == SK_C_INPUT)
        ok_states = SK_S_INSTANTIATED | SK_S_INIT | SK_S_STEP | SK_S_EVENT | SK_S_CONT;
    else if (var->causality == SK_C_PARAMETER && var->variability == SK_V_TUNABLE)
        ok_states = SK_S_INSTANTIATED | SK_S_INIT | SK_S_STEP | SK_S_EVENT;
    else if (var->causality == SK_C_PARAMETER || var->local == SK_L_STATE)
        ok_states = SK_S_INSTANTIATED | SK_S_INIT;
    else
        return error(s, "%s: variable '%s' (value reference %u) is computed by the FMU and "
                     "cannot be set", fn, var->name, vr);
    if (!(s->state & ok_states)) {
        if (s->state == SK_S_ERROR) return sk_allowed(s, fn, 0);
        return error(s, "%s: variable '%s' cannot be set in state %s (%s)", fn, var->name,
                     state_name(s->state),
                     var->causality != SK_C_PARAMETER ? "a start value"
                     : var->variability == SK_V_TUNABLE ? "a tunable parameter: not in "
                       "continuous-time mode" : "a fixed parameter");
    }
    if (!isfinite(value))
        return error(s, "%s: variable '%s': value %g is not finite", fn, var->name, value);
    if (value < var->min)
        return error(s, "%s: variable '%s': value %g is below its minimum %g", fn, var->name,
                     value, var->min);
    if (value > var->max)
        return error(s, "%s: variable '%s': value %g is above its maximum %g", fn, var->name,
                     value, var->max);
    if (check_role(s, fn, var, value) != SK_OK) return SK_ERROR;
    /* the value it has, bit for bit (importers set every input before every step): nothing
     * changes, so the outputs, the wave fill and the integrator's history stay valid */
    if (memcmp(&value, &s->v[var->offset], sizeof value) == 0) return SK_OK;
    if (var->offset == m->role[SK_ROLE_SHIP_SPEED] && value != s->v[var->offset]) {
        s->travel_ref = travel_at(s, s->time);   /* speed changes: rebase the travel */
        s->travel_t = s->time;
        sk_sdirk_invalidate(&s->sdirk);          /* the Jacobian depends on the speed */
    }
    if (var->causality == SK_C_PARAMETER && value != s->v[var->offset])
        sk_sdirk_invalidate(&s->sdirk);          /* ... and on the parameters */
    if (var->causality == SK_C_INPUT && value != s->v[var->offset])
        sk_sdirk_forget_history(&s->sdirk);      /* LAM3's f_{n-1}, f_{n-2}: old inputs */
    s->v[var->offset] = value;
    s->dirty = 1;
    s->fill_valid = 0;
    return SK_OK;
}

/* ---- initialization ------------------------------------------------------------------- */

int sk_enter_init(sk_instance *s, double start_time)
{
    s->time = start_time;
    s->t0 = start_time;
    s->travel_ref = 0.0;
    s->travel_t = start_time;
    s->state = SK_S_INIT;
    s->dirty = 1;
    s->fill_valid = 0;
    sk_sdirk_invalidate(&s->sdirk);
    return SK_OK;
}

static int synthesize_sea(sk_instance *s)
{
    const sk_model *m = s->m;
    double spectrum = role(s, SK_ROLE_SEA_SPECTRUM, 0.0);
    double hs = role(s, SK_ROLE_SEA_HS, 0.0);
    int n = (int)role(s, SK_ROLE_SEA_COMPONENTS, 0.0);
#ifdef SK_HAVE_WAVES
    int rc;
#endif
    free_components(&s->sea);
    if (spectrum == 0.0 || hs == 0.0) return SK_OK;
    if (n < 1 || n > SK_MAX_COMPONENTS)
        return error(s, "fmiExitInitializationMode: variable 'sea.components': %d, expected 1 to %d",
                     n, SK_MAX_COMPONENTS);
#ifdef SK_HAVE_WAVES
    if (alloc_components(&s->sea, n, s->m->npoints))
        return error(s, "fmiExitInitializationMode: out of memory for %d wave components", n);
    rc = sk_waves_synthesize((int)spectrum, hs, role(s, SK_ROLE_SEA_TP, 10.0),
                             role(s, SK_ROLE_SEA_GAMMA, 3.3),
                             role(s, SK_ROLE_SEA_DIRECTION, 180.0),
                             role(s, SK_ROLE_SEA_SPREADING, 0.0), n,
                             (uint64_t)(int64_t)role(s, SK_ROLE_SEA_SEED, 1.0),
                             10800.0, m->depth, m->g,
                             s->sea.amp, s->sea.omega, s->sea.heading_deg, s->sea.phase,
                             s->sea.k);
    if (rc != SK_WAVES_OK) {
        free_components(&s->sea);
        return error(s, "fmiExitInitializationMode: irregular sea (sea.spectrum = %g): %s",
                     spectrum, sk_waves_error_message(rc));
    }
    return SK_OK;
#else
    (void)m;
    (void)alloc_components;
    return error(s, "fmiExitInitializationMode: variable 'sea.spectrum' = %g: irregular seas "
                 "are not in this build (fmu_src/sk_waves.c missing); use 0 and the regular "
                 "wave inputs", spectrum);
#endif
}

int sk_exit_init(sk_instance *s)
{
    int st = synthesize_sea(s);
    if (st != SK_OK) return st;
    s->dirty = 1;
    s->fill_valid = 0;
    sk_sdirk_invalidate(&s->sdirk);
    st = update(s);
    if (st != SK_OK) return st;
    st = sample_events(s, s->time, 1);
    if (st != SK_OK) return st;
    s->state = s->is_cs ? SK_S_STEP : SK_S_EVENT;
    return SK_OK;
}

/* ---- Model Exchange ------------------------------------------------------------------- */

int sk_set_time(sk_instance *s, double t)
{
    if (!isfinite(t)) return error(s, "fmiSetTime: time %g is not finite", t);
    s->time = t;
    s->dirty = 1;
    return SK_OK;
}

static const char *name_at(const sk_model *m, int offset)
{
    int k;
    for (k = 0; k < m->nvars; k++) if (m->vars[k].offset == offset) return m->vars[k].name;
    return "?";
}

int sk_set_states(sk_instance *s, const double *x, size_t nx)
{
    size_t i;
    if (nx != (size_t)s->m->nx)
        return error(s, "fmiSetContinuousStates: nx = %lu, the model has %d states",
                     (unsigned long)nx, s->m->nx);
    for (i = 0; i < nx; i++)
        if (!isfinite(x[i]))
            return error(s, "fmiSetContinuousStates: state '%s' is not finite (%g)",
                         name_at(s->m, (int)i), x[i]);
    memcpy(s->v + OFF_X(s->m), x, nx * sizeof(double));
    s->dirty = 1;
    return SK_OK;
}

int sk_get_states(sk_instance *s, double *x, size_t nx)
{
    if (nx != (size_t)s->m->nx)
        return error(s, "fmiGetContinuousStates: nx = %lu, the model has %d states",
                     (unsigned long)nx, s->m->nx);
    memcpy(x, s->v + OFF_X(s->m), nx * sizeof(double));
    return SK_OK;
}

int sk_get_derivatives(sk_instance *s, double *dx, size_t nx)
{
    int st;
    if (nx != (size_t)s->m->nx)
        return error(s, "fmiGetDerivatives: nx = %lu, the model has %d states",
                     (unsigned long)nx, s->m->nx);
    st = update(s);
    if (st != SK_OK) return st;
    memcpy(dx, s->v + OFF_DX(s->m), nx * sizeof(double));
    return SK_OK;
}

/* ---- Co-Simulation -------------------------------------------------------------------- */

/* One substep from ti to tend = ti + sub (up to rounding: the grid time of sk_do_step, so
 * that the next substep starts at the same time, bit for bit) with the model's integrator:
 * the wave runtime told the stage times, the event flags sampled once accepted.  0, the
 * integrator's code (1 Newton, 2 model evaluation failed, 3 singular matrix, 4 model gave
 * NaN or Inf; the state is then unchanged) or -1 (event evaluation failed, logged as an
 * Error).  SDIRK2's stages are at ti + gamma sub and ti + sub; ROS2's at ti and tend, and
 * the fill at ti is normally the one of the previous substep's end, kept by fill(). */
static int advance(sk_instance *s, double ti, double sub, double tend)
{
    int rc, ros2 = s->m->integrator != SK_INT_SDIRK2;   /* ROS2 or LAM3 */
    double te;
    if (s->sea.n > 0) {      /* the wave runtime may share work between the two stages */
        double ts[2];
        if (ros2) { ts[0] = ti; ts[1] = tend; } else sk_sdirk_stage_times(ti, sub, ts);
        sk_sea_announce_step(&s->sea, ts[0], travel_at(s, ts[0]), ts[1], travel_at(s, ts[1]),
                             ros2 ? sub : sk_sdirk_stage_interval(sub),
                             role(s, SK_ROLE_SHIP_SPEED, 0.0));
    }
    if (s->m->integrator == SK_INT_LAM3) {
        rc = sk_lam3_step(&s->sdirk, rhs_first_cb, rhs_cb, jac_cb, s, ti, sub, tend,
                           s->v + OFF_X(s->m));
        te = tend;
    } else if (ros2) {
        rc = sk_ros2_step(&s->sdirk, rhs_first_cb, rhs_cb, jac_cb, s, ti, sub, tend,
                          s->v + OFF_X(s->m));
        te = tend;
    } else {
        double ts[2];
        rc = sk_sdirk_step(&s->sdirk, rhs_cb, jac_cb, s, ti, sub, s->v + OFF_X(s->m));
        sk_sdirk_stage_times(ti, sub, ts);
        te = ts[1];
    }
    if (!rc) s->dirty = 1;   /* the state moved: the outputs and derivatives are stale */
    if (!rc && s->m->nev_flags > 0) {   /* an accepted substep: sample the event flags */
        if (te == s->step_end && s->m->events_y.eval)
            s->events_pending = 1;      /* from the outputs there (sk_do_step) */
        else if (sample_events(s, te, 0) != SK_OK)
            return -1;
    }
    return rc;
}

/* A substep that fails is retried as two halves (the Newton matrix is refreshed for the new
 * step size), recursively down to SK_MAX_HALVINGS halvings: a step that a transient or a
 * non-smooth point of the model makes too large is taken in smaller pieces instead of being
 * discarded.  On failure *failed_at and *smallest tell where and with which substep. */
static int advance_split(sk_instance *s, double ti, double sub, double tend, int depth,
                         double *failed_at, double *smallest)
{
    double mid = ti + 0.5 * sub;
    int rc = advance(s, ti, sub, tend);
    if (rc <= 0) return rc;
    if (sub < *smallest) *smallest = sub;
    *failed_at = ti;
    if (depth >= SK_MAX_HALVINGS) return rc;
    rc = advance_split(s, ti, 0.5 * sub, mid, depth + 1, failed_at, smallest);
    if (rc) return rc;
    return advance_split(s, mid, 0.5 * sub, tend, depth + 1, failed_at, smallest);
}

/* the model's Co-Simulation integrator, for messages */
static const char *integrator_name(const sk_model *m)
{
    return m->integrator == SK_INT_ROS2 ? "ROS2" : m->integrator == SK_INT_LAM3 ? "LAM3"
           : "SDIRK2";
}

/* what a failed substep's integrator code means (advance) */
static const char *failure_reason(const sk_instance *s, int rc)
{
    switch (rc) {
    case 1: return "Newton iterations did not converge";
    case 3: return s->m->integrator == SK_INT_ROS2 ? "singular ROS2 matrix I - gamma h W"
                   : s->m->integrator == SK_INT_LAM3 ? "singular matrix I - gamma h W (ROS2) "
                   "or I - 5/12 h W (LAM3)" : "singular Newton matrix";
    case 4: return "model evaluation gave NaN or Inf";
    default: return "model evaluation failed";
    }
}

int sk_do_step(sk_instance *s, double t, double h)
{
    const sk_model *m = s->m;
    double max_step = role(s, SK_ROLE_MAX_STEP, 0.01), sub, tt, nd;
    double *x0 = s->xdot_buf;   /* scratch: the state at the start, restored on failure */
    double ev0[SK_EVENTS_MAX];  /* the event counters at the start, restored on failure */
    long n, i;
    int rc;
    if (!isfinite(h) || !(h > 0.0))
        return error(s, "fmiDoStep: communicationStepSize %g s must be > 0", h);
    if (!isfinite(t) || fabs(t - s->time) > 1e-9 * (1.0 + fabs(s->time)))
        return error(s, "fmiDoStep: currentCommunicationPoint %.17g s is not the FMU's time "
                     "%.17g s", t, s->time);
    /* substeps: h / max_step rounded up, with a slack of 1e-6 so that a step that exceeds
     * max_step only by the rounding of t_next - t (importers at large t) is not split */
    nd = ceil(h / max_step * (1.0 - 1e-6));   /* compared as a double: may exceed a long */
    if (nd > SK_MAX_SUBSTEPS)
        return error(s, "fmiDoStep: step %g s needs %.3g substeps of 'solver.max_step' %g s", h,
                     nd, max_step);
    n = nd < 1.0 ? 1 : (long)nd;
    sub = h / (double)n;
    memcpy(x0, s->v + OFF_X(m), (size_t)m->nx * sizeof(double));
    sk_events_save(s, ev0);
    tt = s->time;
    s->step_end = tt + h;
    s->events_pending = 0;
    for (i = 0; i < n; i++) {
        double ti = tt + (double)i * sub, failed_at = ti, smallest = sub;
        double tend = i + 1 == n ? tt + h : tt + (double)(i + 1) * sub;
        rc = advance_split(s, ti, sub, tend, 0, &failed_at, &smallest);
        if (rc) {
            memcpy(s->v + OFF_X(m), x0, (size_t)m->nx * sizeof(double));
            sk_events_restore(s, ev0);
            s->dirty = 1;
            if (rc < 0) return SK_ERROR;   /* the event evaluation failed: logged */
            /* Error, not Discard: the substep was already halved SK_MAX_HALVINGS times, so a
             * master's retry with a smaller communication step cannot help (FMPy's
             * simulate_fmu would retry a Discard forever) */
            return error(s, "fmiDoStep: %s (%s integrator) at t = %.9g s even with substeps "
                         "of %g s (%d halvings of %g s); the state is restored to t = %g s",
                         failure_reason(s, rc), integrator_name(m),
                         failed_at, smallest, SK_MAX_HALVINGS, sub, tt);
        }
    }
    s->time = tt + h;
    s->dirty = 1;
    rc = update_outputs(s);
    if (rc == SK_OK && s->events_pending) {
        /* the last substep's sample: the outputs at its end, just computed (events_y) */
        s->events_pending = 0;
        if (sk_events_sample_y(s, s->v + OFF_Y(m)))
            return error(s, "event evaluation failed at t = %g s", s->time);
    }
    return rc;
}

void sk_log_statistics(sk_instance *s)
{
    const sk_sdirk *q = &s->sdirk;
    sk_log(s, SK_OK, "logAll", "integrator %s: %ld steps, %ld right-hand sides, %ld Jacobians, "
           "%ld factorisations, %ld wave fills, %ld ROS2 starts of LAM3; model evaluations: "
           "%ld out_ode (%ld of them its variant for a zero input), %ld ode, %ld out, %ld "
           "first stages from the out_ode cache; %ld event samples, %ld from the outputs",
           integrator_name(s->m), q->n_steps, q->n_rhs, q->n_jac, q->n_lu, s->n_fill,
           q->n_start, s->n_out_ode, s->n_out_ode_zero, s->n_ode, s->n_out, s->n_cached_stage,
           s->n_ev_samples, s->n_ev_from_y);
}

/* ---- state save / restore ------------------------------------------------------------- */

/* The start time t0 (origin of the excitation ramp) is not in the state: it is the
 * experiment's, set by fmiEnterInitializationMode, so a state restored into an instance of
 * the same experiment ramps the same way. */

typedef struct {
    unsigned int magic;
    int state, nvalues, ncomp;
    double time, travel_ref, travel_t;
} sk_state_header;

static size_t state_bytes(int nvalues, int ncomp)
{
    return sizeof(sk_state_header) + ((size_t)nvalues + 5 * (size_t)ncomp) * sizeof(double);
}

size_t sk_state_size(const sk_instance *s) { return state_bytes(s->m->nvalues, s->sea.n); }

/* Saving or restoring a state also makes the integrator refresh its Newton matrix at the
 * next step (sk_integrator.h: the matrix is reused across steps, so it is history, not in the
 * state): the continuing run and a run restored from the snapshot then take identical steps,
 * bit for bit, even when the Jacobian changes along the trajectory. */
static void save_into(sk_instance *s, char *buf)
{
    sk_state_header h;
    double *d = (double *)(void *)(buf + sizeof h);
    int n = s->sea.n;
    memset(&h, 0, sizeof h);
    h.magic = SK_STATE_MAGIC;
    h.state = s->state;
    h.nvalues = s->m->nvalues;
    h.ncomp = n;
    h.time = s->time;
    h.travel_ref = s->travel_ref;
    h.travel_t = s->travel_t;
    sk_sdirk_invalidate(&s->sdirk);
    memcpy(buf, &h, sizeof h);
    memcpy(d, s->v, (size_t)h.nvalues * sizeof(double));
    d += h.nvalues;
    if (n > 0) {
        memcpy(d, s->sea.amp, (size_t)n * sizeof(double)); d += n;
        memcpy(d, s->sea.omega, (size_t)n * sizeof(double)); d += n;
        memcpy(d, s->sea.heading_deg, (size_t)n * sizeof(double)); d += n;
        memcpy(d, s->sea.phase, (size_t)n * sizeof(double)); d += n;
        memcpy(d, s->sea.k, (size_t)n * sizeof(double));
    }
}

/* a snapshot: its byte size, then the serialized bytes */
void *sk_state_new(sk_instance *s)
{
    size_t size = sk_state_size(s);
    char *block = malloc(sizeof(size_t) + size);
    if (!block) { error(s, "fmiGetFMUstate: out of memory"); return NULL; }
    memcpy(block, &size, sizeof size);
    save_into(s, block + sizeof(size_t));
    return block;
}

void *sk_state_update(sk_instance *s, void *snapshot)
{
    size_t have;
    if (!snapshot) return sk_state_new(s);
    memcpy(&have, snapshot, sizeof have);
    if (have != sk_state_size(s)) {      /* e.g. taken before the sea was synthesised */
        sk_state_free(snapshot);
        return sk_state_new(s);
    }
    save_into(s, (char *)snapshot + sizeof(size_t));
    return snapshot;
}

static int restore_bytes(sk_instance *s, const char *buf, size_t size, const char *fn)
{
    sk_state_header h;
    const double *d;
    int n;
    if (size < sizeof h) return error(s, "%s: state of %lu bytes is too short", fn,
                                      (unsigned long)size);
    memcpy(&h, buf, sizeof h);
    if (h.magic != SK_STATE_MAGIC || h.nvalues != s->m->nvalues || h.ncomp < 0
        || h.ncomp > SK_MAX_COMPONENTS || size != state_bytes(h.nvalues, h.ncomp))
        return error(s, "%s: the state does not belong to this model", fn);
    n = h.ncomp;
    d = (const double *)(const void *)(buf + sizeof h);
    if (n != s->sea.n) {
        if (n == 0) free_components(&s->sea);
        else if (alloc_components(&s->sea, n, s->m->npoints)) return error(s, "%s: out of memory", fn);
    }
    memcpy(s->v, d, (size_t)h.nvalues * sizeof(double));
    d += h.nvalues;
    if (n > 0) {
        memcpy(s->sea.amp, d, (size_t)n * sizeof(double)); d += n;
        memcpy(s->sea.omega, d, (size_t)n * sizeof(double)); d += n;
        memcpy(s->sea.heading_deg, d, (size_t)n * sizeof(double)); d += n;
        memcpy(s->sea.phase, d, (size_t)n * sizeof(double)); d += n;
        memcpy(s->sea.k, d, (size_t)n * sizeof(double));
    }
    s->time = h.time;   /* the FMI mode stays what it is */
    s->travel_ref = h.travel_ref;
    s->travel_t = h.travel_t;
    s->sea.cache_valid = 0;
    s->sea.reg_valid = 0;
    s->sea.ph_valid = s->sea.rot_valid = s->sea.an_valid = 0;
    s->fill_valid = 0;
    s->dirty = 1;
    sk_sdirk_invalidate(&s->sdirk);
    return SK_OK;
}

int sk_state_restore(sk_instance *s, const void *snapshot)
{
    size_t size;
    memcpy(&size, snapshot, sizeof size);
    return restore_bytes(s, (const char *)snapshot + sizeof(size_t), size, "fmiSetFMUstate");
}

void sk_state_free(void *snapshot) { free(snapshot); }

int sk_state_serialize(sk_instance *s, const void *snapshot, char *buf, size_t size)
{
    size_t have;
    memcpy(&have, snapshot, sizeof have);
    if (size != have)
        return error(s, "fmiSerializeFMUstate: buffer of %lu bytes, the state has %lu",
                     (unsigned long)size, (unsigned long)have);
    memcpy(buf, (const char *)snapshot + sizeof(size_t), size);
    return SK_OK;
}

/* Bytes from outside (a corrupted file, another build) must hold a state this instance can
 * be in: time, travel and every value finite (a state is never taken in the Error state, so
 * outputs and derivatives are finite too), Integer and Boolean variables integral within their
 * min/max (an Integer beyond int32 would overflow fmiGetInteger's conversion). Logs why not. */
static int state_values_valid(sk_instance *s, const char *buf, const sk_state_header *h)
{
    const sk_model *m = s->m;
    const char *d = buf + sizeof *h;
    size_t i, n = (size_t)h->nvalues + 5 * (size_t)h->ncomp;
    int k;
    if (!isfinite(h->time) || !isfinite(h->travel_ref) || !isfinite(h->travel_t)) {
        error(s, "fmiDeSerializeFMUstate: the state's time %g s is not finite", h->time);
        return 0;
    }
    for (i = 0; i < n; i++) {
        double x;
        memcpy(&x, d + i * sizeof x, sizeof x);
        if (!isfinite(x)) {
            error(s, "fmiDeSerializeFMUstate: the state holds a non-finite value (%g) for '%s'",
                  x, i < (size_t)h->nvalues ? name_at(m, (int)i) : "a wave component");
            return 0;
        }
    }
    for (k = 0; k < m->nvars; k++) {
        const sk_var *v = &m->vars[k];
        double x;
        if (v->type == SK_T_REAL) continue;
        memcpy(&x, d + (size_t)v->offset * sizeof x, sizeof x);
        if (x != floor(x) || x < v->min || x > v->max || fabs(x) > 2147483647.0) {
            error(s, "fmiDeSerializeFMUstate: the state's value %g of '%s' is not a valid %s",
                  x, v->name, TYPE_NAME[v->type]);
            return 0;
        }
    }
    return 1;
}

void *sk_state_deserialize(sk_instance *s, const char *buf, size_t size)
{
    char *block;
    sk_state_header h;
    if (size < sizeof h) { error(s, "fmiDeSerializeFMUstate: %lu bytes is too short",
                                 (unsigned long)size); return NULL; }
    memcpy(&h, buf, sizeof h);
    if (h.magic != SK_STATE_MAGIC || h.nvalues != s->m->nvalues || h.ncomp < 0
        || h.ncomp > SK_MAX_COMPONENTS || size != state_bytes(h.nvalues, h.ncomp)) {
        error(s, "fmiDeSerializeFMUstate: the bytes are not a state of this model");
        return NULL;
    }
    if (!state_values_valid(s, buf, &h)) return NULL;
    block = malloc(sizeof(size_t) + size);
    if (!block) { error(s, "fmiDeSerializeFMUstate: out of memory"); return NULL; }
    memcpy(block, &size, sizeof size);
    memcpy(block + sizeof(size_t), buf, size);
    return block;
}
