/* sk_station_waves.h -- the irregular sea at the nonlinear model's stations (C99, no globals).
 *
 * The C twin of seakeep_model/motion/nonlinear/station_waves.py, whose module docstring
 * specifies the quantities, their order and the basis wave numbers: per stage time the
 * runtime fills the model's internal inputs wave.station.* ONCE (not inside the model per
 * Newton iteration) from all the sea's components: the basis wave numbers kappa_m (Chebyshev
 * nodes of the components' k range), sum a^2, sum a^2 |w_e|, then per station i the slope,
 * the rates of the elevation and of the slope, and per basis m the elevation, the vertical and
 * horizontal surface velocities and their rates, each component split over the bases by its
 * Lagrange weights w_m(k_j).  Station quantities are multiplied by `scale` (the start-up
 * ramp).  Cost per call: one sin/cos per component (two per SSE2 register), then per station
 * and component the phasor (a precomputed factor times the component's) and 3 + 5 M
 * multiply-adds, by the kernel setup chose (sk_station_waves_kernel, sk_station_waves.c).
 * At 40 stations, 50 components, M = 5 (bench/bench_nonlinear.py FILL_HARNESS, 3.4 GHz,
 * -O2): "avx2-fma" 3.2 us, 46k instructions (four stations per register, fused; its 14 000
 * FMAs take 2.05 us, at the bound of two a cycle; the phasors 0.3 us, the output scatter
 * 0.35, the sin/cos and the rest 0.4); the "sse2" fallback 7.4 us, 128k instructions (two
 * stations per register, the values of the scalar loop bit for bit; ~20 % above the bound
 * of SSE2 without FMA, 3 multiplications or additions a cycle).  11 stations: 1.13 us and
 * 2.45 us.  In the 40-strip FMU (one fill a step, ROS2) 42k instructions a step, 124k with
 * the fallback.
 */
#ifndef SK_STATION_WAVES_H
#define SK_STATION_WAVES_H

#include "sk_model.h"

#define SK_SW_MAX_BASIS 16

typedef struct sk_station_waves sk_station_waves;

/* Make *sw hold the station data of these components (n >= 0), stations x (ns) and nb
 * basis wave numbers (1..SK_SW_MAX_BASIS): kept as it is when all of it is unchanged (a
 * copy of the components is compared), rebuilt otherwise.  0 on success, -1 out of memory or
 * bad sizes (*sw is then freed and NULL). */
int sk_station_waves_setup(sk_station_waves **sw, int n, const double *amp,
                           const double *omega, const double *heading_deg,
                           const double *phase, const double *k, int ns, const double *x,
                           int nb);

/* The input block (nb + 2 + ns (3 + 5 nb) values, order of station_waves.py) at time t (s),
 * travelled distance `travel` (m), ship speed (m/s), ramp factor `scale`, into out. */
void sk_station_waves_eval(sk_station_waves *sw, double t, double travel, double speed,
                           double scale, double *out);

/* The kernel setup chose for *sw: "avx2-fma" (x86 CPU with AVX2 and FMA, four stations per
 * register, fused multiply-adds), "sse2" (the fallback, two stations per register; forced by
 * the environment variable SK_STATION_WAVES_NO_AVX2 set to anything but "" or "0" when the
 * instance is set up), "scalar" (no SSE2: the sse2 values bit for bit); "none" for NULL. */
const char *sk_station_waves_kernel(const sk_station_waves *sw);

/* Free *sw and set it to NULL (NULL is fine). */
void sk_station_waves_free(sk_station_waves **sw);

/* The instance's hook (sk_model.stations_fill): setup from the sea's components, then eval
 * into v at m->station_offset; on failure the block is set to NaN (the model evaluation then
 * fails with a message).  *state is the instance's sk_station_waves pointer; model the
 * sk_model. */
void sk_station_waves_fill(void **state, const void *model, int n, const double *amp,
                           const double *omega, const double *heading_deg,
                           const double *phase, const double *k, double t, double travel,
                           double speed, double scale, double *v);
void sk_station_waves_release(void **state);

#endif
