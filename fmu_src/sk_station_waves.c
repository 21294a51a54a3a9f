/* sk_station_waves.c -- the sea at the nonlinear model's stations (see sk_station_waves.h and
 * seakeep_model/motion/nonlinear/station_waves.py for the formulas).
 *
 * Component j: a, w, mu, eps, k, kc = k cos mu; psi_j = w t - kc travel - eps (one sin/cos
 * per call); at station i the phase phi_ij = kc x_i - psi_j, so with the precomputed
 * ac_ij = a cos(kc x_i), as_ij = a sin(kc x_i):
 *     a cos(phi_ij) = ac cos(psi) + as sin(psi),   a sin(phi_ij) = as cos(psi) - ac sin(psi).
 * Each quantity is a sum over j of a per-component coefficient times one of the two: the
 * "cos" ones (slope_rate; per basis zeta, vx, vz_rate) and the "sin" ones (slope, zeta_rate;
 * per basis vz, vx_rate).  The coefficients (the Lagrange weights folded in) depend on the
 * speed through w_e = w - kc U and are recomputed, with sum a^2 |w_e|, when it changes.
 *
 * The sums are a matrix product (stations x components) x (components x 3 + 5 M), bound by
 * the multiply-adds: the 3 + 5 M coefficient rows are independent functions of the
 * components (no sum follows from the others), the phasors cost 4 operations per station and
 * component against 3 + 5 M, and a recurrence over stations or calls would cost the same
 * complex multiplication, so the lever is the width of the SIMD lanes.  Every kernel sums each
 * station's quantity in the order of j, one station per SIMD lane (no horizontal sums);
 * setup picks one per instance (sk_station_waves_kernel):
 *
 * "avx2-fma" (x86 with GCC >= 5 or clang >= 4, chosen at run time when the CPU has AVX2 and
 *   FMA; __attribute__((target)) on its functions only, so the rest of the file and of the
 *   FMU stay baseline x86-64): four stations per 256-bit register, the tables by station
 *   quads (ac, as of stations 4q..4q + 3 side by side, the last quad padded with zeros), two
 *   quads at a time against row blocks of 6 quantities (12 accumulators in registers), the
 *   coefficients stored once by component (n, 3 + 5 M rows) and broadcast, the phasors of
 *   the 8 stations computed once per component into a scratch.  Fused multiply-adds (the
 *   products are not rounded before their additions), so the values differ from the
 *   fallback's by round-off: at most 2 (n + 5) u r sum_j |c_j| a_j for a quantity of
 *   coefficients c_j (u = 2^-53, r the ramp factor; derived and asserted in
 *   tests/test_station_waves_fast_path.py).
 * "sse2" (the fallback; the only kernel when the environment variable
 *   SK_STATION_WAVES_NO_AVX2 is set, to anything but "" or "0", when an instance is set up):
 *   two stations per SSE2 register, the tables by station pairs (the odd last station paired
 *   with zeros), the coefficients and phasors duplicated in both lanes, row blocks of 8, 4, 1.
 * "scalar" (compilers without SSE2) runs the sse2 loops lane by lane: the same values bit
 *   for bit, and the same operations in the same order as the straightforward per-station
 *   loop.
 */
#include "sk_station_waves.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* the AVX2 + FMA kernel: x86 GCC >= 5 / clang >= 4 (target attribute, __builtin_cpu_supports);
 * -DSK_SW_NO_AVX2 leaves it out */
#if defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__)) && !defined(SK_SW_NO_AVX2) \
    && !defined(__INTEL_COMPILER) \
    && ((defined(__clang__) && __clang_major__ >= 4) \
        || (!defined(__clang__) && defined(__GNUC__) && __GNUC__ >= 5))
#define SK_SW_AVX2 1
#include <immintrin.h>
#define SK_SW_TARGET __attribute__((target("avx2,fma")))
#else
#define SK_SW_AVX2 0
#endif

#include "sk_excitation.h"   /* sk_sincos_n */

#define NQC(nb) (1 + 3 * (nb))   /* cos-type quantities per station */
#define NQS(nb) (2 + 2 * (nb))   /* sin-type quantities per station */
#define DEGENERATE 1e-9

enum { KERNEL_SCALAR, KERNEL_SSE2, KERNEL_AVX2 };

struct sk_station_waves {
    int n, ns, nb, npair, nquad, kernel;
    void *mem;            /* the one allocation of the arrays below (32-byte aligned) */
    double *key;          /* (5 n + ns) copy of the components and the stations */
    double *kappa;        /* (nb) basis wave numbers */
    double *weight;       /* (nb, n) Lagrange weights */
    double *kc, *cmu;     /* (n) k cos mu, cos mu */
    double *acp, *asp;    /* sse2/scalar: (npair, n, 2) a cos / a sin of kc x_i, stations 2p,
                           * 2p + 1; avx2: (nquad, n, 4), stations 4q..4q + 3 */
    double *coef_c;       /* coefficients of a cos(phi) at coef_speed: (NQC, n, 2), each
                           * twice (sse2/scalar), or (n, NQC) (avx2) */
    double *coef_s;       /* coefficients of a sin(phi): (NQS, n, 2) or (n, NQS) */
    double *psi, *cps, *sps;   /* (n) psi_j, its cos and sin: scratch */
    double *cpd, *spd;    /* (n, 2) cos, sin of psi_j, twice (sse2/scalar): scratch */
    double *pc, *ps;      /* (n, 2) (sse2/scalar) or (n, 8) (avx2) a cos / a sin of phi of
                           * one station pair / two quads: scratch */
    double energy, energy_omega, coef_speed;
    int coef_valid;
};

/* the kernel for a new instance: avx2 when compiled in, the CPU has AVX2 and FMA and
 * SK_STATION_WAVES_NO_AVX2 is unset, "" or "0" */
static int choose_kernel(void)
{
#if SK_SW_AVX2
    const char *off = getenv("SK_STATION_WAVES_NO_AVX2");
    if (!(off && off[0] && strcmp(off, "0"))) {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return KERNEL_AVX2;
    }
#endif
#if defined(__SSE2__)
    return KERNEL_SSE2;
#else
    return KERNEL_SCALAR;
#endif
}

const char *sk_station_waves_kernel(const sk_station_waves *sw)
{
    if (!sw) return "none";
    return sw->kernel == KERNEL_AVX2 ? "avx2-fma" : sw->kernel == KERNEL_SSE2 ? "sse2" : "scalar";
}

void sk_station_waves_free(sk_station_waves **sw)
{
    if (!sw || !*sw) return;
    free((*sw)->mem);
    free(*sw);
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

/* carve the arrays out of one 32-byte aligned allocation (each a multiple of 4 doubles) */
static int allocate(sk_station_waves *s)
{
    size_t nn = (size_t)(s->n > 0 ? s->n : 1), nb = (size_t)s->nb;
    size_t ns = (size_t)(s->ns > 0 ? s->ns : 1);
    int avx = s->kernel == KERNEL_AVX2;
    size_t lanes = avx ? 1 : 2, table = avx ? 4 * (size_t)s->nquad : 2 * (size_t)s->npair;
    size_t len[15], total = 0, i;
    double **dst[15], *p;
    len[0] = 5 * nn + ns;      dst[0] = &s->key;
    len[1] = nb;               dst[1] = &s->kappa;
    len[2] = nb * nn;          dst[2] = &s->weight;
    len[3] = nn;               dst[3] = &s->kc;
    len[4] = nn;               dst[4] = &s->cmu;
    len[5] = table * nn;       dst[5] = &s->acp;
    len[6] = table * nn;       dst[6] = &s->asp;
    len[7] = lanes * (size_t)NQC(s->nb) * nn;   dst[7] = &s->coef_c;
    len[8] = lanes * (size_t)NQS(s->nb) * nn;   dst[8] = &s->coef_s;
    len[9] = nn;               dst[9] = &s->psi;
    len[10] = nn;              dst[10] = &s->cps;
    len[11] = nn;              dst[11] = &s->sps;
    len[12] = avx ? 0 : 2 * nn;   dst[12] = &s->cpd;
    len[13] = avx ? 0 : 2 * nn;   dst[13] = &s->spd;
    len[14] = (avx ? 16 : 4) * nn;   dst[14] = &s->pc;   /* pc, then ps */
    for (i = 0; i < 15; i++) total += (len[i] + 3) / 4 * 4;
    s->mem = calloc(total + 4, sizeof(double));
    if (!s->mem) return -1;
    p = (double *)(((uintptr_t)s->mem + 31) & ~(uintptr_t)31);
    for (i = 0; i < 15; i++) {
        *dst[i] = p;
        p += (len[i] + 3) / 4 * 4;
    }
    s->ps = s->pc + (avx ? 8 : 2) * nn;
    return 0;
}

int sk_station_waves_setup(sk_station_waves **sw, int n, const double *amp,
                           const double *omega, const double *heading_deg,
                           const double *phase, const double *k, int ns, const double *x,
                           int nb)
{
    const double *comp[5];
    sk_station_waves *s;
    size_t nn, i, j;
    int c;
    comp[0] = amp; comp[1] = omega; comp[2] = heading_deg; comp[3] = phase; comp[4] = k;
    if (!sw || n < 0 || ns < 0 || nb < 1 || nb > SK_SW_MAX_BASIS) return -1;
    if (*sw && same_key(*sw, n, comp, ns, x, nb)) return 0;
    sk_station_waves_free(sw);
    s = calloc(1, sizeof *s);
    if (!s) return -1;
    *sw = s;
    s->n = n; s->ns = ns; s->nb = nb; s->npair = (ns + 1) / 2; s->nquad = (ns + 3) / 4;
    s->kernel = choose_kernel();
    if (allocate(s)) {
        sk_station_waves_free(sw);
        return -1;
    }
    nn = (size_t)n;
    for (c = 0; c < 5; c++)
        if (n > 0) memcpy(s->key + (size_t)c * nn, comp[c], nn * sizeof(double));
    if (ns > 0) memcpy(s->key + 5 * nn, x, (size_t)ns * sizeof(double));
    s->energy = 0.0;
    for (j = 0; j < nn; j++) {
        double mu = heading_deg[j] * (3.14159265358979323846 / 180.0);
        s->cmu[j] = cos(mu);
        s->kc[j] = k[j] * s->cmu[j];
        s->energy += amp[j] * amp[j];
        for (i = 0; i < (size_t)ns; i++) {   /* (group i / L, component j, lane i % L) */
            double ph = s->kc[j] * x[i];
            size_t lanes = s->kernel == KERNEL_AVX2 ? 4 : 2;
            size_t at = ((i / lanes) * nn + j) * lanes + i % lanes;
            s->acp[at] = amp[j] * cos(ph);
            s->asp[at] = amp[j] * sin(ph);
        }
    }
    basis(s, k);
    s->coef_valid = 0;
    return 0;
}

/* the per-component coefficients at speed U (cos-type: slope_rate, then per basis zeta, vx,
 * vz_rate; sin-type: slope, zeta_rate, then per basis vz, vx_rate), each stored twice (both
 * lanes; sse2/scalar) or once (avx2), and sum a^2 |w_e| */
static void coefficients(sk_station_waves *s, double speed)
{
    int n = s->n, nb = s->nb, m, j;
    const double *amp = s->key, *omega = s->key + (size_t)n;
    size_t nn = (size_t)n, qc = 2 * nn, qs = 2 * nn, jc = 2, js = 2;   /* strides */
    double eo = 0.0;
#define CC(q) s->coef_c[(size_t)(q) * qc + (size_t)j * jc]
#define CS(q) s->coef_s[(size_t)(q) * qs + (size_t)j * js]
    if (s->kernel == KERNEL_AVX2) {
        qc = qs = 1;
        jc = (size_t)NQC(nb);
        js = (size_t)NQS(nb);
    }
    for (j = 0; j < n; j++) {
        double w = omega[j], kc = s->kc[j], we = w - kc * speed;
        eo += amp[j] * amp[j] * fabs(we);
        CC(0) = kc * we;
        CS(0) = -kc;
        CS(1) = we;
        for (m = 0; m < nb; m++) {
            double wm = s->weight[(size_t)m * nn + (size_t)j];
            CC(1 + 3 * m) = wm;
            CC(2 + 3 * m) = wm * w * s->cmu[j];
            CC(3 + 3 * m) = -(wm * w * we);
            CS(2 + 2 * m) = wm * w;
            CS(3 + 2 * m) = wm * w * s->cmu[j] * we;
        }
    }
#undef CC
#undef CS
    if (s->kernel != KERNEL_AVX2) {
        for (j = 0; j < 2 * NQC(nb) * n; j += 2) s->coef_c[j + 1] = s->coef_c[j];
        for (j = 0; j < 2 * NQS(nb) * n; j += 2) s->coef_s[j + 1] = s->coef_s[j];
    }
    s->energy_omega = eo;
    s->coef_speed = speed;
    s->coef_valid = 1;
}

/* acc[2 r + l] = sum_j c[r][j][l] p[j][l] for the rows r of a block (row stride 2 n) and both
 * lanes l, in the order of j: blocks of 8, 4 and 1 rows (all the accumulators in registers) */
#if defined(__SSE2__)
#define SW_ZERO(r) __m128d a##r = _mm_setzero_pd()
#define SW_MAC(r) a##r = _mm_add_pd(a##r, _mm_mul_pd(_mm_load_pd(c + (r) * st + j), vp))
#define SW_STORE(r) _mm_storeu_pd(acc + 2 * (r), a##r)
static void block8(int n, const double *c, const double *p, double *acc)
{
    size_t st = 2 * (size_t)n, j;
    SW_ZERO(0); SW_ZERO(1); SW_ZERO(2); SW_ZERO(3);
    SW_ZERO(4); SW_ZERO(5); SW_ZERO(6); SW_ZERO(7);
    for (j = 0; j < st; j += 2) {
        __m128d vp = _mm_load_pd(p + j);
        SW_MAC(0); SW_MAC(1); SW_MAC(2); SW_MAC(3);
        SW_MAC(4); SW_MAC(5); SW_MAC(6); SW_MAC(7);
    }
    SW_STORE(0); SW_STORE(1); SW_STORE(2); SW_STORE(3);
    SW_STORE(4); SW_STORE(5); SW_STORE(6); SW_STORE(7);
}

static void block4(int n, const double *c, const double *p, double *acc)
{
    size_t st = 2 * (size_t)n, j;
    SW_ZERO(0); SW_ZERO(1); SW_ZERO(2); SW_ZERO(3);
    for (j = 0; j < st; j += 2) {
        __m128d vp = _mm_load_pd(p + j);
        SW_MAC(0); SW_MAC(1); SW_MAC(2); SW_MAC(3);
    }
    SW_STORE(0); SW_STORE(1); SW_STORE(2); SW_STORE(3);
}

static void block1(int n, const double *c, const double *p, double *acc)
{
    size_t st = 2 * (size_t)n, j;
    SW_ZERO(0);
    for (j = 0; j < st; j += 2) {
        __m128d vp = _mm_load_pd(p + j);
        SW_MAC(0);
    }
    SW_STORE(0);
}
#undef SW_ZERO
#undef SW_MAC
#undef SW_STORE

/* pc, ps (n, 2) of one station pair from its ac, as and the duplicated phasors */
static void pair_phases(int n, const double *ac, const double *as, const double *cpd,
                        const double *spd, double *pc, double *ps)
{
    size_t j, st = 2 * (size_t)n;
    for (j = 0; j < st; j += 2) {
        __m128d c = _mm_load_pd(ac + j), s = _mm_load_pd(as + j);
        __m128d cp = _mm_load_pd(cpd + j), sp = _mm_load_pd(spd + j);
        _mm_store_pd(pc + j, _mm_add_pd(_mm_mul_pd(c, cp), _mm_mul_pd(s, sp)));
        _mm_store_pd(ps + j, _mm_sub_pd(_mm_mul_pd(s, cp), _mm_mul_pd(c, sp)));
    }
}
#else
static void block_rows(int rows, int n, const double *c, const double *p, double *acc)
{
    size_t st = 2 * (size_t)n, j;
    int r, l;
    for (r = 0; r < rows; r++)
        for (l = 0; l < 2; l++) {
            double a = 0.0;
            for (j = 0; j < st; j += 2) a += c[(size_t)r * st + j + l] * p[j + l];
            acc[2 * r + l] = a;
        }
}
static void block8(int n, const double *c, const double *p, double *acc)
{
    block_rows(8, n, c, p, acc);
}
static void block4(int n, const double *c, const double *p, double *acc)
{
    block_rows(4, n, c, p, acc);
}
static void block1(int n, const double *c, const double *p, double *acc)
{
    block_rows(1, n, c, p, acc);
}

static void pair_phases(int n, const double *ac, const double *as, const double *cpd,
                        const double *spd, double *pc, double *ps)
{
    size_t j, st = 2 * (size_t)n;
    for (j = 0; j < st; j++) {
        pc[j] = ac[j] * cpd[j] + as[j] * spd[j];
        ps[j] = as[j] * cpd[j] - ac[j] * spd[j];
    }
}
#endif

/* all rows (nrows, stride 2 n) of coef against p: blocks of 8, then 4, then single rows */
static void row_sums(int nrows, int n, const double *coef, const double *p, double *acc)
{
    int r = 0;
    size_t st = 2 * (size_t)n;
    for (; r + 8 <= nrows; r += 8) block8(n, coef + (size_t)r * st, p, acc + 2 * r);
    for (; r + 4 <= nrows; r += 4) block4(n, coef + (size_t)r * st, p, acc + 2 * r);
    for (; r < nrows; r++) block1(n, coef + (size_t)r * st, p, acc + 2 * r);
}

#if SK_SW_AVX2
/* the avx2 kernel.  acc[8 r + 4 q + l] (two quads) or acc[4 r + l] (one) = sum_j c[j][r]
 * p[j][4 q + l] for the rows r of a block (c: stride nr per component) and the lanes l of
 * quad q, in the order of j (fused multiply-adds): blocks of 6, 4, 2, 1 rows (two quads) or
 * 12, 4, 1 (one), all the accumulators in registers (at most 12 of the 16) */
#define AX_REP1(X) X(0)
#define AX_REP2(X) X(0) X(1)
#define AX_REP4(X) X(0) X(1) X(2) X(3)
#define AX_REP6(X) X(0) X(1) X(2) X(3) X(4) X(5)
#define AX_REP12(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11)
#define AX_ZERO2(r) __m256d a##r##_0 = _mm256_setzero_pd(), a##r##_1 = _mm256_setzero_pd();
#define AX_MAC2(r) {                                                                         \
        __m256d cb = _mm256_broadcast_sd(cj + (r));                                          \
        a##r##_0 = _mm256_fmadd_pd(cb, p0, a##r##_0);                                        \
        a##r##_1 = _mm256_fmadd_pd(cb, p1, a##r##_1);                                        \
    }
#define AX_STORE2(r) _mm256_storeu_pd(acc + 8 * (r), a##r##_0);                               \
    _mm256_storeu_pd(acc + 8 * (r) + 4, a##r##_1);
#define AX_BLOCK2(NAME, REP)                                                                 \
    static SK_SW_TARGET void NAME(size_t nn, size_t nr, const double *c, const double *p,    \
                                  double *acc)                                               \
    {                                                                                        \
        size_t j;                                                                            \
        const double *cj = c;                                                                \
        REP(AX_ZERO2)                                                                        \
        for (j = 0; j < nn; j++) {                                                           \
            __m256d p0 = _mm256_load_pd(p + 8 * j), p1 = _mm256_load_pd(p + 8 * j + 4);      \
            REP(AX_MAC2)                                                                     \
            cj += nr;                                                                        \
        }                                                                                    \
        REP(AX_STORE2)                                                                       \
    }
#define AX_ZERO1(r) __m256d a##r = _mm256_setzero_pd();
#define AX_MAC1(r) a##r = _mm256_fmadd_pd(_mm256_broadcast_sd(cj + (r)), p0, a##r);
#define AX_STORE1(r) _mm256_storeu_pd(acc + 4 * (r), a##r);
#define AX_BLOCK1(NAME, REP)                                                                 \
    static SK_SW_TARGET void NAME(size_t nn, size_t nr, const double *c, const double *p,    \
                                  double *acc)                                               \
    {                                                                                        \
        size_t j;                                                                            \
        const double *cj = c;                                                                \
        REP(AX_ZERO1)                                                                        \
        for (j = 0; j < nn; j++) {                                                           \
            __m256d p0 = _mm256_load_pd(p + 8 * j);                                           \
            REP(AX_MAC1)                                                                     \
            cj += nr;                                                                        \
        }                                                                                    \
        REP(AX_STORE1)                                                                       \
    }
AX_BLOCK2(ax_rows6x2, AX_REP6)
AX_BLOCK2(ax_rows4x2, AX_REP4)
AX_BLOCK2(ax_rows2x2, AX_REP2)
AX_BLOCK2(ax_rows1x2, AX_REP1)
AX_BLOCK1(ax_rows12x1, AX_REP12)
AX_BLOCK1(ax_rows4x1, AX_REP4)
AX_BLOCK1(ax_rows1x1, AX_REP1)

/* all rows (coef: n x nrows) against the phasors of nq = 1 or 2 quads */
static SK_SW_TARGET void ax_row_sums(int nq, int nrows, size_t nn, const double *coef,
                                     const double *p, double *acc)
{
    int r = 0;
    size_t nr = (size_t)nrows;
    if (nq == 2) {
        for (; r + 6 <= nrows; r += 6) ax_rows6x2(nn, nr, coef + r, p, acc + 8 * r);
        for (; r + 4 <= nrows; r += 4) ax_rows4x2(nn, nr, coef + r, p, acc + 8 * r);
        for (; r + 2 <= nrows; r += 2) ax_rows2x2(nn, nr, coef + r, p, acc + 8 * r);
        for (; r < nrows; r++) ax_rows1x2(nn, nr, coef + r, p, acc + 8 * r);
    } else {
        for (; r + 12 <= nrows; r += 12) ax_rows12x1(nn, nr, coef + r, p, acc + 4 * r);
        for (; r + 4 <= nrows; r += 4) ax_rows4x1(nn, nr, coef + r, p, acc + 4 * r);
        for (; r < nrows; r++) ax_rows1x1(nn, nr, coef + r, p, acc + 4 * r);
    }
}

/* pc, ps (n, 8) of nq = 1 or 2 quads (tables ac, as at stride 4 n) from cos, sin psi_j */
static SK_SW_TARGET void ax_quad_phases(int nq, size_t nn, const double *ac, const double *as,
                                        const double *cps, const double *sps, double *pc,
                                        double *ps)
{
    size_t j;
    const double *ac1 = ac + 4 * nn, *as1 = as + 4 * nn;
    if (nq == 2) {
        for (j = 0; j < nn; j++) {
            __m256d cp = _mm256_broadcast_sd(cps + j), sp = _mm256_broadcast_sd(sps + j);
            __m256d c0 = _mm256_load_pd(ac + 4 * j), s0 = _mm256_load_pd(as + 4 * j);
            __m256d c1 = _mm256_load_pd(ac1 + 4 * j), s1 = _mm256_load_pd(as1 + 4 * j);
            _mm256_store_pd(pc + 8 * j, _mm256_fmadd_pd(c0, cp, _mm256_mul_pd(s0, sp)));
            _mm256_store_pd(pc + 8 * j + 4, _mm256_fmadd_pd(c1, cp, _mm256_mul_pd(s1, sp)));
            _mm256_store_pd(ps + 8 * j, _mm256_fmsub_pd(s0, cp, _mm256_mul_pd(c0, sp)));
            _mm256_store_pd(ps + 8 * j + 4, _mm256_fmsub_pd(s1, cp, _mm256_mul_pd(c1, sp)));
        }
    } else {
        for (j = 0; j < nn; j++) {
            __m256d cp = _mm256_broadcast_sd(cps + j), sp = _mm256_broadcast_sd(sps + j);
            __m256d c0 = _mm256_load_pd(ac + 4 * j), s0 = _mm256_load_pd(as + 4 * j);
            _mm256_store_pd(pc + 8 * j, _mm256_fmadd_pd(c0, cp, _mm256_mul_pd(s0, sp)));
            _mm256_store_pd(ps + 8 * j, _mm256_fmsub_pd(s0, cp, _mm256_mul_pd(c0, sp)));
        }
    }
}

#undef AX_REP1
#undef AX_REP2
#undef AX_REP4
#undef AX_REP6
#undef AX_REP12
#undef AX_ZERO2
#undef AX_MAC2
#undef AX_STORE2
#undef AX_BLOCK2
#undef AX_ZERO1
#undef AX_MAC1
#undef AX_STORE1
#undef AX_BLOCK1
#endif

/* the outputs of stations first + l (l < lanes, first + l < ns) from their sums
 * (acc[lanes r + l] of row r) */
static inline void group_outputs(int first, int lanes, int ns, int nb, double scale,
                                 const double *accc, const double *accs, double *out)
{
    int l, m, nq = 3 + 5 * nb;
    for (l = 0; l < lanes && first + l < ns; l++) {
        double *o = out + nb + 2 + (size_t)(first + l) * (size_t)nq;
        o[0] = scale * accs[l];               /* slope */
        o[1] = scale * accs[lanes + l];       /* zeta_rate */
        o[2] = scale * accc[l];               /* slope_rate */
        for (m = 0; m < nb; m++) {
            double *b = o + 3 + 5 * m;
            b[0] = scale * accc[lanes * (1 + 3 * m) + l];   /* zeta */
            b[1] = scale * accs[lanes * (2 + 2 * m) + l];   /* vz */
            b[2] = scale * accc[lanes * (2 + 3 * m) + l];   /* vx */
            b[3] = scale * accc[lanes * (3 + 3 * m) + l];   /* vz_rate */
            b[4] = scale * accs[lanes * (3 + 2 * m) + l];   /* vx_rate */
        }
    }
}

void sk_station_waves_eval(sk_station_waves *s, double t, double travel, double speed,
                           double scale, double *out)
{
    int n = s->n, ns = s->ns, nb = s->nb, nqc = NQC(nb), nqs = NQS(nb);
    int p, j, m;
    const double *omega = s->key + (size_t)n, *phase = s->key + 3 * (size_t)n;
    size_t nn = (size_t)n;
    if (!s->coef_valid || s->coef_speed != speed) coefficients(s, speed);
    for (m = 0; m < nb; m++) out[m] = s->kappa[m];
    out[nb] = s->energy;
    out[nb + 1] = s->energy_omega;
    for (j = 0; j < n; j++) s->psi[j] = omega[j] * t - s->kc[j] * travel - phase[j];
    sk_sincos_n(n, s->psi, s->sps, s->cps);
#if SK_SW_AVX2
    if (s->kernel == KERNEL_AVX2) {
        for (p = 0; p < s->nquad; p += 2) {   /* two quads at a time, the odd last one alone */
            double accc[8 * NQC(SK_SW_MAX_BASIS)], accs[8 * NQS(SK_SW_MAX_BASIS)];
            int nq = p + 2 <= s->nquad ? 2 : 1;
            ax_quad_phases(nq, nn, s->acp + (size_t)p * 4 * nn, s->asp + (size_t)p * 4 * nn,
                           s->cps, s->sps, s->pc, s->ps);
            ax_row_sums(nq, nqc, nn, s->coef_c, s->pc, accc);
            ax_row_sums(nq, nqs, nn, s->coef_s, s->ps, accs);
            group_outputs(4 * p, 4 * nq, ns, nb, scale, accc, accs, out);
        }
        return;
    }
#endif
    for (j = 0; j < n; j++) {
        s->cpd[2 * j] = s->cpd[2 * j + 1] = s->cps[j];
        s->spd[2 * j] = s->spd[2 * j + 1] = s->sps[j];
    }
    for (p = 0; p < s->npair; p++) {
        double accc[2 * NQC(SK_SW_MAX_BASIS)], accs[2 * NQS(SK_SW_MAX_BASIS)];
        pair_phases(n, s->acp + (size_t)p * 2 * nn, s->asp + (size_t)p * 2 * nn, s->cpd,
                    s->spd, s->pc, s->ps);
        row_sums(nqc, n, s->coef_c, s->pc, accc);
        row_sums(nqs, n, s->coef_s, s->ps, accs);
        group_outputs(2 * p, 2, ns, nb, scale, accc, accs, out);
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
