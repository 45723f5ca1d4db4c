/*
 * integrator.c - Dormand-Prince 5(4) step, step-size update, dense
 * output.  The tableau is the published one (Dormand & Prince, 1980);
 * tests/unit/test_engine.c checks the step's order of convergence and the
 * dense output's.
 */
#include "sim/integrator.h"

#include <math.h>
#include <stddef.h>

static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187,
                    A53 = 64448.0 / 6561, A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33,
                    A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                    A65 = -5103.0 / 18656;
static const double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192,
                    B5 = -2187.0 / 6784, B6 = 11.0 / 84;
/* 5th minus embedded 4th order weights */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695,
                    E4 = 71.0 / 1920, E5 = -17253.0 / 339200,
                    E6 = 22.0 / 525, E7 = -1.0 / 40;

/* dense output weights of the last bracket (DOPRI5's d1..d7; d2 = 0) */
static const double D1 = -12715105075.0 / 11282082432.0,
                    D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0,
                    D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0,
                    D7 = 69997945.0 / 29380423.0;

double
rk_step(rk_rhs_fn f, void *ctx, int n, double t, const double *y,
        const double *f0, double h, const rk_tol *tol,
        double *y1, double *f1, rk_stages *keep)
{
	rk_stages local;
	rk_stages *st = keep != NULL ? keep : &local;
	double k2[RK_MAX_DIM], ys[RK_MAX_DIM] = { 0 };
	double *k3 = st->k3, *k4 = st->k4, *k5 = st->k5, *k6 = st->k6;
	double sum = 0.0;
	int i;

	for (i = 0; i < n; i++)
		ys[i] = y[i] + h * A21 * f0[i];
	if (f(ctx, t + C2 * h, ys, k2))
		return -1.0;
	for (i = 0; i < n; i++)
		ys[i] = y[i] + h * (A31 * f0[i] + A32 * k2[i]);
	if (f(ctx, t + C3 * h, ys, k3))
		return -1.0;
	for (i = 0; i < n; i++)
		ys[i] = y[i] + h * (A41 * f0[i] + A42 * k2[i] + A43 * k3[i]);
	if (f(ctx, t + C4 * h, ys, k4))
		return -1.0;
	for (i = 0; i < n; i++)
		ys[i] = y[i] + h * (A51 * f0[i] + A52 * k2[i] + A53 * k3[i] +
		                    A54 * k4[i]);
	if (f(ctx, t + C5 * h, ys, k5))
		return -1.0;
	for (i = 0; i < n; i++)
		ys[i] = y[i] + h * (A61 * f0[i] + A62 * k2[i] + A63 * k3[i] +
		                    A64 * k4[i] + A65 * k5[i]);
	if (f(ctx, t + h, ys, k6))
		return -1.0;
	for (i = 0; i < n; i++)
		y1[i] = y[i] + h * (B1 * f0[i] + B3 * k3[i] + B4 * k4[i] +
		                    B5 * k5[i] + B6 * k6[i]);
	if (f(ctx, t + h, y1, f1))
		return -1.0;
	for (i = 0; i < n; i++) {
		double e = h * (E1 * f0[i] + E3 * k3[i] + E4 * k4[i] +
		                E5 * k5[i] + E6 * k6[i] + E7 * f1[i]);
		double sc = tol->atol[i] +
		            tol->rtol * fmax(fabs(y[i]), fabs(y1[i]));
		sum += (e / sc) * (e / sc);
	}
	return sqrt(sum / n);
}

double
rk_next_h(double h, double err)
{
	double fac;

	if (err <= 0.0)
		return 5.0 * h;
	fac = 0.9 * pow(err, -0.2);
	if (fac > 5.0)
		fac = 5.0;
	if (fac < 0.2)
		fac = 0.2;
	return h * fac;
}

void
rk_poly_init(rk_poly *p, int n, double h, const double *y0,
             const double *f0, const double *y1, const double *f1,
             const rk_stages *k)
{
	p->n = n;
	for (int i = 0; i < n; i++) {
		double r2 = y1[i] - y0[i], r3 = h * f0[i] - r2;

		p->y0[i] = y0[i];
		p->r2[i] = r2;
		p->r3[i] = r3;
		p->r4[i] = r2 - h * f1[i] - r3;
		p->r5[i] = h * (D1 * f0[i] + D3 * k->k3[i] + D4 * k->k4[i] +
		                D5 * k->k5[i] + D6 * k->k6[i] + D7 * f1[i]);
	}
}

void
rk_poly_eval(const rk_poly *p, double theta, double *out)
{
	double u = 1.0 - theta;

	for (int i = 0; i < p->n; i++)
		out[i] = p->y0[i] + theta * (p->r2[i] + u * (p->r3[i] +
		         theta * (p->r4[i] + u * p->r5[i])));
}

double
rk_poly_at(const rk_poly *p, int i, double theta)
{
	double u = 1.0 - theta;

	return p->y0[i] + theta * (p->r2[i] + u * (p->r3[i] +
	       theta * (p->r4[i] + u * p->r5[i])));
}

double
rk_poly_slope(const rk_poly *p, int i, double theta)
{
	/* y0 + theta (r2 + r3) + theta^2 (r4 + r5 - r3) - theta^3 (r4 + 2 r5)
	 * + theta^4 r5, the nested form above multiplied out */
	double c1 = p->r2[i] + p->r3[i], c2 = p->r4[i] + p->r5[i] - p->r3[i];
	double c3 = -(p->r4[i] + 2.0 * p->r5[i]), c4 = p->r5[i];

	return c1 + theta * (2.0 * c2 + theta * (3.0 * c3 + theta * 4.0 * c4));
}

void
rk_dense(int n, double h, double theta, const double *y0,
         const double *f0, const double *y1, const double *f1,
         const rk_stages *k, double *out)
{
	rk_poly p;

	rk_poly_init(&p, n, h, y0, f0, y1, f1, k);
	rk_poly_eval(&p, theta, out);
}
