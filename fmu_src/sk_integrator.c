/* sk_integrator.c -- SDIRK2 (Alexander 1977, gamma = 1 - 1/sqrt(2)):
 *     K1 = f(t + g h, x + g h K1)
 *     K2 = f(t + h,   x + (1 - g) h K1 + g h K2)
 *     x1 = x + h ((1 - g) K1 + g K2)              (stiffly accurate: x1 = stage 2 value)
 * Each stage value Y solves Y = x + h a + g h f(t_s, Y), by simplified Newton iterations
 * with the matrix I - g h J, iterated until the corrections are below rtol of the stage
 * terms or of the states' nominal value 1 (for a linear model one iteration is exact; the
 * second confirms convergence, so a model declared affine, sk_sdirk_set_affine, with the
 * exact matrix takes one).  On convergence the stage derivative is taken from the stage
 * equation, K = (Y - base) / (g h), which saves one evaluation of f per stage.
 *
 * The iteration matrix (J at the start of a step) is kept across steps, as Radau5/SDIRK
 * codes do: it is refreshed at the start of the next step when a stage needed more than
 * newton_fast iterations, when the step size changes or after sk_sdirk_invalidate; within a
 * stage, a stale matrix whose corrections stop contracting (ratio > 1/2) is refreshed at the
 * current iterate at once.  Only the iteration matrix is reused: every stage is still solved
 * to rtol, so the results are those of Newton to tolerance (and bit-identical to refreshing
 * every step when J does not change, as for the linear model).
 *
 * Factorisation: the rows and columns are first ordered by increasing degree of the
 * symmetric nonzero pattern of J (the radiation states, coupled to few others, before the
 * rigid-body states, coupled to all: an "arrow" matrix then fills in only its dense
 * corner), then factorised by Gaussian elimination with threshold partial pivoting (the
 * diagonal is kept while it is >= 0.1 of the largest entry of its column), skipping zero
 * multipliers; the factors' nonzeros are copied to compressed rows, so a solve costs
 * nnz(L + U) instead of n^2 (wigley, 81 states: ~600 instead of 6561). */
#include "sk_integrator.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SK_GAMMA 0.29289321881345247560   /* 1 - 1/sqrt(2) */
/* The states' nominal magnitude (the FMU declares 1 for every state), the floor of the
 * scale of the convergence test: corrections are converged below rtol of the sum of the
 * stage terms and the nominal value (as the Python simulator's |dz| <= tol (1 + |z|)).
 * Without the floor a state that has decayed to rounding noise (the calm-water pitch of a
 * ship at speed, 1e-12 rad after 30 s) demands corrections far below the rounding of its
 * own residual, and Newton never converges. */
#define SK_NOMINAL 1.0

int sk_sdirk_init(sk_sdirk *s, int n)
{
    size_t nn = (size_t)(n > 0 ? n : 1);
    memset(s, 0, sizeof *s);
    s->n = n;
    s->newton_max = 8;
    s->newton_fast = 4;
    s->rtol = 1e-12;
    s->naffine = -1;
    /* 20 steps = 1 s at the 0.05 s step of the benchmarks: a fraction of any wave period
     * (>= 3 s), over which the nonlinear model's Jacobian (wetted hull) changes by a small
     * part; a Jacobian costs ~9 rhs there, so this adds ~0.45 rhs per step to the 2 */
    s->w_max_age = 20;
    s->ros2_gamma = 0.29289321881345247560;   /* 1 - 1/sqrt(2): see sk_ros2_step */
    s->J = calloc(nn * nn, sizeof(double));
    s->M = calloc(nn * nn, sizeof(double));
    s->k1 = calloc(nn, sizeof(double));
    s->k2 = calloc(nn, sizeof(double));
    s->Y = calloc(nn, sizeof(double));
    s->r = calloc(nn, sizeof(double));
    s->z = calloc(nn, sizeof(double));
    s->c = calloc(nn, sizeof(double));
    s->piv = calloc(nn, sizeof(int));
    s->ord = calloc(nn, sizeof(int));
    s->gather = calloc(nn, sizeof(int));
    s->lp = calloc(nn + 1, sizeof(int));
    s->up = calloc(nn + 1, sizeof(int));
    s->li = calloc(nn * nn, sizeof(int));
    s->ui = calloc(nn * nn, sizeof(int));
    s->lx = calloc(nn * nn, sizeof(double));
    s->ux = calloc(nn * nn, sizeof(double));
    s->dinv = calloc(nn, sizeof(double));
    s->f0 = calloc(nn, sizeof(double));
    s->M2 = calloc(nn * nn, sizeof(double));
    s->piv2 = calloc(nn, sizeof(int));
    s->hist_x = calloc(nn, sizeof(double));
    s->hist_f1 = calloc(nn, sizeof(double));
    s->hist_f2 = calloc(nn, sizeof(double));
    s->hist_d1 = calloc(nn, sizeof(double));
    s->hist_d2 = calloc(nn, sizeof(double));
    if (!s->J || !s->M || !s->k1 || !s->k2 || !s->Y || !s->r || !s->z || !s->c || !s->piv
        || !s->ord || !s->gather || !s->lp || !s->up || !s->li || !s->ui || !s->lx || !s->ux
        || !s->dinv || !s->f0 || !s->M2 || !s->piv2 || !s->hist_x || !s->hist_f1
        || !s->hist_f2 || !s->hist_d1 || !s->hist_d2) {
        sk_sdirk_free(s);
        return -1;
    }
    return 0;
}

void sk_sdirk_free(sk_sdirk *s)
{
    free(s->J); free(s->M); free(s->k1); free(s->k2); free(s->Y); free(s->r); free(s->z);
    free(s->c); free(s->piv); free(s->ord); free(s->gather); free(s->lp); free(s->up);
    free(s->li); free(s->ui); free(s->lx); free(s->ux); free(s->dinv);
    free(s->f0); free(s->M2); free(s->piv2); free(s->hist_x);
    free(s->hist_f1); free(s->hist_f2); free(s->hist_d1); free(s->hist_d2);
    s->J = s->M = s->k1 = s->k2 = s->Y = s->r = s->z = s->c = s->lx = s->ux = s->dinv = NULL;
    s->f0 = s->M2 = s->hist_x = s->hist_f1 = s->hist_f2 = s->hist_d1 = s->hist_d2 = NULL;
    s->piv = s->ord = s->gather = s->lp = s->up = s->li = s->ui = s->piv2 = NULL;
    s->lu_valid = s->lu2_valid = s->hist_n = 0;
}

void sk_sdirk_invalidate(sk_sdirk *s)
{
    s->lu_valid = 0;
    s->lu_exact = 0;
    s->w_valid = 0;
    s->lu2_valid = 0;
    s->hist_n = 0;
}

void sk_sdirk_forget_history(sk_sdirk *s) { s->hist_n = 0; }

void sk_sdirk_set_affine(sk_sdirk *s, int nzero, const int *zero, const double *p)
{
    s->naffine = nzero;
    s->affine_zero = zero;
    s->affine_p = p;
    s->lu_exact = 0;
}

/* the model is affine at the present parameters (see sk_sdirk_set_affine) */
static int is_affine(const sk_sdirk *s)
{
    int i;
    if (s->naffine < 0) return 0;
    for (i = 0; i < s->naffine; i++)
        if (s->affine_p[s->affine_zero[i]] != 0.0) return 0;
    return 1;
}

int sk_lu_factor(int n, double *A, int *piv)
{
    int i, j, k;
    for (k = 0; k < n; k++) {
        int p = k;
        double amax = fabs(A[k * n + k]);
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > amax) { amax = fabs(A[i * n + k]); p = i; }
        piv[k] = p;
        if (!(amax > 0.0)) return -1;
        if (p != k)
            for (j = 0; j < n; j++) {
                double t = A[k * n + j]; A[k * n + j] = A[p * n + j]; A[p * n + j] = t;
            }
        for (i = k + 1; i < n; i++) {
            double l = A[i * n + k] / A[k * n + k];
            A[i * n + k] = l;
            if (l != 0.0)
                for (j = k + 1; j < n; j++) A[i * n + j] -= l * A[k * n + j];
        }
    }
    return 0;
}

void sk_lu_solve(int n, const double *LU, const int *piv, double *b)
{
    int i, j;
    for (i = 0; i < n; i++) {           /* permutation and forward substitution */
        double t;
        if (piv[i] != i) { t = b[i]; b[i] = b[piv[i]]; b[piv[i]] = t; }
        for (j = 0; j < i; j++) b[i] -= LU[i * n + j] * b[j];
    }
    for (i = n - 1; i >= 0; i--) {      /* back substitution */
        for (j = i + 1; j < n; j++) b[i] -= LU[i * n + j] * b[j];
        b[i] /= LU[i * n + i];
    }
}

/* The Newton matrix I - gh J in the degree ordering, factorised into the compressed
 * factors (see the top of this file); -1 if singular. */
static int factorise(sk_sdirk *s, double gh)
{
    int n = s->n, i, j, k, a, b;
    double *A = s->M;
    int *deg = s->piv;   /* scratch until the pivots are recorded */
    s->n_lu++;
    s->lu_valid = 0;
    s->lu_exact = 0;
    for (i = 0; i < n; i++) deg[i] = 0;
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (s->J[i * n + j] != 0.0 || s->J[j * n + i] != 0.0) { deg[i]++; deg[j]++; }
    for (i = 0; i < n; i++) {          /* insertion sort by (degree, index): stable */
        int v = i;
        for (j = i; j > 0 && deg[s->ord[j - 1]] > deg[v]; j--) s->ord[j] = s->ord[j - 1];
        s->ord[j] = v;
    }
    for (a = 0; a < n; a++)
        for (b = 0; b < n; b++)
            A[a * n + b] = (a == b ? 1.0 : 0.0) - gh * s->J[s->ord[a] * n + s->ord[b]];
    for (k = 0; k < n; k++) {          /* elimination, threshold partial pivoting */
        int p = k;
        double amax = 0.0;
        for (i = k; i < n; i++)
            if (fabs(A[i * n + k]) > amax) { amax = fabs(A[i * n + k]); p = i; }
        if (!(amax > 0.0)) return -1;
        if (fabs(A[k * n + k]) >= 0.1 * amax) p = k;
        s->piv[k] = p;
        if (p != k)
            for (j = 0; j < n; j++) {
                double t = A[k * n + j]; A[k * n + j] = A[p * n + j]; A[p * n + j] = t;
            }
        for (i = k + 1; i < n; i++) {
            double l;
            if (A[i * n + k] == 0.0) continue;
            l = A[i * n + k] / A[k * n + k];
            A[i * n + k] = l;
            for (j = k + 1; j < n; j++)
                if (A[k * n + j] != 0.0) A[i * n + j] -= l * A[k * n + j];
        }
    }
    s->lp[0] = s->up[0] = 0;
    for (i = 0, a = 0, b = 0; i < n; i++) {   /* compressed rows of L (strict) and U */
        for (j = 0; j < i; j++)
            if (A[i * n + j] != 0.0) { s->li[a] = j; s->lx[a++] = A[i * n + j]; }
        for (j = i + 1; j < n; j++)
            if (A[i * n + j] != 0.0) { s->ui[b] = j; s->ux[b++] = A[i * n + j]; }
        s->lp[i + 1] = a;
        s->up[i + 1] = b;
        s->dinv[i] = 1.0 / A[i * n + i];
    }
    for (k = 0; k < n; k++) s->gather[k] = s->ord[k];
    for (k = 0; k < n; k++)
        if (s->piv[k] != k) {
            int t = s->gather[k]; s->gather[k] = s->gather[s->piv[k]]; s->gather[s->piv[k]] = t;
        }
    s->lu_gh = gh;
    s->lu_valid = 1;
    return 0;
}

/* c := (I - gh J)^{-1} b in the factors' ordering (b[ord[k]] of the solution is c[k]), c
 * given on entry as the gathered right-hand side c[k] = b[gather[k]] */
static void solve_gathered(const sk_sdirk *s, double *c)
{
    int n = s->n, i, q;
    for (i = 0; i < n; i++) {
        double sum = c[i];
        for (q = s->lp[i]; q < s->lp[i + 1]; q++) sum -= s->lx[q] * c[s->li[q]];
        c[i] = sum;
    }
    for (i = n - 1; i >= 0; i--) {
        double sum = c[i];
        for (q = s->up[i]; q < s->up[i + 1]; q++) sum -= s->ux[q] * c[s->ui[q]];
        c[i] = sum * s->dinv[i];
    }
}

/* J at (t, x) and the factors of I - gh J; 0, 2 (jacobian failed) or 3 (singular) */
static int refresh_matrix(sk_sdirk *s, sk_jac_fn jac, void *ctx, double t, const double *x,
                          double gh)
{
    s->lu_valid = 0;
    s->lu_exact = 0;
    s->lu2_valid = 0;
    if (jac(ctx, t, x, s->J)) return 2;
    s->n_jac++;
    if (factorise(s, gh)) return 3;
    s->refresh = 0;
    s->lu_exact = is_affine(s);   /* J(t, x) is then J everywhere, for this step size */
    return 0;
}

/* One Newton iteration from Y with K = f(ts, Y) on entry, fused with the solve: the gathered
 * residual with the forward substitution, the back substitution with the update of Y and
 * K = (Y - base) / gh (the operations of solve_stage's iteration, in the same order, in two
 * passes instead of five).  1 if Y is no longer finite. */
static int solve_exact(sk_sdirk *s, double gh, const double *base, double *K)
{
    int n = s->n, i, q, end;
    double *c = s->c, *Y = s->Y, chk = 0.0;
    for (i = 0, q = 0; i < n; i++) {
        int g = s->gather[i];
        double sum = -(Y[g] - base[g] - gh * K[g]);
        for (end = s->lp[i + 1]; q < end; q++) sum -= s->lx[q] * c[s->li[q]];
        c[i] = sum;
    }
    for (i = n - 1, end = s->up[n]; i >= 0; end = s->up[i], i--) {
        int o = s->ord[i];
        double sum = c[i], y;
        for (q = s->up[i]; q < end; q++) sum -= s->ux[q] * c[s->ui[q]];
        c[i] = sum * s->dinv[i];
        y = Y[o] + c[i];
        Y[o] = y;
        K[o] = (y - base[o]) / gh;
        chk += y * 0.0;              /* stays 0 unless some y is Inf or NaN */
    }
    return chk != 0.0;
}

/* Solve Y = base + gh f(ts, Y) for Y (initial guess in s->Y); K = f(ts, Y) on exit.
 * *fresh: the matrix was evaluated in this step (may become 1 here). */
static int solve_stage(sk_sdirk *s, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx, double ts,
                       double gh, const double *base, double *K, int *fresh)
{
    int n = s->n, it, i, k, rc, refreshed = 0;
    if (s->lu_exact && s->lu_gh == gh) {
        /* affine model, exact matrix: one iteration solves the (linear) stage equation */
        if (rhs(ctx, ts, s->Y, K)) return 2;
        s->n_rhs++;
        if (solve_exact(s, gh, base, K)) return 1;
        s->n_exact++;
        return 0;
    }
    for (;;) {
        double emax_prev = HUGE_VAL;
        for (it = 0; it < s->newton_max; it++) {
            double emax = 0.0;
            if (rhs(ctx, ts, s->Y, K)) return 2;
            s->n_rhs++;
            for (k = 0; k < n; k++) {    /* the residual, gathered into the factors' rows */
                i = s->gather[k];
                s->c[k] = -(s->Y[i] - base[i] - gh * K[i]);
            }
            solve_gathered(s, s->c);
            for (k = 0; k < n; k++) {
                /* correction relative to the size of the terms of this stage equation */
                double d = s->c[k], scale, e;
                i = s->ord[k];
                scale = fabs(s->Y[i]) + fabs(base[i]) + fabs(gh * K[i]) + SK_NOMINAL;
                e = fabs(d) / scale;
                s->Y[i] += d;
                if (!isfinite(s->Y[i])) return 1;
                if (e > emax) emax = e;
            }
            /* converged: corrections below rtol, or (with a matrix of this step) stalled at
             * rounding level (a linear model is solved exactly by the first iteration) */
            if (emax <= s->rtol
                || (*fresh && it >= 2 && emax >= 0.5 * emax_prev && emax <= 1e-7)) {
                if (it + 1 > s->newton_fast) s->refresh = 1;   /* slow: refresh next step */
                for (i = 0; i < n; i++) K[i] = (s->Y[i] - base[i]) / gh;  /* no extra f */
                return 0;
            }
            if (!*fresh && it >= 1 && emax > 0.5 * emax_prev) break;   /* stale: refresh */
            emax_prev = emax;
        }
        if (refreshed) return 1;
        refreshed = 1;                 /* stalled: Jacobian at the current iterate */
        rc = refresh_matrix(s, jac, ctx, ts, s->Y, gh);
        if (rc) return rc;
        *fresh = 1;
    }
}

void sk_sdirk_stage_times(double t, double h, double ts[2])
{
    ts[0] = t + SK_GAMMA * h;
    ts[1] = t + h;
}

double sk_sdirk_stage_interval(double h) { return (1.0 - SK_GAMMA) * h; }

int sk_sdirk_step(sk_sdirk *s, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx, double t, double h,
                  double *x)
{
    int n = s->n, i, rc, fresh = 0;
    double gh = SK_GAMMA * h;
    if (n == 0) return 0;
    if (!s->lu_valid || s->refresh || s->lu_gh != gh) {
        rc = refresh_matrix(s, jac, ctx, t, x, gh);
        if (rc) return rc;
        fresh = 1;
    }
    /* stage 1: Y1 = x + g h K1 */
    memcpy(s->Y, x, (size_t)n * sizeof(double));
    rc = solve_stage(s, rhs, jac, ctx, t + gh, gh, x, s->k1, &fresh);   /* = ts[0] */
    if (rc) { s->refresh = 1; return rc; }
    /* stage 2: Y2 = x + (1-g) h K1 + g h K2 */
    for (i = 0; i < n; i++) {
        s->z[i] = x[i] + (1.0 - SK_GAMMA) * h * s->k1[i];
        s->Y[i] = x[i] + h * s->k1[i];   /* explicit predictor */
    }
    rc = solve_stage(s, rhs, jac, ctx, t + h, gh, s->z, s->k2, &fresh);
    if (rc) { s->refresh = 1; return rc; }
    memcpy(x, s->Y, (size_t)n * sizeof(double));
    s->n_steps++;
    return 0;
}

/* ---- ROS2 (see sk_integrator.h) ------------------------------------------------------ */

/* gamma: both roots of gamma^2 - 2 gamma + 1/2 = 0 make ROS2 L-stable (R(-inf) = 1 - 2/gamma
 * + 1/(2 gamma^2) = 0).  Verwer et al. take 1 + 1/sqrt(2), for which R(z) >= 0 on the negative
 * axis (positivity of their photochemistry); 1 - 1/sqrt(2) gives, for the exact W, SDIRK2's
 * stability function, whose error on an oscillation, |R(i th) - e^{i th}| = 0.040 th^3, is 34
 * times smaller than the 1.36 th^3 of 1 + 1/sqrt(2) (th = w h): with the larger root the
 * nonlinear ship model at 0.05 s steps lost 1.6 % of its heave in a regular wave (Radau
 * reference; 0.05 % with SDIRK2) and 7 % of a parametric-roll growth.  Hence the default
 * 1 - 1/sqrt(2) (|R(-1e4)| = 5e-4: the stiff modes are still damped in one step). */

/* W = J(t, x) when there is none or it is w_max_age steps old (both methods' factors are
 * then stale); 0, or 2 if the Jacobian failed */
static int refresh_w(sk_sdirk *s, sk_jac_fn jac, void *ctx, double t, const double *x)
{
    if (s->w_valid && s->w_age < s->w_max_age) return 0;
    s->lu_valid = 0;
    s->lu2_valid = 0;
    s->w_valid = 0;
    if (jac(ctx, t, x, s->J)) return 2;
    s->n_jac++;
    s->w_valid = 1;
    s->w_age = 0;
    return 0;
}

/* out := (I - gh W)^{-1} b with the present factors (out may not alias b) */
static void solve_into(sk_sdirk *s, const double *b, double *out)
{
    int n = s->n, k;
    for (k = 0; k < n; k++) s->c[k] = b[s->gather[k]];
    solve_gathered(s, s->c);
    for (k = 0; k < n; k++) out[s->ord[k]] = s->c[k];
}

int sk_ros2_step(sk_sdirk *s, sk_rhs_fn rhs0, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx,
                 double t, double h, double t_end, double *x)
{
    int n = s->n, i;
    double gh = s->ros2_gamma * h, *k1 = s->k1, *k2 = s->k2, *f = s->r, *Y = s->Y;
    double chk = 0.0;
    if (n == 0) return 0;
    if (refresh_w(s, jac, ctx, t, x)) return 2;
    /* I - gamma h W with the same W when h changes: not when it changes by rounding only
     * (an importer's t_{n+1} - t_n varies by an ulp): the factors of gh' are those of the W'
     * = (gh' / gh) W, and order 2 holds for any W */
    if (!s->lu_valid || fabs(s->lu_gh - gh) > 1e-10 * gh)
        if (factorise(s, gh)) return 3;
    if (rhs0(ctx, t, x, f)) return 2;
    s->n_rhs++;
    memcpy(s->f0, f, (size_t)n * sizeof(double));
    solve_into(s, f, k1);
    for (i = 0; i < n; i++) Y[i] = x[i] + h * k1[i];
    if (rhs(ctx, t_end, Y, f)) return 2;
    s->n_rhs++;
    for (i = 0; i < n; i++) f[i] -= 2.0 * k1[i];
    solve_into(s, f, k2);
    for (i = 0; i < n; i++) {
        Y[i] = x[i] + 1.5 * h * k1[i] + 0.5 * h * k2[i];
        chk += Y[i] * 0.0;               /* stays 0 unless some Y is Inf or NaN */
    }
    if (chk != 0.0) return 4;
    memcpy(x, Y, (size_t)n * sizeof(double));
    s->w_age++;
    s->n_steps++;
    return 0;
}

/* ---- LAM3 (see sk_integrator.h) ------------------------------------------------------ */

/* a step of increment d (n) taken with f (n) at its start, ending at t_end with x after the
 * step size h: the newest entry of the history */
static void push_history(sk_sdirk *s, const double *f, const double *d, double t_end,
                         double h, const double *x)
{
    size_t bytes = (size_t)s->n * sizeof(double);
    memcpy(s->hist_f2, s->hist_f1, bytes);
    memcpy(s->hist_d2, s->hist_d1, bytes);
    memcpy(s->hist_f1, f, bytes);
    memcpy(s->hist_d1, d, bytes);
    memcpy(s->hist_x, x, bytes);
    s->hist_t = t_end;
    s->hist_h = h;
    if (s->hist_n < 2) s->hist_n++;
}

int sk_lam3_step(sk_sdirk *s, sk_rhs_fn rhs0, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx,
                 double t, double h, double t_end, double *x)
{
    int n = s->n, i, rc;
    double g2h = (5.0 / 12.0) * h, *f = s->r, *Y = s->Y, *c = s->c, chk = 0.0;
    size_t bytes = (size_t)n * sizeof(double);
    if (n == 0) return 0;
    if (s->hist_n > 0 && (t != s->hist_t || fabs(h - s->hist_h) > 1e-10 * h
                          || memcmp(x, s->hist_x, bytes) != 0))
        s->hist_n = 0;                   /* not where the history ends */
    if (s->hist_n < 2) {                 /* one ROS2 step, which leaves f(t, x) in f0 */
        memcpy(s->z, x, bytes);
        rc = sk_ros2_step(s, rhs0, rhs, jac, ctx, t, h, t_end, x);
        if (rc) return rc;
        for (i = 0; i < n; i++) s->k2[i] = x[i] - s->z[i];
        push_history(s, s->f0, s->k2, t_end, h, x);
        s->n_start++;
        return 0;
    }
    if (refresh_w(s, jac, ctx, t, x)) return 2;
    /* I - 5/12 h W, not refactorised for a step size that differs by rounding only (as
     * ROS2: order 3 holds for any W) */
    if (!s->lu2_valid || fabs(s->lu2_gh - g2h) > 1e-10 * g2h) {
        int a, b;
        s->lu2_valid = 0;
        for (a = 0; a < n; a++)
            for (b = 0; b < n; b++)
                s->M2[a * n + b] = (a == b ? 1.0 : 0.0) - g2h * s->J[a * n + b];
        s->n_lu++;
        if (sk_lu_factor(n, s->M2, s->piv2)) return 3;
        s->lu2_gh = g2h;
        s->lu2_valid = 1;
    }
    if (rhs0(ctx, t, x, f)) return 2;
    s->n_rhs++;
    for (i = 0; i < n; i++)
        c[i] = h * (23.0 * f[i] - 16.0 * s->hist_f1[i] + 5.0 * s->hist_f2[i]) / 12.0
               - 2.0 * s->hist_d1[i] + s->hist_d2[i];
    sk_lu_solve(n, s->M2, s->piv2, c);
    for (i = 0; i < n; i++) {
        c[i] += 2.0 * s->hist_d1[i] - s->hist_d2[i];     /* D_n */
        Y[i] = x[i] + c[i];
        chk += Y[i] * 0.0;               /* stays 0 unless some Y is Inf or NaN */
    }
    if (chk != 0.0) return 4;
    memcpy(x, Y, bytes);
    push_history(s, f, c, t_end, h, x);
    s->w_age++;
    s->n_steps++;
    return 0;
}
