/* sk_integrator.c -- SDIRK2 (Alexander 1977, gamma = 1 - 1/sqrt(2)):
 *     K1 = f(t + g h, x + g h K1)
 *     K2 = f(t + h,   x + (1 - g) h K1 + g h K2)
 *     x1 = x + h ((1 - g) K1 + g K2)              (stiffly accurate: x1 = stage 2 value)
 * Each stage value Y solves Y = x + h a + g h f(t_s, Y), by Newton iterations with the
 * matrix I - g h J, J = df/dx at the start of the step (re-evaluated at the current iterate
 * once if the iterations stall).  For a linear model one iteration is exact; the second
 * confirms convergence.  On convergence the stage derivative is taken from the stage
 * equation, K = (Y - base) / (g h), which saves one evaluation of f per stage. */
#include "sk_integrator.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SK_GAMMA 0.29289321881345247560   /* 1 - 1/sqrt(2) */

int sk_sdirk_init(sk_sdirk *s, int n)
{
    size_t nn = (size_t)(n > 0 ? n : 1);
    memset(s, 0, sizeof *s);
    s->n = n;
    s->newton_max = 8;
    s->rtol = 1e-12;
    s->J = calloc(nn * nn, sizeof(double));
    s->M = calloc(nn * nn, sizeof(double));
    s->k1 = calloc(nn, sizeof(double));
    s->k2 = calloc(nn, sizeof(double));
    s->Y = calloc(nn, sizeof(double));
    s->r = calloc(nn, sizeof(double));
    s->z = calloc(nn, sizeof(double));
    s->piv = calloc(nn, sizeof(int));
    if (!s->J || !s->M || !s->k1 || !s->k2 || !s->Y || !s->r || !s->z || !s->piv) {
        sk_sdirk_free(s);
        return -1;
    }
    return 0;
}

void sk_sdirk_free(sk_sdirk *s)
{
    free(s->J); free(s->M); free(s->k1); free(s->k2);
    free(s->Y); free(s->r); free(s->z); free(s->piv);
    s->J = s->M = s->k1 = s->k2 = s->Y = s->r = s->z = NULL;
    s->piv = NULL;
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

static int newton_matrix(sk_sdirk *s, double gh)
{
    int i, n = s->n;
    for (i = 0; i < n * n; i++) s->M[i] = -gh * s->J[i];
    for (i = 0; i < n; i++) s->M[i * n + i] += 1.0;
    s->n_lu++;
    return sk_lu_factor(n, s->M, s->piv);
}

/* Solve Y = base + gh f(ts, Y) for Y (initial guess in s->Y); K = f(ts, Y) on exit. */
static int solve_stage(sk_sdirk *s, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx, double ts,
                       double gh, const double *base, double *K)
{
    int n = s->n, it, i, refreshed = 0;
    for (;;) {
        double emax_prev = HUGE_VAL;
        for (it = 0; it < s->newton_max; it++) {
            double emax = 0.0;
            if (rhs(ctx, ts, s->Y, K)) return 2;
            s->n_rhs++;
            for (i = 0; i < n; i++) s->r[i] = -(s->Y[i] - base[i] - gh * K[i]);
            sk_lu_solve(n, s->M, s->piv, s->r);
            for (i = 0; i < n; i++) {
                /* correction relative to the size of the terms of this stage equation */
                double scale = fabs(s->Y[i]) + fabs(base[i]) + fabs(gh * K[i]) + 1e-300;
                double e = fabs(s->r[i]) / scale;
                s->Y[i] += s->r[i];
                if (!isfinite(s->Y[i])) return 1;
                if (e > emax) emax = e;
            }
            /* converged: corrections below rtol, or stalled at rounding level (a linear
             * model is solved exactly by the first iteration; later ones are rounding) */
            if (emax <= s->rtol || (it >= 2 && emax >= 0.5 * emax_prev && emax <= 1e-7)) {
                for (i = 0; i < n; i++) K[i] = (s->Y[i] - base[i]) / gh;  /* no extra f */
                return 0;
            }
            emax_prev = emax;
        }
        if (refreshed) return 1;
        refreshed = 1;                 /* stalled: Jacobian at the current iterate */
        if (jac(ctx, ts, s->Y, s->J)) return 2;
        s->n_jac++;
        if (newton_matrix(s, gh)) return 3;
    }
}

int sk_sdirk_step(sk_sdirk *s, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx, double t, double h,
                  double *x)
{
    int n = s->n, i, rc;
    double gh = SK_GAMMA * h;
    if (n == 0) return 0;
    if (jac(ctx, t, x, s->J)) return 2;
    s->n_jac++;
    if (newton_matrix(s, gh)) return 3;
    /* stage 1: Y1 = x + g h K1 */
    memcpy(s->Y, x, (size_t)n * sizeof(double));
    rc = solve_stage(s, rhs, jac, ctx, t + gh, gh, x, s->k1);
    if (rc) return rc;
    /* stage 2: Y2 = x + (1-g) h K1 + g h K2 */
    for (i = 0; i < n; i++) s->z[i] = x[i] + (1.0 - SK_GAMMA) * h * s->k1[i];
    for (i = 0; i < n; i++) s->Y[i] = x[i] + h * s->k1[i];   /* explicit predictor */
    rc = solve_stage(s, rhs, jac, ctx, t + h, gh, s->z, s->k2);
    if (rc) return rc;
    memcpy(x, s->Y, (size_t)n * sizeof(double));
    s->n_steps++;
    return 0;
}
