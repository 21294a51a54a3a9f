/* sk_waves.c -- see sk_waves.h; the algorithm is specified in
 * seakeep_model/waves/synthesis.py (module docstring) and must stay identical to it. */
#include "sk_waves.h"

#include <math.h>

#define SK_WAVES_PI 3.14159265358979323846
#define SK_WAVES_KH_DEEP 19.1          /* tanh(19.1) == 1 in binary64 */
#define SK_WAVES_NEWTON_MAX 60
#define SK_WAVES_QUAD_N 512            /* Simpson intervals per side of the JONSWAP peak */
#define SK_WAVES_SIGMA_SPAN 10.0
#define SK_WAVES_W_MIN 0.5             /* w_min = 0.5 wp */
#define SK_WAVES_W_MAX 4.0             /* w_max = 4.0 wp */

const char *sk_waves_error_message(int code)
{
    switch (code) {
    case SK_WAVES_OK: return "ok";
    case SK_WAVES_E_SPECTRUM: return "unknown spectrum code (1 JONSWAP, 2 PM, 3 ITTC, 4 ISSC)";
    case SK_WAVES_E_HS: return "Hs must be finite and > 0 m";
    case SK_WAVES_E_TP: return "Tp must be finite and > 0 s";
    case SK_WAVES_E_GAMMA: return "JONSWAP gamma must be in [1, 20]";
    case SK_WAVES_E_DIRECTION: return "sea direction must be finite degrees";
    case SK_WAVES_E_SPREADING: return "spreading exponent must be in [0, 1000]";
    case SK_WAVES_E_COUNT: return "number of components must be >= 1";
    case SK_WAVES_E_DURATION: return "duration must be > 0 s";
    case SK_WAVES_E_DEPTH: return "water depth must be > 0 m";
    case SK_WAVES_E_G: return "g must be finite and > 0 m/s2";
    case SK_WAVES_E_NULL: return "NULL output array";
    default: return "unknown error";
    }
}

uint64_t sk_waves_splitmix64_next(uint64_t *state)
{
    uint64_t z;
    *state += UINT64_C(0x9E3779B97F4A7C15);
    z = *state;
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

double sk_waves_splitmix64_double(uint64_t *state)
{
    return (double)(sk_waves_splitmix64_next(state) >> 11) * (1.0 / 9007199254740992.0);
}

/* x tanh x = y for x >= 0 (seakeep_model.waves.dispersion.solve_kh) */
static double solve_kh(double y)
{
    double x;
    int i;
    if (!(y > 0.0)) return 0.0;
    if (y >= SK_WAVES_KH_DEEP) return y;
    x = y / sqrt(tanh(y));
    for (i = 0; i < SK_WAVES_NEWTON_MAX; i++) {
        double t = tanh(x);
        double dx = (x * t - y) / (t + x * (1.0 - t * t));
        double old = x;
        x = old - dx;
        if (fabs(dx) <= 1e-15 * fabs(old)) break;
    }
    return x;
}

double sk_waves_wave_number(double omega, double depth, double g)
{
    double k_deep = omega * omega / g;
    if (isinf(depth)) return k_deep;
    return solve_kh(k_deep * depth) / depth;
}

static double bretschneider(double hs, double tp, double w)
{
    double wp = 2.0 * SK_WAVES_PI / tp;
    if (!(w > 0.0)) return 0.0;
    return 5.0 / 16.0 * hs * hs * pow(wp, 4.0) / pow(w, 5.0) * exp(-1.25 * pow(wp / w, 4.0));
}

static double jonswap_extra(double gamma, double sigma, double x)
{
    double r = exp(-((x - 1.0) * (x - 1.0)) / (2.0 * sigma * sigma));
    return pow(x, -5.0) * exp(-1.25 * pow(x, -4.0)) * (pow(gamma, r) - 1.0);
}

static double simpson_extra(double gamma, double sigma, double a, double b)
{
    double sum = 0.0;
    int i;
    for (i = 0; i <= SK_WAVES_QUAD_N; i++) {
        double x = a + (b - a) * (double)i / (double)SK_WAVES_QUAD_N;
        double wt = (i == 0 || i == SK_WAVES_QUAD_N) ? 1.0 : ((i % 2) ? 4.0 : 2.0);
        sum += wt * jonswap_extra(gamma, sigma, x);
    }
    return sum * ((b - a) / (double)SK_WAVES_QUAD_N) / 3.0;
}

double sk_waves_jonswap_normalisation(double gamma, double sigma_a, double sigma_b)
{
    double lo, hi, extra;
    if (gamma == 1.0) return 1.0;
    lo = 1.0 - SK_WAVES_SIGMA_SPAN * sigma_a;
    if (lo < 0.2) lo = 0.2;
    hi = 1.0 + SK_WAVES_SIGMA_SPAN * sigma_b;
    extra = simpson_extra(gamma, sigma_a, lo, 1.0) + simpson_extra(gamma, sigma_b, 1.0, hi);
    return 1.0 / (1.0 + 5.0 * extra);
}

double sk_waves_spectrum(int code, double hs, double tp, double gamma, double norm, double omega)
{
    double wp, sigma, r;
    switch (code) {
    case SK_WAVES_SPECTRUM_PM:
    case SK_WAVES_SPECTRUM_ITTC:
    case SK_WAVES_SPECTRUM_ISSC:
        return bretschneider(hs, tp, omega);
    case SK_WAVES_SPECTRUM_JONSWAP:
        wp = 2.0 * SK_WAVES_PI / tp;
        sigma = omega <= wp ? 0.07 : 0.09;
        r = exp(-((omega - wp) * (omega - wp)) / (2.0 * sigma * sigma * wp * wp));
        return norm * bretschneider(hs, tp, omega) * pow(gamma, r);
    default:
        return 0.0;
    }
}

int sk_waves_synthesize(int spectrum, double hs, double tp, double gamma, double direction_deg,
                        double spreading, int n, uint64_t seed, double duration, double depth,
                        double g, double *amplitude, double *omega, double *heading_deg,
                        double *phase, double *k)
{
    double wp, w_min, w_max, dw, norm = 1.0, two_s;
    uint64_t state = seed;
    int i;

    if (spectrum < SK_WAVES_SPECTRUM_JONSWAP || spectrum > SK_WAVES_SPECTRUM_ISSC)
        return SK_WAVES_E_SPECTRUM;
    if (!(hs > 0.0 && isfinite(hs))) return SK_WAVES_E_HS;
    if (!(tp > 0.0 && isfinite(tp))) return SK_WAVES_E_TP;
    if (spectrum == SK_WAVES_SPECTRUM_JONSWAP && !(gamma >= 1.0 && gamma <= 20.0))
        return SK_WAVES_E_GAMMA;
    if (!isfinite(direction_deg)) return SK_WAVES_E_DIRECTION;
    if (!(spreading >= 0.0 && spreading <= 1000.0)) return SK_WAVES_E_SPREADING;
    if (n < 1) return SK_WAVES_E_COUNT;
    if (!(duration > 0.0)) return SK_WAVES_E_DURATION;
    if (!(depth > 0.0)) return SK_WAVES_E_DEPTH;
    if (!(g > 0.0 && isfinite(g))) return SK_WAVES_E_G;
    if (!amplitude || !omega || !heading_deg || !phase || !k) return SK_WAVES_E_NULL;

    if (spectrum == SK_WAVES_SPECTRUM_JONSWAP)
        norm = sk_waves_jonswap_normalisation(gamma, 0.07, 0.09);
    wp = 2.0 * SK_WAVES_PI / tp;
    w_min = SK_WAVES_W_MIN * wp;
    w_max = SK_WAVES_W_MAX * wp;
    dw = (w_max - w_min) / (double)n;
    two_s = 2.0 * spreading;
    for (i = 0; i < n; i++) {
        double d = 0.0, h, s;
        omega[i] = w_min + ((double)i + sk_waves_splitmix64_double(&state)) * dw;
        phase[i] = 2.0 * SK_WAVES_PI * sk_waves_splitmix64_double(&state);
        if (spreading > 0.0) {
            for (;;) {  /* rejection from cos-2s; acceptance ~1/sqrt(pi s), 0.018 at s = 1000 */
                d = 180.0 * (2.0 * sk_waves_splitmix64_double(&state) - 1.0);
                if (sk_waves_splitmix64_double(&state) < pow(cos(d * (SK_WAVES_PI / 360.0)), two_s))
                    break;
            }
        }
        h = fmod(direction_deg + d, 360.0);
        heading_deg[i] = h < 0.0 ? h + 360.0 : h;
        s = sk_waves_spectrum(spectrum, hs, tp, gamma, norm, omega[i]);
        amplitude[i] = sqrt(2.0 * s * dw);
        k[i] = sk_waves_wave_number(omega[i], depth, g);
    }
    return SK_WAVES_OK;
}

double sk_waves_elevation(int n, const double *amplitude, const double *omega,
                          const double *heading_deg, const double *phase, const double *k,
                          double t, double x, double y, double speed)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double mu = heading_deg[i] * (SK_WAVES_PI / 180.0);
        double cm = cos(mu), sm = sin(mu);
        double spatial = k[i] * (x * cm + y * sm);
        double we = omega[i] - k[i] * (speed * cm);
        sum += amplitude[i] * cos(spatial - we * t + phase[i]);
    }
    return sum;
}

void sk_waves_elevation_derivatives(int n, const double *amplitude, const double *omega,
                                    const double *heading_deg, const double *phase,
                                    const double *k, double t, double x, double y,
                                    double speed, double out[3])
{
    double z = 0.0, zt = 0.0, ztt = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double mu = heading_deg[i] * (SK_WAVES_PI / 180.0);
        double cm = cos(mu), sm = sin(mu);
        double spatial = k[i] * (x * cm + y * sm);
        double we = omega[i] - k[i] * (speed * cm);
        double psi = spatial - we * t + phase[i];
        double c = cos(psi);
        z += amplitude[i] * c;
        zt += amplitude[i] * we * sin(psi);
        ztt -= amplitude[i] * we * we * c;
    }
    out[0] = z;
    out[1] = zt;
    out[2] = ztt;
}

double sk_waves_elevation_earth(int n, const double *amplitude, const double *omega,
                                const double *heading_deg, const double *phase,
                                const double *k, double t, double x_e, double y_e)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double mu = heading_deg[i] * (SK_WAVES_PI / 180.0);
        double spatial = k[i] * (x_e * cos(mu) + y_e * sin(mu));
        sum += amplitude[i] * cos(spatial - omega[i] * t + phase[i]);
    }
    return sum;
}
