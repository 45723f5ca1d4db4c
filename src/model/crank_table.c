/*
 * crank_table.c - build and read the crank-angle tables of crank_table.h.
 *
 * With P = V^-kappa, W = V^(kappa-1), V' = A_p f2 and V'' = A_p f3:
 *   P'  = -kappa P V' / V
 *   P'' = -kappa (P' V' + P V'' - P V'^2 / V) / V
 *   W   = 1 / (P V),  W' = (kappa-1) W V' / V,
 *   W'' = (kappa-1) (W' V' + W V'' - W V'^2 / V) / V
 *   (A_p f2)' = A_p f3,  (A_p f2)'' = A_p f4
 * and over the cylinders, with f2 f3 = (f2^2)' / 2,
 *   (sum f2 f3)'  = sum (f3^2 + f2 f4)
 *   (sum f2 f3)'' = sum (3 f3 f4 + f2 f5).
 */
#include "model/crank_table.h"

#include <math.h>

/* Intervals a revolution per unit of q = sqrt((cr-1)(1+lambda)), the
 * inverse width of the top-dead-centre peak of V^-kappa.  A scan of the
 * accepted ranges (cr 2-40, lambda 0.05-0.5, kappa 1.01-2, 1-20
 * cylinders) with 77 + 20 (kappa-1) per q found V^-kappa's error at
 * 6e-11 to 8e-11 of its value everywhere, largest in the first interval
 * from top dead centre, and the other terms far below; the error falls as
 * the sixth power of the interval, so 0.79 of that grid gives 3e-10 to
 * 4e-10, a margin of about 3 on CT_TOL. */
#define GRID_PER_Q 61.0
#define GRID_PER_Q_KAPPA 16.0
/* The sums' own need: one cylinder's f2 f3 (n = 1 or 2, where nothing
 * cancels) has harmonics up to lambda^k that 144 intervals resolve to
 * 3e-10 at lambda 0.5, whatever the compression ratio. */
#define GRID_LEAST 144

/* Sine and cosine of node j of [0, pi], each from the nearer dead centre
 * so that the nodes at 0 and pi are exact and the halves mirror. */
static void
node_sincos(const crank_table *t, int j, double *s, double *c)
{
	if (2 * j <= t->half) {
		*s = sin(j * t->h);
		*c = cos(j * t->h);
	} else {
		*s = sin((t->half - j) * t->h);
		*c = -cos((t->half - j) * t->h);
	}
}

/* The nine stored terms from the geometry at one angle. */
static void
terms(const crank_geom *g, double kappa, const crank_point *pt, double f4,
      double out[9])
{
	double a = g->area, v = pt->volume, v1 = a * pt->f2, v2 = a * pt->f3;
	double p = exp(-kappa * log(v)), p1 = -kappa * p * v1 / v;
	double w = 1.0 / (p * v), w1 = (kappa - 1.0) * w * v1 / v;

	out[0] = p;
	out[1] = p1;
	out[2] = -kappa * (p1 * v1 + p * v2 - p * v1 * v1 / v) / v;
	out[3] = v1;
	out[4] = v2;
	out[5] = a * f4;
	out[6] = w;
	out[7] = w1;
	out[8] = (kappa - 1.0) * (w1 * v1 + w * v2 - w * v1 * v1 / v) / v;
}

/* Largest error of the table against the exact terms at the middle of
 * the first m intervals from top dead centre, where the scan (above)
 * found V^-kappa's error largest; relative to each term's value there, or
 * for the lever A_p f2, which passes through zero, to its bound
 * r (1 + lambda) A_p. */
static double
peak_error(const crank_table *t, const crank_geom *g, double kappa, int m)
{
	double worst = 0.0, lever = g->area * g->r * (1.0 + g->lambda);

	for (int j = 0; j < m; j++) {
		double ex[9], p, h, w, s2, s3;

		crank_table_exact(g, kappa, (j + 0.5) * t->h, ex);
		crank_table_at(t, (j + 0.5) * t->h, &p, &h, &w, &s2, &s3);
		worst = fmax(worst, fabs(p - ex[0]) / ex[0]);
		worst = fmax(worst, fabs(h - ex[3]) / lever);
		worst = fmax(worst, fabs(w - ex[6]) / ex[6]);
	}
	return worst;
}

int
crank_table_grid(const crank_geom *g, double kappa, int n)
{
	double q = sqrt(g->vd / g->vc * (1.0 + g->lambda));
	double need = fmax(q * (GRID_PER_Q + GRID_PER_Q_KAPPA * (kappa - 1.0)),
	                   GRID_LEAST);
	double step = 2.0 * n, grid = step * ceil(need / step);

	if (!(grid > 0.0) || grid > CT_GRID_MAX || n < 1)
		return 0;
	return (int)grid;
}

void
crank_table_exact(const crank_geom *g, double kappa, double theta,
                  double out[9])
{
	double s = sin(theta), c = cos(theta), f4, f5;
	crank_point pt;

	crank_eval(g, s, c, &pt);
	crank_eval_higher(g, s, c, &f4, &f5);
	terms(g, kappa, &pt, f4, out);
}

int
crank_table_build(crank_table *t, const crank_geom *g, double kappa, int n)
{
	double f[4][CT_HALF_MAX];   /* f2 .. f5 at the nodes of [0, pi] */
	int grid = crank_table_grid(g, kappa, n), period;

	t->grid = 0;
	if (grid == 0)
		return -1;
	t->half = grid / 2;
	t->per_rad = grid / (2.0 * M_PI);
	t->h = 2.0 * M_PI / grid;
	t->grid = grid;
	for (int i = 0; i < n; i++)
		t->off[i] = i * (2 * grid / n) % grid;
	for (int j = 0; j <= t->half; j++) {
		double s, c, ex[9];
		crank_point pt;

		node_sincos(t, j, &s, &c);
		crank_eval(g, s, c, &pt);
		crank_eval_higher(g, s, c, &f[2][j], &f[3][j]);
		f[0][j] = pt.f2;
		f[1][j] = pt.f3;
		terms(g, kappa, &pt, f[2][j], ex);
		for (int d = 0; d < 3; d++) {
			t->node[j].pv[d][0] = ex[d];
			t->node[j].pv[d][1] = ex[3 + d];
			t->w[j][d] = ex[6 + d];
		}
	}
	/* the half beyond pi mirrored: V^-kappa even, the lever odd, and
	 * each derivative turns the parity */
	for (int j = t->half + 1; j <= grid; j++)
		for (int d = 0; d < 3; d++) {
			double turn = d == 1 ? -1.0 : 1.0;

			t->node[j].pv[d][0] = turn * t->node[grid - j].pv[d][0];
			t->node[j].pv[d][1] = -turn * t->node[grid - j].pv[d][1];
		}
	/* the trapezoidal rule on the nodes, mirrored: f2^2 is smooth and
	 * periodic, so this is exact to rounding at any grid of the rule */
	t->mean_f2sq = 0.0;
	for (int j = 0; j <= t->half; j++)
		t->mean_f2sq += (j == 0 || j == t->half ? 1.0 : 2.0) *
		                f[0][j] * f[0][j];
	t->mean_f2sq /= grid;
	/* offsets are the multiples of 2 pi / n (n odd) or 4 pi / n (n even)
	 * mod 2 pi, so the sums repeat after that many intervals: at most
	 * half the revolution from three cylinders on */
	period = n % 2 ? grid / n : 2 * grid / n;
	if (period > t->half)   /* one or two cylinders: the mirrored half */
		period = 0;
	for (int k = 0; k < grid; k++)
		t->sum_at[k] = (unsigned short)(period ? (unsigned)(k % period) :
		               k < t->half ? (unsigned)k :
		               (unsigned)(grid - 1 - k) | CT_MIRROR);
	for (int k = 0; k <= (period ? period : t->half); k++) {
		double s2 = 0.0, s3 = 0.0, s3d = 0.0, s3dd = 0.0;

		for (int i = 0; i < n; i++) {
			int m = (k + t->off[i]) % grid;
			double odd = 1.0, f2, f3, f4, f5;

			if (m > t->half) {   /* f2, f4 odd; f3, f5 even */
				m = grid - m;
				odd = -1.0;
			}
			f2 = odd * f[0][m];
			f3 = f[1][m];
			f4 = odd * f[2][m];
			f5 = f[3][m];
			s2 += f2 * f2;
			s3 += f2 * f3;
			s3d += f3 * f3 + f2 * f4;
			s3dd += 3.0 * f3 * f4 + f2 * f5;
		}
		/* (sum f2^2)' = 2 sum f2 f3 */
		t->sum[k] = (ct_node){ { { s2, s3 }, { 2.0 * s3, s3d },
		                         { 2.0 * s3d, s3dd } } };
	}
	/* the grid rule came from a scan; a geometry or kappa off the scanned
	 * ranges is caught here, where the error peaks */
	if (!(peak_error(t, g, kappa, 3) <= CT_TOL)) {
		t->grid = 0;
		return -1;
	}
	return 0;
}

void
crank_table_at(const crank_table *t, double theta, double *p, double *h,
               double *w, double *s2, double *s3)
{
	ct_at at;
	double ph[2];

	ct_locate(t, theta, &at);
	ct_interp_node(&at, &t->node[at.k], ph);
	*p = ph[0];
	*h = ph[1];
	*w = ct_interp_half(t, &at, at.k, t->w[0], 3, 1.0);
	ct_sums(t, &at, ph);
	*s2 = ph[0];
	*s3 = ph[1];
}
