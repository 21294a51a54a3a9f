/* sk_waves.h -- irregular-sea synthesis of the seakeep FMU (C99, no globals, no allocation).
 *
 * This is the C twin of seakeep_model/waves/synthesis.py, whose module docstring specifies the
 * algorithm exactly; same parameters and seed give the same components (to rounding) here and
 * in Python (tests/test_waves_c.py checks 1e-12 relative). Summary:
 *   wp = 2 pi / Tp; bins of width dw = 3.5 wp / n on [0.5 wp, 4 wp];
 *   SplitMix64(seed), per component i: u -> w_i = 0.5 wp + (i + u) dw; u -> eps_i = 2 pi u;
 *   if s > 0: repeat u1, u2 -> d = 180 (2 u1 - 1) deg until u2 < cos(d pi/360)^(2 s);
 *   heading_i = fmod(mu0 + d, 360) (+360 if < 0); a_i = sqrt(2 S(w_i) dw); k_i from
 *   w^2 = g k tanh(k h) (Newton on x tanh x = y, x0 = y / sqrt(tanh y); deep if y >= 19.1).
 * Spectrum codes (FMU parameter sea.spectrum): 1 JONSWAP, 2 Pierson-Moskowitz (Hs-Tp form),
 * 3 ITTC/Bretschneider, 4 ISSC; with Hs and Tp given, 2, 3 and 4 are the same function.
 * Units SI: m, s, rad/s, rad/m; headings in degrees (mu = 180 head seas); depth may be
 * INFINITY (HUGE_VAL) for deep water.
 */
#ifndef SK_WAVES_H
#define SK_WAVES_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    SK_WAVES_SPECTRUM_NONE = 0,
    SK_WAVES_SPECTRUM_JONSWAP = 1,
    SK_WAVES_SPECTRUM_PM = 2,
    SK_WAVES_SPECTRUM_ITTC = 3,
    SK_WAVES_SPECTRUM_ISSC = 4
};

enum {
    SK_WAVES_OK = 0,
    SK_WAVES_E_SPECTRUM = 1,   /* unknown spectrum code */
    SK_WAVES_E_HS = 2,         /* Hs not finite and > 0 */
    SK_WAVES_E_TP = 3,         /* Tp not finite and > 0 */
    SK_WAVES_E_GAMMA = 4,      /* JONSWAP gamma not in [1, 20] */
    SK_WAVES_E_DIRECTION = 5,  /* direction not finite */
    SK_WAVES_E_SPREADING = 6,  /* spreading exponent not in [0, 1000] */
    SK_WAVES_E_COUNT = 7,      /* n < 1 */
    SK_WAVES_E_DURATION = 8,   /* duration not > 0 */
    SK_WAVES_E_DEPTH = 9,      /* depth not > 0 */
    SK_WAVES_E_G = 10,         /* g not finite and > 0 */
    SK_WAVES_E_NULL = 11       /* a NULL output array */
};

/* Message for an error code above (a string literal; never NULL). */
const char *sk_waves_error_message(int code);

/* SplitMix64: advance *state and return the next 64-bit output / a double in [0, 1)
 * ((x >> 11) * 2^-53). */
uint64_t sk_waves_splitmix64_next(uint64_t *state);
double sk_waves_splitmix64_double(uint64_t *state);

/* Wave number k (rad/m) of omega (rad/s) in depth (m, INFINITY = deep); omega >= 0. */
double sk_waves_wave_number(double omega, double depth, double g);

/* JONSWAP normalisation C(gamma) (fixed 2 x 512-interval Simpson rule); 1 for gamma = 1. */
double sk_waves_jonswap_normalisation(double gamma, double sigma_a, double sigma_b);

/* Spectral density S(omega) (m^2 s/rad) of spectrum `code`; `norm` is the JONSWAP
 * normalisation from sk_waves_jonswap_normalisation(gamma, 0.07, 0.09) (ignored otherwise).
 * Arguments are not validated here (validated by sk_waves_synthesize); 0 for omega <= 0. */
double sk_waves_spectrum(int code, double hs, double tp, double gamma, double norm,
                         double omega);

/* Synthesize n components into the caller's arrays (each of length n). Returns SK_WAVES_OK
 * or an error code (the arrays are then unspecified). `duration` (s) is checked (> 0) but
 * does not change the components. seed: any 64-bit value (an FMU Integer s is passed as
 * (uint64_t)(int64_t)s). */
int sk_waves_synthesize(int spectrum, double hs, double tp, double gamma, double direction_deg,
                        double spreading, int n, uint64_t seed, double duration, double depth,
                        double g, double *amplitude, double *omega, double *heading_deg,
                        double *phase, double *k);

/* Elevation (m, up +) at (x, y) in ship axes at time t (s), ship at constant speed (m/s):
 * sum a cos(k (x cos mu + y sin mu) - (w - k U cos mu) t + eps). */
double sk_waves_elevation(int n, const double *amplitude, const double *omega,
                          const double *heading_deg, const double *phase, const double *k,
                          double t, double x, double y, double speed);

/* Elevation and its time derivatives at (x, y) in ship axes, ship at constant speed:
 * out[0] = zeta (m), out[1] = d zeta/dt (m/s), out[2] = d2 zeta/dt2 (m/s2), as seen from the
 * moving point: with psi = k (x cos mu + y sin mu) - w_e t + eps, w_e = w - k U cos mu,
 * zeta = sum a cos psi, zeta_t = sum a w_e sin psi, zeta_tt = -sum a w_e^2 cos psi. */
void sk_waves_elevation_derivatives(int n, const double *amplitude, const double *omega,
                                    const double *heading_deg, const double *phase,
                                    const double *k, double t, double x, double y,
                                    double speed, double out[3]);

/* Elevation (m) at the earth point (x_e along the course, y_e to starboard) at time t (s):
 * sum a cos(k (x_e cos mu + y_e sin mu) - w t + eps). */
double sk_waves_elevation_earth(int n, const double *amplitude, const double *omega,
                                const double *heading_deg, const double *phase,
                                const double *k, double t, double x_e, double y_e);

#ifdef __cplusplus
}
#endif

#endif /* SK_WAVES_H */
