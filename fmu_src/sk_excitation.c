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
 * Interpolation exactly as seakeep_model/motion/excitation.py: linear in omega (first value
 * held below the grid, zero above it); heading: a full-circle table (last - first >= 360)
 * wraps mu into [first, first + 360), otherwise mu is wrapped to (-180, 180] with the
 * port/starboard mirror X(-mu) = diag(1,-1,1,-1,1,-1) X(mu) for a table starting at >= 0;
 * linear in heading and speed with the end values held.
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

void sk_excitation_lookup(const sk_model *m, double omega, double heading_deg, double speed,
                          double re[6], double im[6])
{
    int iw, ih, is, j, a, b, c;
    double tw, th, ts, mu, r, h0, sign_lat = 1.0;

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
    for (c = 0; c < 2; c++) {
        double wc = c ? ts : 1.0 - ts;
        int s = m->ns == 1 ? 0 : is + c;
        if (wc == 0.0) continue;
        for (b = 0; b < 2; b++) {
            double wb = b ? th : 1.0 - th;
            int h = m->nh == 1 ? 0 : ih + b;
            for (a = 0; a < 2; a++) {
                double wa = a ? tw : 1.0 - tw;
                int w = m->nw == 1 ? 0 : iw + a;
                long base = (((long)s * m->nh + h) * m->nw + w) * 6;
                double wt = wc * wb * wa;
                for (j = 0; j < 6; j++) {
                    re[j] += wt * m->exc_re[base + j];
                    im[j] += wt * m->exc_im[base + j];
                }
            }
        }
    }
    for (j = 1; j < 6; j += 2) { re[j] *= sign_lat; im[j] *= sign_lat; }
}

/* add one component's excitation and elevations into the accumulators */
static void add_component(const sk_model *m, double a, double w, double mu_deg, double eps,
                          double k, const double *xre, const double *xim, double t,
                          double travel, double force[6], double *elev0, double *elev_pts)
{
    double mu = mu_deg * (3.14159265358979323846 / 180.0);
    double cmu = cos(mu), smu = sin(mu);
    double psi = w * t - k * travel * cmu - eps;
    double cp = cos(psi), sp = sin(psi);
    int j, q;
    for (j = 0; j < 6; j++) force[j] += a * (xre[j] * cp - xim[j] * sp);
    *elev0 += a * cp;
    for (q = 0; q < m->npoints; q++) {
        double x = m->point_xy[2 * q], y = m->point_xy[2 * q + 1];
        elev_pts[q] += a * cos(k * ((x + travel) * cmu + y * smu) - w * t + eps);
    }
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
                || sea->reg_key[2] != speed) {
                sea->reg_key[0] = w; sea->reg_key[1] = mu; sea->reg_key[2] = speed;
                sea->reg_k = sk_wave_number(w, m->g, m->depth);
                sk_excitation_lookup(m, w, mu, speed, sea->reg_xre, sea->reg_xim);
                sea->reg_valid = 1;
            }
            add_component(m, a, w, mu, 0.0, sea->reg_k, sea->reg_xre, sea->reg_xim, t, travel,
                          force, &elev0, elev_pts);
        }
    }
    /* the irregular sea */
    if (sea->n > 0) {
        if (!sea->cache_valid || sea->cache_speed != speed) {
            for (j = 0; j < sea->n; j++)
                sk_excitation_lookup(m, sea->omega[j], sea->heading_deg[j], speed,
                                     sea->xre + 6 * j, sea->xim + 6 * j);
            sea->cache_speed = speed;
            sea->cache_valid = 1;
        }
        for (j = 0; j < sea->n; j++)
            add_component(m, sea->amp[j], sea->omega[j], sea->heading_deg[j], sea->phase[j],
                          sea->k[j], sea->xre + 6 * j, sea->xim + 6 * j, t, travel, force,
                          &elev0, elev_pts);
    }
    for (j = 0; j < 6; j++)
        if (m->excitation_offset[j] >= 0) v[m->excitation_offset[j]] = force[j];
    for (q = 0; q < npts; q++) v[m->point_offset[q]] = elev_pts[q];
    if (m->role[SK_ROLE_WAVE_ELEVATION] >= 0) v[m->role[SK_ROLE_WAVE_ELEVATION]] = elev0;
}
