/* sk_excitation.h -- the wave runtime: turns wave components into the internal inputs
 * excitation.force.x/y/z, excitation.moment.k/m/n (N, N.m) and wave.elevation.<point> (m),
 * and the output wave.elevation (at the origin), by interpolating the excitation table.
 * Mirrors seakeep_model/motion/excitation.py (see sk_excitation.c for the formulas).
 */
#ifndef SK_EXCITATION_H
#define SK_EXCITATION_H

#include "sk_model.h"

/* The irregular-sea components (owned by the instance) and the interpolation caches. */
typedef struct {
    int n;                  /* number of components (0 = no irregular sea) */
    double *amp;            /* (n,) amplitude, m */
    double *omega;          /* (n,) wave frequency, rad/s */
    double *heading_deg;    /* (n,) mu, deg */
    double *phase;          /* (n,) eps, rad */
    double *k;              /* (n,) wave number, rad/m */
    double *xre, *xim;      /* (n, 6) excitation per unit amplitude at cache_speed */
    double cache_speed;
    int cache_valid;
    double reg_key[3];      /* regular wave (omega, heading, speed) of the cache below */
    double reg_k, reg_xre[6], reg_xim[6];
    int reg_valid;
} sk_sea;

/* Wave number for omega (rad/s): deep water k = omega^2/g, else omega^2 = g k tanh(k h). */
double sk_wave_number(double omega, double g, double depth);

/* Excitation per unit wave amplitude at (omega, heading, speed), interpolated as in
 * seakeep_model/motion/excitation.py (see sk_excitation.c). */
void sk_excitation_lookup(const sk_model *m, double omega, double heading_deg, double speed,
                          double re[6], double im[6]);

/* Fill the internal inputs and wave.elevation in v at time t (s), with the ship having
 * travelled `travel` m along x since t = 0 (integral of ship.speed). */
void sk_sea_fill(const sk_model *m, sk_sea *sea, double t, double travel, double *v);

#endif
