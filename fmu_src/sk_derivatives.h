/* sk_derivatives.h -- partial derivatives of the FMU's derivatives and outputs (FMI 2
 * fmi2GetDirectionalDerivative, FMI 3 fmi3GetDirectionalDerivative and
 * fmi3GetAdjointDerivative) from the CasADi-generated Jacobians of the model.
 *
 * With v the instance's values, the unknowns z (der(x) and outputs) are functions of the
 * knowns k (states, inputs, tunable parameters) at the current time.  G = dz/dk is built as
 *     G[:, j] = J_x t_x + J_u t_u + J_p t_p,    t = dv/dk_j (the tangent of k_j in v),
 * with J_x, J_u, J_p the CasADi Jacobians of xdot (for der(x)) or y (for outputs) w.r.t. the
 * model's x, u, p.  t is the unit vector of k_j, plus, for the inputs the wave runtime reads
 * (wave.amplitude, wave.omega, wave.heading, ship.speed), the derivative of the runtime's
 * internal inputs (excitation.*, wave.elevation.<point>) w.r.t. k_j by central differences of
 * the wave runtime at the current time (the runtime is not differentiated symbolically; the
 * excitation table is interpolated linearly, so at a table node this is the mean of the two
 * one-sided slopes).  The output wave.elevation is a runtime output: its row is t itself.
 *
 * Directional: sensitivity = G seed (length nUnknowns).  Adjoint: sensitivity = G^T seed
 * (length nKnowns).  Knowns allowed: states (Model Exchange only), the FMU's inputs, tunable
 * parameters of the model; unknowns: der(<state>) (Model Exchange only) and outputs.  Anything
 * else is an Error naming the variable.  A model whose Jacobians are too large to generate
 * (build_fmu.codegen.provides_derivatives) has NULL functions here: every call is an Error.
 */
#ifndef SK_DERIVATIVES_H
#define SK_DERIVATIVES_H

#include <stddef.h>

#include "sk_instance.h"
#include "sk_model.h"

/* The model's Jacobians (generated model_data.c, dense, column-major):
 * d xdot / d (x, u, p) and d y / d (x, u, p). */
typedef struct {
    sk_function ode_x, ode_u, ode_p, out_x, out_u, out_p;
} sk_jacobians;

extern const sk_jacobians SK_JACOBIANS;   /* defined in the generated model_data.c */

/* adjoint = 0: sens[nunknown] = G seed[nknown];  adjoint = 1: sens[nknown] = G^T seed[nunknown].
 * fn: the FMI function name for messages.  Returns an SK_* status. */
int sk_partial_derivatives(sk_instance *s, const sk_jacobians *jac, const char *fn,
                           const unsigned int *unknowns, size_t nunknown,
                           const unsigned int *knowns, size_t nknown, const double *seed,
                           double *sens, int adjoint);

#endif
