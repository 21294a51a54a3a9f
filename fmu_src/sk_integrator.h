/* sk_integrator.h -- the FMU's internal integrators (per model, sk_model.integrator): LAM3,
 * a linearly implicit Adams-Moulton 3 with ONE evaluation a step for models with an expensive
 * right-hand side that are not stiff (sk_lam3_step, below), ROS2, a linearly implicit
 * W-method with two (sk_ros2_step, below; it also starts LAM3), and this default: 2-stage
 * SDIRK, gamma = 1 - 1/sqrt(2)
 * (L-stable, stiffly accurate, order 2), simplified Newton iterations on the Jacobian of the
 * right-hand side.  The Newton matrix I - gamma h J is factorised (LU with threshold partial
 * pivoting, after a sparsity-preserving symmetric ordering) and its factors are kept in
 * compressed rows, so a solve costs their nonzeros, not n^2.  The factors are reused from
 * step to step while the step size is unchanged, nobody invalidated them (sk_sdirk_invalidate:
 * parameters, speed, state restore) and Newton converges fast; they are refreshed at the next
 * step when a stage needs more than `newton_fast` iterations.  No allocation after
 * sk_sdirk_init. */
#ifndef SK_INTEGRATOR_H
#define SK_INTEGRATOR_H

/* f = xdot(t, x); return 0 on success */
typedef int (*sk_rhs_fn)(void *ctx, double t, const double *x, double *f);
/* J = d xdot / d x at (t, x), row-major n x n; return 0 on success */
typedef int (*sk_jac_fn)(void *ctx, double t, const double *x, double *J);

typedef struct {
    int n;
    double *J, *M, *k1, *k2, *Y, *r, *z, *c;
    int *piv;
    int newton_max;       /* iterations per Jacobian (default 8) */
    int newton_fast;      /* a stage needing more iterations refreshes the matrix (default 4:
                           * a linear model needs 2, or 1 when declared affine; the nonlinear
                           * heave-pitch-roll model 3-4 even with a fresh matrix, whose
                           * Jacobian costs ~9 rhs) */
    double rtol;          /* Newton: corrections relative to the stage terms (default 1e-12) */
    /* the factors of the Newton matrix, in compressed rows (see sk_integrator.c) */
    int lu_valid;         /* factors valid for gh = lu_gh */
    int refresh;          /* refresh the matrix at the start of the next step */
    double lu_gh;
    int *ord, *gather;    /* (n) symmetric ordering; gather of b into the factor's rows */
    int *lp, *li, *up, *ui;   /* row pointers (n+1) and columns of L (strict) and U (strict) */
    double *lx, *ux, *dinv;   /* their values; 1 / diagonal of U */
    long n_steps, n_rhs, n_jac, n_lu;  /* statistics */
    /* affine model (sk_sdirk_set_affine): one Newton iteration with the exact matrix */
    int naffine;                /* -1: not affine; else affine when p[affine_zero[i]] == 0 */
    const int *affine_zero;
    const double *affine_p;
    int lu_exact;               /* the factors are the exact Newton matrix of this step */
    long n_exact;               /* statistics: stages solved by that one iteration */
    /* ROS2 (sk_ros2_step) shares this struct, its factors and statistics: J holds its W */
    int w_valid;                /* W = J valid (cleared by sk_sdirk_invalidate) */
    int w_max_age;              /* W is re-evaluated after this many steps (default 20;
                                 * the FMU sets sk_model.w_max_age) */
    int w_age;                  /* steps taken with the present W */
    double ros2_gamma;          /* default 1 - 1/sqrt(2): L-stable, SDIRK2's stability
                                 * function, a 34 times smaller error on an oscillation than
                                 * Verwer et al.'s 1 + 1/sqrt(2) (see sk_integrator.c) */
    double *f0;                 /* ROS2's first stage f(t, x) of its last step */
    /* LAM3 (sk_lam3_step) shares W, its age and the statistics; its own matrix
     * I - 5/12 h W is factorised densely (sk_lu_factor: its models have few states) */
    double *M2;
    int *piv2;
    int lu2_valid;              /* M2 holds the factors for lu2_gh = 5/12 h */
    double lu2_gh;
    int hist_n;                 /* steps (0..2) of the history below, that of the steps ending
                                 * at (hist_t, hist_x) with step hist_h (cleared by
                                 * sk_sdirk_invalidate and sk_sdirk_forget_history) */
    double hist_t, hist_h;
    double *hist_x;             /* x_n */
    double *hist_f1, *hist_f2;  /* f_{n-1}, f_{n-2} */
    double *hist_d1, *hist_d2;  /* D_{n-1} = x_n - x_{n-1}, D_{n-2} */
    long n_start;               /* statistics: LAM3 steps taken as ROS2 (no history) */
} sk_sdirk;

int sk_sdirk_init(sk_sdirk *s, int n);   /* 0 on success, -1 if out of memory */
void sk_sdirk_free(sk_sdirk *s);
/* Forget the factors (and ROS2's W, and LAM3's history): the next step evaluates the
 * Jacobian and factorises again (call when parameters, inputs the Jacobian depends on, or the
 * state history change). */
void sk_sdirk_invalidate(sk_sdirk *s);
/* Forget LAM3's history only (call when an input changes: its next steps start anew). */
void sk_sdirk_forget_history(sk_sdirk *s);

/* Declare the model affine in the state (the Jacobian independent of x, and of everything
 * else that changes without sk_sdirk_invalidate) whenever p[zero[i]] == 0 for i < nzero
 * (nzero = 0: always; -1: never, the default).  p and zero must outlive s; p is read when
 * the matrix is refreshed.  The matrix of an affine model, refreshed for this step size and
 * not invalidated since, is the exact Newton matrix: every stage then takes one Newton
 * iteration, which solves the linear stage equation (to rounding), instead of iterating
 * until the correction is below rtol (two iterations for a linear model). */
void sk_sdirk_set_affine(sk_sdirk *s, int nzero, const int *zero, const double *p);

/* One step t -> t + h of x (in place). Returns 0 on success, 1 if Newton did not converge
 * (x unchanged), 2 if the rhs/jacobian failed, 3 if the Newton matrix is singular. */
int sk_sdirk_step(sk_sdirk *s, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx, double t, double h,
                  double *x);

/* The stage times of a step t -> t + h as sk_sdirk_step computes them (ts[0] = t + gamma h,
 * ts[1] = t + h), and the nominal interval between them, (1 - gamma) h. */
void sk_sdirk_stage_times(double t, double h, double ts[2]);
double sk_sdirk_stage_interval(double h);

/* ROS2, the linearly implicit W-method of Verwer, Spee, Blom & Hundsdorfer (1999, SIAM J.
 * Sci. Comput. 20), gamma = ros2_gamma (default 1 - 1/sqrt(2); they take 1 + 1/sqrt(2)):
 *     (I - gamma h W) k1 = f(t, x)
 *     (I - gamma h W) k2 = f(t_end, x + h k1) - 2 k1
 *     x <- x + 1.5 h k1 + 0.5 h k2
 * t_end = t + h up to rounding (the caller's grid time: the next step's first stage is then
 * at the same time, bit for bit, and the model's time-dependent inputs cached there are
 * reused).  Two evaluations of f per step, no iteration.  Order 2 for any matrix W (time is
 * treated as a state whose row and column W leaves out), L-stable for W the exact Jacobian.
 * W = J(t_k, x_k) at the start of an earlier step k, evaluated at the first step, after
 * sk_sdirk_invalidate, and when w_max_age steps old; the factors of I - gamma h W (the same
 * sparse LU as SDIRK2's) are refreshed with it and when h changes by more than 1e-10
 * relative (not for the rounding of an importer's steps).  rhs0 evaluates the first stage
 * f(t, x), always called with the caller's x pointer (it may be rhs; the FMU's evaluates the
 * outputs with it, or takes both from its cache of the communication point), rhs the second.
 * Returns 0 on success (x advanced), 2 if the rhs or Jacobian failed, 3 if I - gamma h W is
 * singular, 4 if the model gave NaN or Inf (x unchanged but for 0). */
int sk_ros2_step(sk_sdirk *s, sk_rhs_fn rhs0, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx,
                 double t, double h, double t_end, double *x);

/* LAM3: the Adams-Moulton method of order 3 made linearly implicit with the W of ROS2, for
 * models whose right-hand side is expensive and not stiff: ONE evaluation of f per step, at
 * the accepted point (where the FMU evaluates its outputs anyway: out_ode gives both), no
 * iteration.  AM3, x_{n+1} = x_n + h (5/12 f_{n+1} + 8/12 f_n - 1/12 f_{n-1}), with f_{n+1}
 * replaced by its quadratic extrapolation along the trajectory, 3 f_n - 3 f_{n-1} + f_{n-2},
 * corrected by W (x_{n+1} - (3 x_n - 3 x_{n-1} + x_{n-2})).  In the increments D_k =
 * x_{k+1} - x_k:
 *     (I - 5/12 h W) d = h (23 f_n - 16 f_{n-1} + 5 f_{n-2}) / 12 - 2 D_{n-1} + D_{n-2}
 *     D_n = 2 D_{n-1} - D_{n-2} + d,   x_{n+1} = x_n + D_n.
 * The correction's argument, the third difference d, is O(h^3), so a W other than the
 * Jacobian J changes f_{n+1} by (J - W) O(h^3): order 3 for ANY W.  W = 0 gives the explicit
 * Adams-Bashforth 3; for a linear autonomous f and W = J it is AM3 exactly (stable for real
 * h lambda > -6; on the imaginary axis |xi| = 1 + (h w)^4 / 24: an undamped oscillation
 * grows by 1.3e-6 a step at h w = 0.075).  Not for stiff models: SDIRK2 and ROS2 are
 * L-stable, this is not.  A step starts as one ROS2 step (2 evaluations, its own gamma and
 * factors) until the history holds two steps: the first two, after sk_sdirk_invalidate or
 * sk_sdirk_forget_history (an input changed: f_{n-1} then belongs to other inputs), after a
 * step size different from the last by more than 1e-10 relative, or from a (t, x) that is
 * not where the last step ended (bit for bit: a restored state, a failed step's retry).  W
 * policy, rhs0, rhs, t_end and the return codes as sk_ros2_step. */
int sk_lam3_step(sk_sdirk *s, sk_rhs_fn rhs0, sk_rhs_fn rhs, sk_jac_fn jac, void *ctx,
                 double t, double h, double t_end, double *x);

/* LU with partial pivoting of the row-major n x n matrix A, in place; -1 if singular. */
int sk_lu_factor(int n, double *A, int *piv);
/* Solve LU x = b in place (b -> x) with the factors from sk_lu_factor. */
void sk_lu_solve(int n, const double *LU, const int *piv, double *b);

#endif
