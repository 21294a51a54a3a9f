/* sk_excitation.c -- wave runtime of the FMU (see sk_excitation.h).
 *
 * Each wave component j (amplitude a, frequency w, heading mu, phase eps, wave number k)
 * has the elevation, in axes moving with the ship (x forward, y starboard),
 *     zeta_j(x, y, t) = a cos(k ((x + X(t)) cos mu + y sin mu) - w t + eps)
 * where X(t) is the distance the ship has travelled (X = U t at constant speed, so the
 * argument is k(x cos mu + y sin mu) - we t + eps with we = w - k U cos mu).  With
 * psi = w t - k X(t) cos mu - eps, the elevation at the origin is a cos(psi) and the
 * excitation (complex amplitude Xj per unit wave amplitude, phase as a lead over the
 * elevation at the origin) is
 *     F_j(t) = a Re{Xj e^{i psi}} = a (Re Xj cos psi - Im Xj sin psi).
 * Interpolation exactly as seakeep_model/motion/excitation.py (see its docstring for why):
 * cubic Hermite in omega, real and imaginary parts separately, with the three-point slope
 * at interior nodes and the secant slope at the end nodes (first value held below the
 * grid, zero above it); heading: a full-circle table (last - first >= 360)
 * wraps mu into [first, first + 360), otherwise mu is wrapped to (-180, 180] with the
 * port/starboard mirror X(-mu) = diag(1,-1,1,-1,1,-1) X(mu) for a table starting at >= 0;
 * linear in heading and speed with the end values held (bilinear weights on the
 * omega-interpolated values).
 * The regular-wave inputs (wave.amplitude, wave.omega, wave.heading) add one component with
 * eps = 0; an amplitude or a frequency of 0 means no regular wave.
 */
#include "sk_excitation.h"

#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>   /* two lanes of the same IEEE operations: results as the scalar code */
#endif

double sk_wave_number(double omega, double g, double depth)
{
    double k0 = omega * omega / g, k;
    int i;
    if (!(depth < HUGE_VAL) || k0 * depth > 20.0) return k0;   /* tanh(20) = 1 - 8e-18 */
    k = k0 / sqrt(tanh(k0 * depth));                         /* good first guess */
    for (i = 0; i < 50; i++) {
        double th = tanh(k * depth);
        double f = g * k * th - omega * omega;
        double df = g * th + g * k * depth * (1.0 - th * th);
        double dk = f / df;
        k -= dk;
        if (fabs(dk) <= 1e-15 * k) break;
    }
    return k;
}

/* index i and weight t of x in the increasing grid (n points), clamped at the edges */
static void bracket(const double *grid, int n, double x, int *i, double *t)
{
    int lo = 0, hi = n - 1;
    if (n == 1 || x <= grid[0]) { *i = 0; *t = 0.0; return; }
    if (x >= grid[n - 1]) { *i = n - 2; *t = 1.0; return; }
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (grid[mid] <= x) lo = mid; else hi = mid;
    }
    *i = lo;
    *t = (x - grid[lo]) / (grid[lo + 1] - grid[lo]);
}

/* dx/dw at node i of one table column x (stride 6 between frequencies), as _omega_slope in
 * excitation.py: three-point slope inside, secant at the two ends, 0 for a single node */
static double omega_slope(const double *om, int n, const double *x, int i)
{
    double hl, hr, dr, dl;
    if (n == 1) return 0.0;
    if (i == 0) return (x[6] - x[0]) / (om[1] - om[0]);
    if (i == n - 1) return (x[6 * (n - 1)] - x[6 * (n - 2)]) / (om[n - 1] - om[n - 2]);
    hl = om[i] - om[i - 1];
    hr = om[i + 1] - om[i];
    dr = (x[6 * (i + 1)] - x[6 * i]) / hr;
    dl = (x[6 * i] - x[6 * (i - 1)]) / hl;
    return (dr * hl + dl * hr) / (hl + hr);
}

void sk_excitation_lookup(const sk_model *m, double omega, double heading_deg, double speed,
                          double re[6], double im[6])
{
    int iw, ih, is, iw1, j, b, c;
    double tw, th, ts, mu, r, h0, sign_lat = 1.0;
    double t2, t3, b00, b10, b01, b11, hw;

    for (j = 0; j < 6; j++) { re[j] = 0.0; im[j] = 0.0; }
    if (omega > m->omega[m->nw - 1]) return;     /* short waves: no force */
    h0 = m->heading_deg[0];
    if (m->heading_deg[m->nh - 1] - h0 >= 360.0 - 1e-9) {   /* full circle: wrap into it */
        r = fmod(heading_deg - h0, 360.0);
        if (r < 0.0) r += 360.0;
        mu = h0 + r;
    } else {
        r = fmod(180.0 - heading_deg, 360.0);    /* wrap mu to (-180, 180] */
        if (r < 0.0) r += 360.0;
        mu = 180.0 - r;
        if (h0 >= 0.0 && mu < 0.0) {             /* half circle: port/starboard mirror */
            mu = -mu;
            sign_lat = -1.0;
        }
    }
    bracket(m->omega, m->nw, omega, &iw, &tw);
    bracket(m->heading_deg, m->nh, mu, &ih, &th);
    bracket(m->speed, m->ns, speed, &is, &ts);
    iw1 = m->nw == 1 ? 0 : iw + 1;
    hw = m->omega[iw1] - m->omega[iw];
    t2 = tw * tw;
    t3 = t2 * tw;
    b00 = 2.0 * t3 - 3.0 * t2 + 1.0;             /* cubic Hermite basis */
    b10 = t3 - 2.0 * t2 + tw;
    b01 = 3.0 * t2 - 2.0 * t3;
    b11 = t3 - t2;
    for (c = 0; c < 2; c++) {
        double wc = c ? ts : 1.0 - ts;
        int s = m->ns == 1 ? 0 : is + c;
        if (wc == 0.0) continue;
        for (b = 0; b < 2; b++) {
            double wb = b ? th : 1.0 - th;
            int h = m->nh == 1 ? 0 : ih + b;
            long col = ((long)s * m->nh + h) * m->nw * 6;   /* (s, h, w = 0, dof 0) */
            double wt = wc * wb;
            for (j = 0; j < 6; j++) {
                const double *xr = m->exc_re + col + j, *xi = m->exc_im + col + j;
                double r0 = xr[6 * iw], r1 = xr[6 * iw1], i0 = xi[6 * iw], i1 = xi[6 * iw1];
                double sr0 = omega_slope(m->omega, m->nw, xr, iw);
                double sr1 = omega_slope(m->omega, m->nw, xr, iw1);
                double si0 = omega_slope(m->omega, m->nw, xi, iw);
                double si1 = omega_slope(m->omega, m->nw, xi, iw1);
                re[j] += wt * (b00 * r0 + b10 * (hw * sr0) + b01 * r1 + b11 * (hw * sr1));
                im[j] += wt * (b00 * i0 + b10 * (hw * si0) + b01 * i1 + b11 * (hw * si1));
            }
        }
    }
    for (j = 1; j < 6; j += 2) { re[j] *= sign_lat; im[j] *= sign_lat; }
}

/* sin and cos by Cody-Waite reduction (pi/2 = P1 + P1T, P1 of 33 bits, so fn * P1 is exact
 * for |fn| < 2^20) and the fdlibm kernels on [-pi/4, pi/4]; libm for larger |x|. */
static void sincos_fast(double x, double *s, double *c)
{
    static const double P1 = 1.57079632673412561417e+00, P1T = 6.07710050650619224932e-11;
    static const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
        S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
        S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    static const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
        C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
        C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    double y, fn, r, z, sr, cr;
    long n;
    unsigned long q;
    if (!(fabs(x) < 8.0e5)) { *s = sin(x); *c = cos(x); return; }
    y = x * 0.63661977236758134308;                      /* x / (pi/2) */
    n = (long)(y + (y >= 0.0 ? 0.5 : -0.5));             /* nearest integer (ties away) */
    fn = (double)n;
    r = (x - fn * P1) - fn * P1T;
    z = r * r;
    sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    cr = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    q = (unsigned long)n & 3u;
    if (q == 0) { *s = sr; *c = cr; }
    else if (q == 1) { *s = cr; *c = -sr; }
    else if (q == 2) { *s = -sr; *c = -cr; }
    else { *s = -cr; *c = sr; }
}

void sk_sincos(double x, double *s, double *c) { sincos_fast(x, s, c); }

#if defined(__SSE2__)
/* a constant in both lanes, in memory (an operand of the instruction, no broadcast) */
typedef union { double d[2]; __m128d v; } sk_pair;
#define SK_PAIR(name, x) static const sk_pair name = {{x, x}}

/* sincos_fast of two arguments in the lanes of an SSE2 register: the same operations in the
 * same order (no FMA: SSE2 has none), the quadrant by exact selections and sign flips, so
 * each lane is bit for bit sincos_fast of its argument (tests/test_fmu_fast_paths.py). */
static void sincos_fast2(__m128d x, __m128d *s, __m128d *c)
{
    SK_PAIR(TWO_OVER_PI, 0.63661977236758134308);
    SK_PAIR(P1, 1.57079632673412561417e+00);
    SK_PAIR(P1T, 6.07710050650619224932e-11);
    SK_PAIR(S1, -1.66666666666666324348e-01); SK_PAIR(S2, 8.33333333332248946124e-03);
    SK_PAIR(S3, -1.98412698298579493134e-04); SK_PAIR(S4, 2.75573137070700676789e-06);
    SK_PAIR(S5, -2.50507602534068634195e-08); SK_PAIR(S6, 1.58969099521155010221e-10);
    SK_PAIR(C1, 4.16666666666666019037e-02); SK_PAIR(C2, -1.38888888888741095749e-03);
    SK_PAIR(C3, 2.48015872894767294178e-05); SK_PAIR(C4, -2.75573143513906633035e-07);
    SK_PAIR(C5, 2.08757232129817482790e-09); SK_PAIR(C6, -1.13596475577881948265e-11);
    SK_PAIR(HALF, 0.5);
    SK_PAIR(ONE, 1.0);
    SK_PAIR(SIGN, -0.0);
    __m128d y, fn, r, z, sr, cr, swap, ss, cc;
    __m128i ni, q1, q2, q3;
    y = _mm_mul_pd(x, TWO_OVER_PI.v);
    /* nearest integer, ties away from 0: y + copysign(0.5, y) truncated (|n| < 2^31) */
    ni = _mm_cvttpd_epi32(_mm_add_pd(y, _mm_or_pd(HALF.v, _mm_and_pd(y, SIGN.v))));
    fn = _mm_cvtepi32_pd(ni);
    r = _mm_sub_pd(_mm_sub_pd(x, _mm_mul_pd(fn, P1.v)), _mm_mul_pd(fn, P1T.v));
    z = _mm_mul_pd(r, r);
    sr = _mm_add_pd(S5.v, _mm_mul_pd(z, S6.v));
    sr = _mm_add_pd(S4.v, _mm_mul_pd(z, sr));
    sr = _mm_add_pd(S3.v, _mm_mul_pd(z, sr));
    sr = _mm_add_pd(S2.v, _mm_mul_pd(z, sr));
    sr = _mm_add_pd(S1.v, _mm_mul_pd(z, sr));
    sr = _mm_add_pd(r, _mm_mul_pd(_mm_mul_pd(r, z), sr));
    cr = _mm_add_pd(C5.v, _mm_mul_pd(z, C6.v));
    cr = _mm_add_pd(C4.v, _mm_mul_pd(z, cr));
    cr = _mm_add_pd(C3.v, _mm_mul_pd(z, cr));
    cr = _mm_add_pd(C2.v, _mm_mul_pd(z, cr));
    cr = _mm_add_pd(C1.v, _mm_mul_pd(z, cr));
    cr = _mm_add_pd(_mm_sub_pd(ONE.v, _mm_mul_pd(HALF.v, z)), _mm_mul_pd(_mm_mul_pd(z, z), cr));
    /* q = n & 3: odd q swaps sin and cos; q & 2 negates sin; (q + 1) & 2 negates cos */
    q1 = _mm_cmpeq_epi32(_mm_and_si128(ni, _mm_set1_epi32(1)), _mm_set1_epi32(1));
    swap = _mm_castsi128_pd(_mm_unpacklo_epi32(q1, q1));       /* 64-bit lane masks */
    q2 = _mm_slli_epi32(_mm_and_si128(ni, _mm_set1_epi32(2)), 30);          /* bit 31 */
    q3 = _mm_slli_epi32(_mm_and_si128(_mm_add_epi32(ni, _mm_set1_epi32(1)),
                                      _mm_set1_epi32(2)), 30);
    ss = _mm_or_pd(_mm_and_pd(swap, cr), _mm_andnot_pd(swap, sr));
    cc = _mm_or_pd(_mm_and_pd(swap, sr), _mm_andnot_pd(swap, cr));
    *s = _mm_xor_pd(ss, _mm_castsi128_pd(_mm_unpacklo_epi32(_mm_setzero_si128(), q2)));
    *c = _mm_xor_pd(cc, _mm_castsi128_pd(_mm_unpacklo_epi32(_mm_setzero_si128(), q3)));
}
#endif

void sk_sincos_n(int n, const double *x, double *s, double *c)
{
    int j = 0;
#if defined(__SSE2__)
    for (; j + 1 < n; j += 2) {
        __m128d vx = _mm_loadu_pd(x + j), ax = _mm_andnot_pd(_mm_set1_pd(-0.0), vx);
        if (_mm_movemask_pd(_mm_cmplt_pd(ax, _mm_set1_pd(8.0e5))) == 3) {   /* both (not NaN) */
            __m128d vs, vc;
            sincos_fast2(vx, &vs, &vc);
            _mm_storeu_pd(s + j, vs);
            _mm_storeu_pd(c + j, vc);
        } else {
            sincos_fast(x[j], s + j, c + j);
            sincos_fast(x[j + 1], s + j + 1, c + j + 1);
        }
    }
#endif
    for (; j < n; j++) sincos_fast(x[j], s + j, c + j);
}

/* add one component's excitation and elevations into the accumulators: amplitude a, phase
 * psi = w t - kc travel - eps (kc = k cos mu), axre/axim = a X (6), apc/aps (npoints) = a cos,
 * a sin of the point's phase k (x cos mu + y sin mu); the elevation at a point is
 * a cos(k (x cos mu + y sin mu) - psi). */
static void add_component(int npoints, double a, double psi, const double *axre,
                          const double *axim, const double *apc, const double *aps,
                          double force[6], double *elev0, double *elev_pts)
{
    double cp, sp;
    int j, q;
    sincos_fast(psi, &sp, &cp);
    for (j = 0; j < 6; j++) force[j] += axre[j] * cp - axim[j] * sp;
    *elev0 += a * cp;
    for (q = 0; q < npoints; q++) elev_pts[q] += apc[q] * cp + aps[q] * sp;
}

/* a X, a cos/sin of the points' phases and k cos mu of one component */
static void component_terms(const sk_model *m, int npoints, double a, double mu_deg, double k,
                            double *axre, double *axim, double *apc, double *aps, double *kc)
{
    double mu = mu_deg * (3.14159265358979323846 / 180.0), cmu = cos(mu), smu = sin(mu);
    int j, q;
    for (j = 0; j < 6; j++) { axre[j] *= a; axim[j] *= a; }
    for (q = 0; q < npoints; q++) {
        double x = m->point_xy[2 * q], y = m->point_xy[2 * q + 1], ph = k * (x * cmu + y * smu);
        apc[q] = a * cos(ph);
        aps[q] = a * sin(ph);
    }
    *kc = k * cmu;
}

void sk_sea_announce_step(sk_sea *sea, double t1, double x1, double t2, double x2, double dt,
                          double speed)
{
    sea->an_t1 = t1; sea->an_x1 = x1; sea->an_t2 = t2; sea->an_x2 = x2;
    sea->an_dt = dt; sea->an_speed = speed;
    sea->an_valid = 1;
}

/* psi[j] = w[j] t - kc[j] x - eps[j] */
static void phases(int n, const double *w, const double *kc, const double *eps, double t,
                   double x, double *psi)
{
    int j = 0;
#if defined(__SSE2__)
    __m128d vt = _mm_set1_pd(t), vx = _mm_set1_pd(x);
    for (; j + 1 < n; j += 2)
        _mm_storeu_pd(psi + j, _mm_sub_pd(_mm_sub_pd(_mm_mul_pd(_mm_loadu_pd(w + j), vt),
                                                     _mm_mul_pd(_mm_loadu_pd(kc + j), vx)),
                                          _mm_loadu_pd(eps + j)));
#endif
    for (; j < n; j++) psi[j] = w[j] * t - kc[j] * x - eps[j];
}

/* cw + i sw = (c + i s) e^{-i d}, d the angle of (rc, rs): cos(psi - d), sin(psi - d) */
static void rotate_back(int n, const double *c, const double *s, const double *rc,
                        const double *rs, double *cw, double *sw)
{
    int j = 0;
#if defined(__SSE2__)
    for (; j + 1 < n; j += 2) {
        __m128d c2 = _mm_loadu_pd(c + j), s2 = _mm_loadu_pd(s + j);
        __m128d r = _mm_loadu_pd(rc + j), q = _mm_loadu_pd(rs + j);
        _mm_storeu_pd(cw + j, _mm_add_pd(_mm_mul_pd(c2, r), _mm_mul_pd(s2, q)));
        _mm_storeu_pd(sw + j, _mm_sub_pd(_mm_mul_pd(s2, r), _mm_mul_pd(c2, q)));
    }
#endif
    for (; j < n; j++) {
        cw[j] = c[j] * rc[j] + s[j] * rs[j];
        sw[j] = s[j] * rc[j] - c[j] * rs[j];
    }
}

/* cos, sin of psi_j = w_j t - kc_j travel - eps_j for every component: kept from an earlier
 * fill at this (t, travel), or by rotation from those of the announced t2, or directly */
static void phasors(sk_sea *sea, double t, double travel, const double **cv, const double **sv)
{
    int j, n = sea->n;
    if (sea->ph_valid && t == sea->ph_t && travel == sea->ph_x) {
        *cv = sea->cq; *sv = sea->sq;
        return;
    }
    if (sea->an_valid && t == sea->an_t1 && travel == sea->an_x1) {
        double t2 = sea->an_t2, x2 = sea->an_x2;
        if (!sea->rot_valid || sea->rot_dt != sea->an_dt || sea->rot_speed != sea->an_speed) {
            for (j = 0; j < n; j++)   /* psi(t2) - psi(t1) = (w - kc U) dt */
                sincos_fast((sea->omega[j] - sea->kc[j] * sea->an_speed) * sea->an_dt,
                            &sea->rs[j], &sea->rc[j]);
            sea->rot_dt = sea->an_dt;
            sea->rot_speed = sea->an_speed;
            sea->rot_valid = 1;
        }
        phases(n, sea->omega, sea->kc, sea->phase, t2, x2, sea->cw);   /* cw: scratch */
        sk_sincos_n(n, sea->cw, sea->sq, sea->cq);
        rotate_back(n, sea->cq, sea->sq, sea->rc, sea->rs, sea->cw, sea->sw);
        sea->ph_t = t2;
        sea->ph_x = x2;
        sea->ph_valid = 1;
        sea->an_valid = 0;
        *cv = sea->cw; *sv = sea->sw;
        return;
    }
    phases(n, sea->omega, sea->kc, sea->phase, t, travel, sea->cw);   /* cw: scratch */
    sk_sincos_n(n, sea->cw, sea->sw, sea->cw);
    *cv = sea->cw; *sv = sea->sw;
}

/* sum_j a[j] c[j] + b[j] s[j] over the n irregular components (the hot loop of the FMU):
 * two partial sums, of the even and of the odd j, each in the order of j, added at the end
 * (so the SSE2 code, one partial sum per lane, gives bit for bit the scalar results). */
#if !defined(__SSE2__)
static double row_sum(int n, const double *a, const double *b, const double *c,
                      const double *s)
{
    int j;
    double even = 0.0, odd = 0.0;
    for (j = 0; j + 1 < n; j += 2) {
        even += a[j] * c[j] + b[j] * s[j];
        odd += a[j + 1] * c[j + 1] + b[j + 1] * s[j + 1];
    }
    if (j < n) even += a[j] * c[j] + b[j] * s[j];
    return even + odd;
}
#endif

/* row_sum of three rows (a[r], b[r]) at once (the phasors loaded once for the three) */
static void row_sums3(int n, const double *const a[3], const double *const b[3],
                      const double *c, const double *s, double out[3])
{
#if defined(__SSE2__)
    int j = 0, r;
    __m128d acc0 = _mm_setzero_pd(), acc1 = _mm_setzero_pd(), acc2 = _mm_setzero_pd();
    const double *a0 = a[0], *a1 = a[1], *a2 = a[2], *b0 = b[0], *b1 = b[1], *b2 = b[2];
    double lanes[6];
    for (; j + 1 < n; j += 2) {
        __m128d vc = _mm_loadu_pd(c + j), vs = _mm_loadu_pd(s + j);
        acc0 = _mm_add_pd(acc0, _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a0 + j), vc),
                                           _mm_mul_pd(_mm_loadu_pd(b0 + j), vs)));
        acc1 = _mm_add_pd(acc1, _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a1 + j), vc),
                                           _mm_mul_pd(_mm_loadu_pd(b1 + j), vs)));
        acc2 = _mm_add_pd(acc2, _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(a2 + j), vc),
                                           _mm_mul_pd(_mm_loadu_pd(b2 + j), vs)));
    }
    _mm_storeu_pd(lanes, acc0);
    _mm_storeu_pd(lanes + 2, acc1);
    _mm_storeu_pd(lanes + 4, acc2);
    for (r = 0; r < 3; r++) {
        double even = lanes[2 * r], odd = lanes[2 * r + 1];
        if (j < n) even += a[r][j] * c[j] + b[r][j] * s[j];
        out[r] = even + odd;
    }
#else
    int r;
    for (r = 0; r < 3; r++) out[r] = row_sum(n, a[r], b[r], c, s);
#endif
}

/* sum_j a[j] c[j], as row_sum */
static double row_sum_cos(int n, const double *a, const double *c)
{
    int j = 0;
    double even, odd;
#if defined(__SSE2__)
    __m128d acc = _mm_setzero_pd();
    double lanes[2];
    for (; j + 1 < n; j += 2)
        acc = _mm_add_pd(acc, _mm_mul_pd(_mm_loadu_pd(a + j), _mm_loadu_pd(c + j)));
    _mm_storeu_pd(lanes, acc);
    even = lanes[0];
    odd = lanes[1];
#else
    even = odd = 0.0;
    for (; j + 1 < n; j += 2) {
        even += a[j] * c[j];
        odd += a[j + 1] * c[j + 1];
    }
#endif
    if (j < n) even += a[j] * c[j];
    return even + odd;
}

void sk_sea_fill(const sk_model *m, sk_sea *sea, double t, double travel, double *v)
{
    double force[6] = {0, 0, 0, 0, 0, 0}, elev0 = 0.0;
    double elev_pts[64];
    double speed = m->role[SK_ROLE_SHIP_SPEED] >= 0 ? v[m->role[SK_ROLE_SHIP_SPEED]] : 0.0;
    int j, q, npts = m->npoints < 64 ? m->npoints : 64;

    for (q = 0; q < npts; q++) elev_pts[q] = 0.0;
    /* the regular wave */
    if (m->role[SK_ROLE_WAVE_AMPLITUDE] >= 0 && m->role[SK_ROLE_WAVE_OMEGA] >= 0) {
        double a = v[m->role[SK_ROLE_WAVE_AMPLITUDE]], w = v[m->role[SK_ROLE_WAVE_OMEGA]];
        double mu = m->role[SK_ROLE_WAVE_HEADING] >= 0 ? v[m->role[SK_ROLE_WAVE_HEADING]] : 180.0;
        if (a != 0.0 && w > 0.0) {
            if (!sea->reg_valid || sea->reg_key[0] != w || sea->reg_key[1] != mu
                || sea->reg_key[2] != speed || sea->reg_key[3] != a) {
                sea->reg_key[0] = w; sea->reg_key[1] = mu; sea->reg_key[2] = speed;
                sea->reg_key[3] = a;
                sea->reg_k = sk_wave_number(w, m->g, m->depth);
                sk_excitation_lookup(m, w, mu, speed, sea->reg_xre, sea->reg_xim);
                component_terms(m, npts, a, mu, sea->reg_k, sea->reg_xre, sea->reg_xim,
                                sea->reg_pc, sea->reg_ps, &sea->reg_kc);
                sea->reg_valid = 1;
            }
            add_component(npts, a, w * t - sea->reg_kc * travel, sea->reg_xre, sea->reg_xim,
                          sea->reg_pc, sea->reg_ps, force, &elev0, elev_pts);
        }
    }
    /* the irregular sea */
    if (sea->n > 0) {
        int n = sea->n;
        const double *cv, *sv;
        if (!sea->cache_valid || sea->cache_speed != speed) {
            for (j = 0; j < n; j++) {   /* by rows: see sk_excitation.h */
                double xr[6], xi[6], apc[64], aps[64];
                int d;
                sk_excitation_lookup(m, sea->omega[j], sea->heading_deg[j], speed, xr, xi);
                component_terms(m, npts, sea->amp[j], sea->heading_deg[j], sea->k[j], xr, xi,
                                apc, aps, sea->kc + j);
                for (d = 0; d < 6; d++) {
                    sea->xre[d * n + j] = xr[d];
                    sea->xim[d * n + j] = -xi[d];
                }
                for (q = 0; q < npts; q++) {
                    sea->pc[q * n + j] = apc[q];
                    sea->ps[q * n + j] = aps[q];
                }
            }
            sea->cache_speed = speed;
            sea->cache_valid = 1;
        }
        phasors(sea, t, travel, &cv, &sv);
        {   /* the rows: 6 dofs, then the points; three at a time (the last group padded by
             * repeating its last row) */
            int nrows = 6 + npts, r, k;
            for (r = 0; r < nrows; r += 3) {
                const double *a[3], *b[3];
                double out[3];
                for (k = 0; k < 3; k++) {
                    int rr = r + k < nrows ? r + k : nrows - 1;
                    a[k] = rr < 6 ? sea->xre + rr * n : sea->pc + (rr - 6) * n;
                    b[k] = rr < 6 ? sea->xim + rr * n : sea->ps + (rr - 6) * n;
                }
                row_sums3(n, a, b, cv, sv, out);
                for (k = 0; k < 3 && r + k < nrows; k++) {
                    if (r + k < 6) force[r + k] += out[k];
                    else elev_pts[r + k - 6] += out[k];
                }
            }
        }
        elev0 += row_sum_cos(n, sea->amp, cv);
    }
    for (j = 0; j < 6; j++)
        if (m->excitation_offset[j] >= 0) v[m->excitation_offset[j]] = force[j];
    for (q = 0; q < npts; q++) v[m->point_offset[q]] = elev_pts[q];
    if (m->role[SK_ROLE_WAVE_ELEVATION] >= 0) v[m->role[SK_ROLE_WAVE_ELEVATION]] = elev0;
}
