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
    /* by rows (dof or point) of n, so that the sums over the components run along rows:
     * force_d = sum_j xre[d n + j] cos psi_j + xim[d n + j] sin psi_j */
    double *xre, *xim;      /* (6, n) amp Re X, -amp Im X at cache_speed (N, N.m) */
    double *kc;             /* (n,) k cos mu, rad/m (cache) */
    double *pc, *ps;        /* (npoints, n) amp cos, amp sin of k (x cos mu + y sin mu) */
    double cache_speed;
    int cache_valid;
    /* phasors cos, sin of psi_j at (ph_t, ph_x), kept for the fill at that time; scratch */
    double *cq, *sq, *cw, *sw;      /* (n) each */
    double ph_t, ph_x;
    int ph_valid;
    /* the next two fills announced by sk_sea_announce_step (t1, x1) then (t2, x2) */
    double an_t1, an_x1, an_t2, an_x2, an_dt, an_speed;
    int an_valid;
    double *rc, *rs;                /* (n) cos, sin of the phase advance over rot_dt */
    double rot_dt, rot_speed;
    int rot_valid;
    double reg_key[4];      /* regular wave (omega, heading, speed, amplitude) of the cache */
    double reg_k, reg_kc, reg_xre[6], reg_xim[6], reg_pc[64], reg_ps[64];   /* as above */
    int reg_valid;
} sk_sea;

/* Wave number for omega (rad/s): deep water k = omega^2/g, else omega^2 = g k tanh(k h). */
double sk_wave_number(double omega, double g, double depth);

/* Excitation per unit wave amplitude at (omega, heading, speed), interpolated as in
 * seakeep_model/motion/excitation.py (see sk_excitation.c). */
void sk_excitation_lookup(const sk_model *m, double omega, double heading_deg, double speed,
                          double re[6], double im[6]);

/* Fill the internal inputs and wave.elevation in v at time t (s), with the ship having
 * travelled `travel` m along x since t = 0 (integral of ship.speed).  The arrays kc, pc, ps
 * and cq, sq, cw, sw, rc, rs must hold n and n * m->npoints values (allocated with the
 * components). */
void sk_sea_fill(const sk_model *m, sk_sea *sea, double t, double travel, double *v);

/* Announce that the next fills will be at (t1, travel x1), then (t2, x2), t2 - t1 = dt
 * nominally, at constant speed (the two SDIRK stages of a step).  The fill at t1 then
 * evaluates the phasors of t2 (kept for the fill at t2) and gets those of t1 by the exact
 * rotation over dt (cached per dt and speed): one sin/cos per component per step instead of
 * two.  The values at t1 are those of the time t2 - dt (differing from t1 by rounding of t). */
void sk_sea_announce_step(sk_sea *sea, double t1, double x1, double t2, double x2, double dt,
                          double speed);

/* sin and cos of x, to 1 ulp (absolute error <= 2.3e-16): Cody-Waite reduction by pi/2 and
 * the fdlibm kernels for |x| < 8e5, libm beyond (deterministic, no global state). */
void sk_sincos(double x, double *s, double *c);
/* sk_sincos of x[0..n-1] into s, c (bit for bit; x may alias s or c): two at a time with
 * SSE2 where the compiler targets it. */
void sk_sincos_n(int n, const double *x, double *s, double *c);

#endif
