/* sk_derivatives.c -- directional and adjoint derivatives (see sk_derivatives.h). */
#include "sk_derivatives.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sk_excitation.h"

#define OFF_U(m) (2 * (m)->nx)
#define OFF_P(m) (2 * (m)->nx + (m)->nu)
#define OFF_Y(m) (2 * (m)->nx + (m)->nu + (m)->np)

/* what an unknown is: a row of the ode or out Jacobians, or the runtime output */
enum { ROW_ODE = 0, ROW_OUT = 1, ROW_RUNTIME = 2 };

typedef struct {
    const sk_model *m;
    const sk_jacobians *jac;
    sk_instance *s;
    const double **arg;
    double **res;
    long long *iw;
    double *w;
    double *dense;             /* scratch: one function's dense output */
    double *J[6];              /* dense column-major blocks, NULL until needed */
} ctx;

static int fail(sk_instance *s, const char *fn, const char *what, unsigned int vr,
                const char *name, const char *why)
{
    sk_log(s, SK_ERROR, "logStatusError", "%s: %s '%s' (value reference %u) %s", fn, what,
           name, vr, why);
    return sk_fail(s, SK_ERROR);
}

static const sk_function *block_fn(const sk_jacobians *j, int k)
{
    const sk_function *f[6] = {&j->ode_x, &j->ode_u, &j->ode_p, &j->out_x, &j->out_u, &j->out_p};
    return f[k];
}

static void block_shape(const sk_model *m, int k, int *nrow, int *ncol)
{
    int ncols[3] = {m->nx, m->nu, m->np};
    *nrow = k < 3 ? m->nx : m->ny;
    *ncol = ncols[k % 3];
}

/* evaluate Jacobian block k (0-2: ode w.r.t. x, u, p; 3-5: out) into c->J[k] (dense, column
 * major) at the instance's current values */
static int block(ctx *c, int k)
{
    const sk_model *m = c->m;
    const sk_function *f = block_fn(c->jac, k);
    const long long *sp;
    int nrow, ncol, col, i;
    size_t n;
    if (c->J[k]) return 0;
    block_shape(m, k, &nrow, &ncol);
    n = (size_t)nrow * (size_t)ncol;
    c->J[k] = calloc(n > 0 ? n : 1, sizeof(double));
    if (!c->J[k]) return 1;
    if (n == 0) return 0;
    c->arg[0] = c->s->v;
    c->arg[1] = c->s->v + OFF_U(m);
    c->arg[2] = c->s->v + OFF_P(m);
    c->res[0] = c->dense;
    if (f->eval(c->arg, c->res, c->iw, c->w, 0)) return 1;
    sp = f->sparsity_out(0);
    if (sp[2] == 1 && sp[0] * sp[1] > 1) {          /* CasADi's dense flag: column major */
        memcpy(c->J[k], c->dense, n * sizeof(double));
    } else {                                          /* compressed column storage */
        const long long *colind = sp + 2, *row = sp + 3 + sp[1];
        for (col = 0; col < ncol; col++)
            for (i = (int)colind[col]; i < (int)colind[col + 1]; i++)
                c->J[k][(size_t)col * (size_t)nrow + (size_t)row[i]] = c->dense[i];
    }
    return 0;
}

static int is_runtime_input(const sk_model *m, int offset)
{
    return offset == m->role[SK_ROLE_WAVE_AMPLITUDE] || offset == m->role[SK_ROLE_WAVE_OMEGA]
        || offset == m->role[SK_ROLE_WAVE_HEADING] || offset == m->role[SK_ROLE_SHIP_SPEED];
}

/* the slots the wave runtime writes */
static int n_runtime_slots(const sk_model *m) { return 6 + m->npoints + 1; }

static int runtime_slot(const sk_model *m, int q)
{
    if (q < 6) return m->excitation_offset[q];
    if (q < 6 + m->npoints) return m->point_offset[q - 6];
    return m->role[SK_ROLE_WAVE_ELEVATION];
}

/* tangent t (nvalues) of the known at `offset`: the unit vector, plus the central-difference
 * derivative of the wave runtime's slots when the runtime reads that input */
static int tangent(ctx *c, int offset, double *t, double *scratch)
{
    sk_instance *s = c->s;
    const sk_model *m = c->m;
    int q, n = n_runtime_slots(m), speed_off = m->role[SK_ROLE_SHIP_SPEED];
    memset(t, 0, (size_t)m->nvalues * sizeof(double));
    t[offset] = 1.0;
    if (is_runtime_input(m, offset)) {
        double v0 = s->v[offset], h = 1e-6 * (fabs(v0) > 1.0 ? fabs(v0) : 1.0);
        double lo = v0 - h, hi = v0 + h, speed = speed_off >= 0 ? s->v[speed_off] : 0.0;
        /* the travel at the current time does not change with the speed (sk_set rebases it) */
        double travel = s->travel_ref + speed * (s->time - s->travel_t);
        double *fhi = scratch, *flo = scratch + n;
        double *vv = scratch + 2 * n;
        if ((offset == m->role[SK_ROLE_WAVE_AMPLITUDE] || offset == m->role[SK_ROLE_WAVE_OMEGA])
            && lo < 0.0)
            lo = v0;                                  /* one-sided at a lower bound 0 */
        memcpy(vv, s->v, (size_t)m->nvalues * sizeof(double));
        vv[offset] = hi;
        sk_sea_fill(m, &s->sea, s->time, travel, vv);
        for (q = 0; q < n; q++) fhi[q] = runtime_slot(m, q) >= 0 ? vv[runtime_slot(m, q)] : 0.0;
        vv[offset] = lo;
        sk_sea_fill(m, &s->sea, s->time, travel, vv);
        for (q = 0; q < n; q++) flo[q] = runtime_slot(m, q) >= 0 ? vv[runtime_slot(m, q)] : 0.0;
        s->sea.cache_valid = 0;                       /* the caches hold perturbed values */
        s->sea.reg_valid = 0;
        for (q = 0; q < n; q++) {
            int o = runtime_slot(m, q);
            /* slots q < 6 are the excitation, which fill() ramps (sk_excitation_ramp) */
            double r = q < 6 ? sk_excitation_ramp(s, s->time) : 1.0;
            if (o >= 0 && o != offset) t[o] += r * (fhi[q] - flo[q]) / (hi - lo);
        }
    }
    return 0;
}

int sk_partial_derivatives(sk_instance *s, const sk_jacobians *jac, const char *fn,
                           const unsigned int *unknowns, size_t nunknown,
                           const unsigned int *knowns, size_t nknown, const double *seed,
                           double *sens, int adjoint)
{
    const sk_model *m = s->m;
    ctx c;
    long long na = 0, nr = 0, ni = 0, nw = 0, a, r, i, w;
    int *row_kind = NULL, *row_idx = NULL, *col_off = NULL, st = SK_OK, k, nrow, ncol;
    double *G = NULL, *t = NULL, *scratch = NULL, *dx = NULL;
    size_t iu, ik, maxdense = 1;
    memset(&c, 0, sizeof c);
    if ((nunknown > 0 && !unknowns) || (nknown > 0 && !knowns)
        || (nunknown > 0 && nknown > 0 && (!seed || !sens))) {
        sk_log(s, SK_ERROR, "logStatusError", "%s: NULL array argument", fn);
        return sk_fail(s, SK_ERROR);
    }
    if (!jac->ode_x.eval) {
        sk_log(s, SK_ERROR, "logStatusError", "%s: not provided by this FMU (its model's "
               "Jacobians are too large to generate; providesDirectionalDerivative=false)", fn);
        return sk_fail(s, SK_ERROR);
    }
    if (adjoint) { for (ik = 0; ik < nknown; ik++) sens[ik] = 0.0; }
    else { for (iu = 0; iu < nunknown; iu++) sens[iu] = 0.0; }
    if (nunknown == 0 || nknown == 0) return SK_OK;

    row_kind = malloc(nunknown * sizeof(int));
    row_idx = malloc(nunknown * sizeof(int));
    col_off = malloc(nknown * sizeof(int));
    if (!row_kind || !row_idx || !col_off) goto oom;
    for (iu = 0; iu < nunknown; iu++) {
        const sk_var *v = sk_find(m, unknowns[iu]);
        if (!v) { st = fail(s, fn, "unknown", unknowns[iu], "?", "does not exist"); goto done; }
        if (v->local == SK_L_DERIVATIVE && v->offset >= m->nx && v->offset < 2 * m->nx) {
            if (s->is_cs) {
                st = fail(s, fn, "unknown", v->vr, v->name, "is a state derivative: in "
                          "Co-Simulation the unknowns are outputs");
                goto done;
            }
            row_kind[iu] = ROW_ODE;
            row_idx[iu] = v->offset - m->nx;
        } else if (v->causality == SK_C_OUTPUT && v->offset >= OFF_Y(m)
                   && v->offset < OFF_Y(m) + m->ny) {
            row_kind[iu] = ROW_OUT;
            row_idx[iu] = v->offset - OFF_Y(m);
        } else if (v->causality == SK_C_OUTPUT) {
            row_kind[iu] = ROW_RUNTIME;     /* wave.elevation: written by the runtime */
            row_idx[iu] = v->offset;
        } else {
            st = fail(s, fn, "unknown", v->vr, v->name, "is not an output or a state "
                      "derivative");
            goto done;
        }
    }
    for (ik = 0; ik < nknown; ik++) {
        const sk_var *v = sk_find(m, knowns[ik]);
        if (!v) { st = fail(s, fn, "known", knowns[ik], "?", "does not exist"); goto done; }
        if (v->local == SK_L_STATE && v->offset < m->nx) {
            if (s->is_cs) {
                st = fail(s, fn, "known", v->vr, v->name, "is a state: in Co-Simulation the "
                          "knowns are inputs and tunable parameters");
                goto done;
            }
        } else if (v->causality == SK_C_INPUT) {
            /* an FMU input (CasADi input, or read by the wave runtime only) */
        } else if (v->causality == SK_C_PARAMETER && v->variability == SK_V_TUNABLE
                   && v->offset >= OFF_P(m) && v->offset < OFF_P(m) + m->np) {
            /* a tunable parameter of the model */
        } else {
            st = fail(s, fn, "known", v->vr, v->name, "is not a state, an input or a tunable "
                      "parameter of the model");
            goto done;
        }
        col_off[ik] = v->offset;
    }

    /* the current point: internal inputs of the wave runtime filled at the current time */
    dx = malloc((size_t)(m->nx > 0 ? m->nx : 1) * sizeof(double));
    if (!dx) goto oom;
    st = sk_get_derivatives(s, dx, (size_t)m->nx);
    if (st != SK_OK) goto done;

    for (k = 0; k < 6; k++) {
        const sk_function *f = block_fn(jac, k);
        size_t n;
        a = r = i = w = 0;
        f->work(&a, &r, &i, &w);
        if (a > na) na = a;
        if (r > nr) nr = r;
        if (i > ni) ni = i;
        if (w > nw) nw = w;
        block_shape(m, k, &nrow, &ncol);
        n = (size_t)nrow * (size_t)ncol;
        if (n > maxdense) maxdense = n;
    }
    c.m = m; c.jac = jac; c.s = s;
    c.arg = calloc((size_t)(na > 3 ? na : 3), sizeof(double *));
    c.res = calloc((size_t)(nr > 1 ? nr : 1), sizeof(double *));
    c.iw = calloc((size_t)(ni > 0 ? ni : 1), sizeof(long long));
    c.w = calloc((size_t)(nw > 0 ? nw : 1), sizeof(double));
    c.dense = calloc(maxdense, sizeof(double));
    G = calloc(nunknown * nknown, sizeof(double));
    t = calloc((size_t)m->nvalues, sizeof(double));
    scratch = calloc((size_t)(2 * n_runtime_slots(m) + m->nvalues), sizeof(double));
    if (!c.arg || !c.res || !c.iw || !c.w || !c.dense || !G || !t || !scratch) goto oom;

    for (ik = 0; ik < nknown; ik++) {
        tangent(&c, col_off[ik], t, scratch);
        for (iu = 0; iu < nunknown; iu++) {
            double g = 0.0;
            if (row_kind[iu] == ROW_RUNTIME) {
                g = t[row_idx[iu]];
            } else {
                int base = row_kind[iu] == ROW_ODE ? 0 : 3, blk, j;
                int offs[3] = {0, OFF_U(m), OFF_P(m)};
                for (blk = 0; blk < 3; blk++) {
                    block_shape(m, base + blk, &nrow, &ncol);
                    for (j = 0; j < ncol; j++) {
                        double tj = t[offs[blk] + j];
                        if (tj == 0.0) continue;
                        if (block(&c, base + blk)) {
                            sk_log(s, SK_ERROR, "logStatusError", "%s: Jacobian evaluation "
                                   "failed at t = %g s", fn, s->time);
                            st = sk_fail(s, SK_ERROR);
                            goto done;
                        }
                        g += c.J[base + blk][(size_t)j * (size_t)nrow + (size_t)row_idx[iu]] * tj;
                    }
                }
            }
            G[iu * nknown + ik] = g;
        }
    }
    for (iu = 0; iu < nunknown; iu++)
        for (ik = 0; ik < nknown; ik++) {
            if (adjoint) sens[ik] += G[iu * nknown + ik] * seed[iu];
            else sens[iu] += G[iu * nknown + ik] * seed[ik];
        }
    for (iu = 0; iu < (adjoint ? nknown : nunknown); iu++)
        if (!isfinite(sens[iu])) {
            sk_log(s, SK_ERROR, "logStatusError", "%s: NaN or Inf in the derivatives at t = %g s",
                   fn, s->time);
            st = sk_fail(s, SK_ERROR);
            goto done;
        }
    goto done;
oom:
    sk_log(s, SK_ERROR, "logStatusError", "%s: out of memory", fn);
    st = sk_fail(s, SK_ERROR);
done:
    for (k = 0; k < 6; k++) free(c.J[k]);
    free((void *)c.arg); free(c.res); free(c.iw); free(c.w); free(c.dense);
    free(G); free(t); free(scratch); free(dx); free(row_kind); free(row_idx); free(col_off);
    return st;
}
