/* sk_station_waves.c -- the sea at the nonlinear model's stations (see sk_station_waves.h and
 * seakeep_model/motion/nonlinear/station_waves.py for the formulas).
 *
 * Component j: a, w, mu, eps, k, kc = k cos mu; psi_j = w t - kc travel - eps (one sin/cos
 * per call); at station i the phase phi_ij = kc x_i - psi_j, so with the precomputed
 * ac_ij = a cos(kc x_i), as_ij = a sin(kc x_i):
 *     a cos(phi_ij) = ac cos(psi) + as sin(psi),   a sin(phi_ij) = as cos(psi) - ac sin(psi).
 * Each quantity is a sum over j of a per-component coefficient times one of the two: the
 * "cos" ones (slope_rate; per basis zeta, vx, vz_rate) and the "sin" ones (slope, zeta_rate;
 * per basis vz, vx_rate).  The coefficients depend on the speed through w_e = w - kc U and are
 * recomputed when it changes. */
#include "sk_station_waves.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sk_excitation.h"   /* sk_sincos */

#define NQC(nb) (1 + 3 * (nb))   /* cos-type quantities per station */
#define NQS(nb) (2 + 2 * (nb))   /* sin-type quantities per station */
#define DEGENERATE 1e-9

struct sk_station_waves {
    int n, ns, nb;
    double *key;          /* (5 n + ns) copy of the components and the stations */
    double *kappa;        /* (nb) basis wave numbers */
    double *weight;       /* (nb, n) Lagrange weights */
    double *ac, *as;      /* (ns, n) a cos / a sin of kc x_i */
    double *kc, *cmu;     /* (n) k cos mu, cos mu */
    double *coef_c;       /* (n, NQC) coefficients of a cos(phi) at coef_speed */
    double *coef_s;       /* (n, NQS) coefficients of a sin(phi) */
    double *cps, *sps;    /* (n) cos, sin of psi_j: scratch */
    double energy, energy_omega, coef_speed;
    int coef_valid;
};

void sk_station_waves_free(sk_station_waves **sw)
{
    sk_station_waves *s;
    if (!sw || !*sw) return;
    s = *sw;
    free(s->key); free(s->kappa); free(s->weight); free(s->ac); free(s->as); free(s->kc);
    free(s->cmu); free(s->coef_c); free(s->coef_s); free(s->cps); free(s->sps);
    free(s);
    *sw = NULL;
}

static int same_key(const sk_station_waves *s, int n, const double *const comp[5], int ns,
                    const double *x, int nb)
{
    int c;
    if (s->n != n || s->ns != ns || s->nb != nb) return 0;
    for (c = 0; c < 5; c++)
        if (n > 0 && memcmp(s->key + (size_t)c * (size_t)n, comp[c], (size_t)n * sizeof(double)))
            return 0;
    return memcmp(s->key + 5 * (size_t)n, x, (size_t)ns * sizeof(double)) == 0;
}

/* Chebyshev nodes of [min k, max k] and the Lagrange weights (station_waves.py) */
static void basis(sk_station_waves *s, const double *k)
{
    int n = s->n, nb = s->nb, m, q, j;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (j = 0; j < n; j++) {
        if (k[j] < lo) lo = k[j];
        if (k[j] > hi) hi = k[j];
    }
    if (n == 0) lo = hi = 0.0;
    if (hi - lo <= DEGENERATE * hi) {
        for (m = 0; m < nb; m++) s->kappa[m] = lo;
    } else {
        for (m = 0; m < nb; m++)
            s->kappa[m] = 0.5 * (lo + hi) + 0.5 * (hi - lo)
                * cos(3.14159265358979323846 * (double)(2 * m + 1) / (double)(2 * nb));
    }
    for (m = 0; m < nb; m++)
        for (j = 0; j < n; j++) s->weight[(size_t)m * (size_t)n + (size_t)j] = 1.0;
    if (nb == 1 || s->kappa[0] == s->kappa[nb - 1]) {
        for (m = 1; m < nb; m++)
            for (j = 0; j < n; j++) s->weight[(size_t)m * (size_t)n + (size_t)j] = 0.0;
        return;
    }
    for (m = 0; m < nb; m++)
        for (q = 0; q < nb; q++) {
            if (q == m) continue;
            for (j = 0; j < n; j++)
                s->weight[(size_t)m * (size_t)n + (size_t)j] *=
                    (k[j] - s->kappa[q]) / (s->kappa[m] - s->kappa[q]);
        }
}

int sk_station_waves_setup(sk_station_waves **sw, int n, const double *amp,
                           const double *omega, const double *heading_deg,
                           const double *phase, const double *k, int ns, const double *x,
                           int nb)
{
    const double *comp[5];
    sk_station_waves *s;
    size_t nn, nsz, i, j;
    int c;
    comp[0] = amp; comp[1] = omega; comp[2] = heading_deg; comp[3] = phase; comp[4] = k;
    if (!sw || n < 0 || ns < 0 || nb < 1 || nb > SK_SW_MAX_BASIS) return -1;
    if (*sw && same_key(*sw, n, comp, ns, x, nb)) return 0;
    sk_station_waves_free(sw);
    s = calloc(1, sizeof *s);
    if (!s) return -1;
    *sw = s;
    s->n = n; s->ns = ns; s->nb = nb;
    nn = (size_t)(n > 0 ? n : 1);
    nsz = (size_t)(ns > 0 ? ns : 1);
    s->key = calloc(5 * nn + nsz, sizeof(double));
    s->kappa = calloc((size_t)nb, sizeof(double));
    s->weight = calloc((size_t)nb * nn, sizeof(double));
    s->ac = calloc(nsz * nn, sizeof(double));
    s->as = calloc(nsz * nn, sizeof(double));
    s->kc = calloc(nn, sizeof(double));
    s->cmu = calloc(nn, sizeof(double));
    s->coef_c = calloc(nn * (size_t)NQC(nb), sizeof(double));
    s->coef_s = calloc(nn * (size_t)NQS(nb), sizeof(double));
    s->cps = calloc(nn, sizeof(double));
    s->sps = calloc(nn, sizeof(double));
    if (!s->key || !s->kappa || !s->weight || !s->ac || !s->as || !s->kc || !s->cmu
        || !s->coef_c || !s->coef_s || !s->cps || !s->sps) {
        sk_station_waves_free(sw);
        return -1;
    }
    for (c = 0; c < 5; c++)
        if (n > 0) memcpy(s->key + (size_t)c * (size_t)n, comp[c], (size_t)n * sizeof(double));
    if (ns > 0) memcpy(s->key + 5 * (size_t)n, x, (size_t)ns * sizeof(double));
    s->energy = 0.0;
    for (j = 0; j < (size_t)n; j++) {
        double mu = heading_deg[j] * (3.14159265358979323846 / 180.0);
        s->cmu[j] = cos(mu);
        s->kc[j] = k[j] * s->cmu[j];
        s->energy += amp[j] * amp[j];
        for (i = 0; i < (size_t)ns; i++) {
            double ph = s->kc[j] * x[i];
            s->ac[i * nn + j] = amp[j] * cos(ph);
            s->as[i * nn + j] = amp[j] * sin(ph);
        }
    }
    basis(s, k);
    s->coef_valid = 0;
    return 0;
}

/* the per-component coefficients at speed U (cos-type: slope_rate, then per basis zeta, vx,
 * vz_rate; sin-type: slope, zeta_rate, then per basis vz, vx_rate) */
static void coefficients(sk_station_waves *s, const double *omega, double speed)
{
    int n = s->n, nb = s->nb, m, j;
    for (j = 0; j < n; j++) {
        double w = omega[j], kc = s->kc[j], we = w - kc * speed;
        double *cc = s->coef_c + (size_t)j * (size_t)NQC(nb);
        double *cs = s->coef_s + (size_t)j * (size_t)NQS(nb);
        cc[0] = kc * we;
        cs[0] = -kc;
        cs[1] = we;
        for (m = 0; m < nb; m++) {
            double wm = s->weight[(size_t)m * (size_t)n + (size_t)j];
            cc[1 + 3 * m] = wm;
            cc[2 + 3 * m] = wm * w * s->cmu[j];
            cc[3 + 3 * m] = -(wm * w * we);
            cs[2 + 2 * m] = wm * w;
            cs[3 + 2 * m] = wm * w * s->cmu[j] * we;
        }
    }
    s->coef_speed = speed;
    s->coef_valid = 1;
}

/* the sums of one station: accc[q] = sum_j coef_c[j][q] a cos(phi_ij), accs likewise */
static void accumulate(int n, int nqc, int nqs, const double *ac, const double *as,
                       const double *cps, const double *sps, const double *coef_c,
                       const double *coef_s, double *accc, double *accs)
{
    int j, q;
    for (q = 0; q < nqc; q++) accc[q] = 0.0;
    for (q = 0; q < nqs; q++) accs[q] = 0.0;
    for (j = 0; j < n; j++) {
        double cp = cps[j], sp = sps[j];
        double cphi = ac[j] * cp + as[j] * sp, sphi = as[j] * cp - ac[j] * sp;
        const double *cc = coef_c + (size_t)j * (size_t)nqc;
        const double *cs = coef_s + (size_t)j * (size_t)nqs;
        for (q = 0; q < nqc; q++) accc[q] += cc[q] * cphi;
        for (q = 0; q < nqs; q++) accs[q] += cs[q] * sphi;
    }
}

/* the same for M = 5 (the default): constant trip counts, so the compiler keeps the sums in
 * registers and vectorises them (the same operations in the same order: the same values) */
static void accumulate5(int n, const double *ac, const double *as, const double *cps,
                        const double *sps, const double *coef_c, const double *coef_s,
                        double *accc, double *accs)
{
    double c[NQC(5)], t[NQS(5)];
    int j, q;
    for (q = 0; q < NQC(5); q++) c[q] = 0.0;
    for (q = 0; q < NQS(5); q++) t[q] = 0.0;
    for (j = 0; j < n; j++) {
        double cp = cps[j], sp = sps[j];
        double cphi = ac[j] * cp + as[j] * sp, sphi = as[j] * cp - ac[j] * sp;
        const double *cc = coef_c + (size_t)j * NQC(5);
        const double *cs = coef_s + (size_t)j * NQS(5);
        for (q = 0; q < NQC(5); q++) c[q] += cc[q] * cphi;
        for (q = 0; q < NQS(5); q++) t[q] += cs[q] * sphi;
    }
    for (q = 0; q < NQC(5); q++) accc[q] = c[q];
    for (q = 0; q < NQS(5); q++) accs[q] = t[q];
}

void sk_station_waves_eval(sk_station_waves *s, double t, double travel, double speed,
                           double scale, double *out)
{
    int n = s->n, ns = s->ns, nb = s->nb, nqc = NQC(nb), nqs = NQS(nb), i, j, m;
    const double *omega = s->key + (size_t)n, *phase = s->key + 3 * (size_t)n;
    const double *amp = s->key;
    size_t nn = (size_t)(n > 0 ? n : 1);
    double eo = 0.0;
    if (!s->coef_valid || s->coef_speed != speed) coefficients(s, omega, speed);
    for (m = 0; m < nb; m++) out[m] = s->kappa[m];
    for (j = 0; j < n; j++) {
        double we = omega[j] - s->kc[j] * speed;
        eo += amp[j] * amp[j] * fabs(we);
        sk_sincos(omega[j] * t - s->kc[j] * travel - phase[j], &s->sps[j], &s->cps[j]);
    }
    out[nb] = s->energy;
    out[nb + 1] = eo;
    for (i = 0; i < ns; i++) {
        double accc[1 + 3 * SK_SW_MAX_BASIS], accs[2 + 2 * SK_SW_MAX_BASIS];
        const double *ac = s->ac + (size_t)i * nn, *as = s->as + (size_t)i * nn;
        double *o = out + nb + 2 + (size_t)i * (size_t)(3 + 5 * nb);
        if (nb == 5) accumulate5(n, ac, as, s->cps, s->sps, s->coef_c, s->coef_s, accc, accs);
        else accumulate(n, nqc, nqs, ac, as, s->cps, s->sps, s->coef_c, s->coef_s, accc, accs);
        o[0] = scale * accs[0];       /* slope */
        o[1] = scale * accs[1];       /* zeta_rate */
        o[2] = scale * accc[0];       /* slope_rate */
        for (m = 0; m < nb; m++) {
            double *b = o + 3 + 5 * m;
            b[0] = scale * accc[1 + 3 * m];   /* zeta */
            b[1] = scale * accs[2 + 2 * m];   /* vz */
            b[2] = scale * accc[2 + 3 * m];   /* vx */
            b[3] = scale * accc[3 + 3 * m];   /* vz_rate */
            b[4] = scale * accs[3 + 2 * m];   /* vx_rate */
        }
    }
}

void sk_station_waves_fill(void **state, const void *model, int n, const double *amp,
                           const double *omega, const double *heading_deg,
                           const double *phase, const double *k, double t, double travel,
                           double speed, double scale, double *v)
{
    const sk_model *m = model;
    sk_station_waves **sw = (sk_station_waves **)state;
    int nb = m->station_nbasis, ns = m->station_n, len = nb + 2 + ns * (3 + 5 * nb), q;
    if (m->station_offset < 0) return;
    if (sk_station_waves_setup(sw, n > 0 ? n : 0, amp, omega, heading_deg, phase, k, ns,
                               m->station_x, nb)) {
        for (q = 0; q < len; q++) v[m->station_offset + q] = NAN;
        return;
    }
    sk_station_waves_eval(*sw, t, travel, speed, scale, v + m->station_offset);
}

void sk_station_waves_release(void **state)
{
    sk_station_waves_free((sk_station_waves **)state);
}
