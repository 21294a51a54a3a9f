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
        for (j = 0; j < n; j++) {
            double c2, s2;
            sincos_fast(sea->omega[j] * t2 - sea->kc[j] * x2 - sea->phase[j], &s2, &c2);
            sea->cq[j] = c2;
            sea->sq[j] = s2;
            sea->cw[j] = c2 * sea->rc[j] + s2 * sea->rs[j];   /* cos(psi2 - d) */
            sea->sw[j] = s2 * sea->rc[j] - c2 * sea->rs[j];   /* sin(psi2 - d) */
        }
        sea->ph_t = t2;
        sea->ph_x = x2;
        sea->ph_valid = 1;
        sea->an_valid = 0;
        *cv = sea->cw; *sv = sea->sw;
        return;
    }
    for (j = 0; j < n; j++)
        sincos_fast(sea->omega[j] * t - sea->kc[j] * travel - sea->phase[j], &sea->sw[j],
                    &sea->cw[j]);
    *cv = sea->cw; *sv = sea->sw;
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
        int np = m->npoints;
        if (!sea->cache_valid || sea->cache_speed != speed) {
            for (j = 0; j < sea->n; j++) {
                sk_excitation_lookup(m, sea->omega[j], sea->heading_deg[j], speed,
                                     sea->xre + 6 * j, sea->xim + 6 * j);
                component_terms(m, np, sea->amp[j], sea->heading_deg[j], sea->k[j],
                                sea->xre + 6 * j, sea->xim + 6 * j, sea->pc + np * j,
                                sea->ps + np * j, sea->kc + j);
            }
            sea->cache_speed = speed;
            sea->cache_valid = 1;
        }
        {   /* add_component inlined, the sums in registers (the hot loop of the FMU) */
            double f0 = 0.0, f1 = 0.0, f2 = 0.0, f3 = 0.0, f4 = 0.0, f5 = 0.0, e0 = 0.0;
            const double *cv, *sv;
            phasors(sea, t, travel, &cv, &sv);
            for (j = 0; j < sea->n; j++) {
                const double *xr = sea->xre + 6 * j, *xi = sea->xim + 6 * j;
                const double *apc = sea->pc + np * j, *aps = sea->ps + np * j;
                double cp = cv[j], sp = sv[j];
                f0 += xr[0] * cp - xi[0] * sp;
                f1 += xr[1] * cp - xi[1] * sp;
                f2 += xr[2] * cp - xi[2] * sp;
                f3 += xr[3] * cp - xi[3] * sp;
                f4 += xr[4] * cp - xi[4] * sp;
                f5 += xr[5] * cp - xi[5] * sp;
                e0 += sea->amp[j] * cp;
                for (q = 0; q < npts; q++) elev_pts[q] += apc[q] * cp + aps[q] * sp;
            }
            force[0] += f0; force[1] += f1; force[2] += f2;
            force[3] += f3; force[4] += f4; force[5] += f5;
            elev0 += e0;
        }
    }
    for (j = 0; j < 6; j++)
        if (m->excitation_offset[j] >= 0) v[m->excitation_offset[j]] = force[j];
    for (q = 0; q < npts; q++) v[m->point_offset[q]] = elev_pts[q];
    if (m->role[SK_ROLE_WAVE_ELEVATION] >= 0) v[m->role[SK_ROLE_WAVE_ELEVATION]] = elev0;
}
