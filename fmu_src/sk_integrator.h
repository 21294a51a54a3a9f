/* sk_integrator.h -- the FMU's internal integrators (per model, sk_model.integrator): ROS2,
 * a linearly implicit W-method for models with an expensive right-hand side (sk_ros2_step,
 * below), and this default: 2-stage SDIRK, gamma = 1 - 1/sqrt(2)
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
} sk_sdirk;

int sk_sdirk_init(sk_sdirk *s, int n);   /* 0 on success, -1 if out of memory */
void sk_sdirk_free(sk_sdirk *s);
/* Forget the factors (and ROS2's W): the next step evaluates the Jacobian and factorises again (call when
 * parameters, inputs the Jacobian depends on, or the state history change). */
void sk_sdirk_invalidate(sk_sdirk *s);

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

/* LU with partial pivoting of the row-major n x n matrix A, in place; -1 if singular. */
int sk_lu_factor(int n, double *A, int *piv);
/* Solve LU x = b in place (b -> x) with the factors from sk_lu_factor. */
void sk_lu_solve(int n, const double *LU, const int *piv, double *b);

#endif
