/*
 * integrator.h - one explicit Runge-Kutta step of Dormand & Prince's 5(4)
 * pair, with its embedded error estimate, and the pair's dense output
 * inside a step (for locating events and for traces).
 *
 * The step is first-same-as-last: the derivative at the new point comes out
 * of the step and is reused as the first stage of the next one.
 */
#ifndef AS_SIM_INTEGRATOR_H
#define AS_SIM_INTEGRATOR_H

#define RK_MAX_DIM 32

/* dy/dt = f(t, y); ctx carries the model.  Returns 0, or -1 when the state
 * is outside the model's domain (the step is then rejected). */
typedef int (*rk_rhs_fn)(void *ctx, double t, const double *y, double *f);

typedef struct rk_tol {
	double rtol;
	const double *atol;      /* per component */
} rk_tol;

/* The inner stages of a step, kept for its dense output (rk_dense). */
typedef struct rk_stages {
	double k3[RK_MAX_DIM], k4[RK_MAX_DIM], k5[RK_MAX_DIM], k6[RK_MAX_DIM];
} rk_stages;

/* Step from (t, y) with f0 = f(t, y) over h.  Writes the 5th-order
 * solution to y1 and f(t+h, y1) to f1, and returns the weighted RMS error
 * (accept when <= 1), or -1 when the right-hand side failed.  keep, when
 * not NULL, receives the stages rk_dense needs. */
double rk_step(rk_rhs_fn f, void *ctx, int n, double t, const double *y,
               const double *f0, double h, const rk_tol *tol,
               double *y1, double *f1, rk_stages *keep);

/* The pair's own continuous extension (Dormand & Prince; the coefficients
 * as Hairer, Norsett & Wanner give them for DOPRI5): y at t0 + theta h,
 * 0 <= theta <= 1, fourth order, so that a state found inside a step is as
 * accurate as the step's own error estimate says (a cubic Hermite through
 * the ends is one order short of that). */
void rk_dense(int n, double h, double theta, const double *y0,
              const double *f0, const double *y1, const double *f1,
              const rk_stages *k, double *out);

/* The same polynomial with its coefficients worked out once, for the many
 * evaluations inside one step (locating a root, the trace's samples). */
typedef struct rk_poly {
	int n;
	double y0[RK_MAX_DIM], r2[RK_MAX_DIM], r3[RK_MAX_DIM], r4[RK_MAX_DIM],
	       r5[RK_MAX_DIM];
} rk_poly;

void rk_poly_init(rk_poly *p, int n, double h, const double *y0,
                  const double *f0, const double *y1, const double *f1,
                  const rk_stages *k);
void rk_poly_eval(const rk_poly *p, double theta, double *out);
/* One component i of it. */
double rk_poly_at(const rk_poly *p, int i, double theta);
/* Its slope in theta (h times the derivative in time) for component i. */
double rk_poly_slope(const rk_poly *p, int i, double theta);

/* Next step size after a step of size h with error err (> 0). */
double rk_next_h(double h, double err);

#endif
