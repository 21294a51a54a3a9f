/* sk_events.h -- event counters and peaks of the model's 0/1 flag outputs event.<name>
 * (the nonlinear model: event.bow_emergence, event.slamming, event.green_water).
 *
 * The runtime samples the flags, and the quantities whose peaks it keeps, with the small
 * generated function events(x, u, p) (only those rows of the model's outputs: a few hundred
 * operations, not the full output function), at every accepted internal substep in
 * Co-Simulation (the last one of a communication step from the outputs there, with
 * events_y, when the model has out_ode) and at every completed integrator step and event
 * update in Model Exchange, plus once at the end of initialisation.  At each sample:
 *   event.<name>.count += 1   if the flag is 1 and was 0 at the previous sample;
 *   peak = max(peak, q)       for each peak quantity q (gated ones only while their flag is
 *                             1; they come from events_gated, evaluated only then).
 * Counters, peaks and the flags at the last sample are slots of the instance's value array
 * (one block, sk_model.ev_block), so FMU state get/set/serialize carries them and fmiReset
 * restores their start values (0).  The rules mirror
 * seakeep_model.motion.nonlinear.events.sampled_events. */
#ifndef SK_EVENTS_H
#define SK_EVENTS_H

#include "sk_instance.h"

#define SK_EVENTS_MAX 64     /* slots of the event block (build_fmu/variables.py EVENTS_MAX) */

/* Sample at the instance's current x, u, p (the internal inputs must be filled at the sample
 * time). first: the initialisation sample, which sets the flags' previous values without
 * counting edges. Returns 0, nonzero if a generated function failed (nothing changed then).
 * A model without flags: nothing, 0. */
int sk_events_sample(sk_instance *s, int first);

/* The same sample from the outputs y at the current time, x, u, p (sk_model.events_y: the
 * out_ode models' Co-Simulation, at a communication point, where y was just computed; the
 * same numbers as sk_events_sample there, without evaluating events). Not the first sample.
 * Returns 0, nonzero if events_y is missing or failed. */
int sk_events_sample_y(sk_instance *s, const double *y);

/* Model Exchange: sample at the current time, x, u, p (fmiCompletedIntegratorStep, the event
 * update); fills the internal inputs first (defined in sk_instance.c). SK_OK or SK_ERROR. */
int sk_events_update(sk_instance *s);

/* Copy the event block out of / back into the value array (buf: SK_EVENTS_MAX doubles), to
 * undo the samples of a discarded step. */
void sk_events_save(const sk_instance *s, double *buf);
void sk_events_restore(sk_instance *s, const double *buf);

#endif
