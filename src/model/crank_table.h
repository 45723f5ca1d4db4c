/*
 * crank_table.h - the pistons' crank-angle terms tabulated once per engine.
 *
 * Between valve events a closed cylinder's pressure is P = E V^-kappa with
 * E constant (cylinder.h), so everything piston_eval needs apart from E and
 * the speed is a function of crank angle alone: per cylinder V^-kappa, the
 * lever A_p f2 and V^(kappa-1), and over all cylinders the reciprocating
 * terms sum f2^2 and sum f2 f3.  They are stored on an even grid over one
 * revolution (the geometry's period; the 4 pi valve cycle stays in
 * cyl_state) with their first and second derivatives, worked out exactly
 * from Eqs. 3.5-3.7 and two more derivatives of the travel, and read back
 * by quintic Hermite interpolation.
 *
 * Why quintic: V^-kappa is sharp at top dead centre (width about
 * 2 / sqrt((cr-1)(1+lambda)) rad).  A cubic Hermite on exact slopes needs
 * about 1500 intervals a revolution for 1e-9 on the nominal engine and
 * 3400 at the accepted extremes (cr 40, lambda 0.5, kappa 2); adding the
 * exact curvature makes the error fall as h^6 instead of h^4, and 270
 * resp. about 600 intervals do, for a table a fifth the size and build.
 *
 * The geometry is symmetric about the dead centres (V even, f2 odd), so
 * V^(kappa-1), read only while a cylinder burns, keeps the nodes of
 * [0, pi] and reads the other half mirrored; the two terms every closed
 * cylinder reads keep the whole revolution, which spares each read the
 * choice of side.  The sums over the cylinders repeat after 2 pi / n (n
 * odd) or 4 pi / n (n even) and keep that one period, or on one or two
 * cylinders, where the period is the revolution, the mirrored half.
 * The grid is a multiple of 2n intervals, so every cylinder's offset is a
 * whole number of intervals: one set of interpolation weights per call
 * serves the shaft and every cylinder.
 *
 * Accuracy (tests/unit/test_crank_table.c): against the exact formulas,
 * V^-kappa and V^(kappa-1) within 1e-9 of their value, A_p f2 within 1e-9
 * of its largest magnitude and the sums of n times one cylinder's, over
 * the accepted ranges of compression ratio, rod ratio, kappa and
 * cylinders.  An engine that the grid rule or
 * the check at build cannot bring there gets no table (grid 0) and the
 * exact path.
 */
#ifndef AS_MODEL_CRANK_TABLE_H
#define AS_MODEL_CRANK_TABLE_H

#include <math.h>

#include "model/params.h"
#include "model/kinematics.h"

/* intervals a revolution: what the grid rule asks at the accepted
 * extremes (cr 40, lambda 0.5, kappa 2; 616 on 14 cylinders) */
#define CT_GRID_MAX 616
#define CT_NODES_MAX (CT_GRID_MAX + 1)      /* nodes over [0, 2 pi] */
#define CT_HALF_MAX (CT_GRID_MAX / 2 + 1)   /* nodes over [0, pi] */
/* intervals past which an angle is folded before its cast (ct_locate) */
#define CT_U_MAX 4.0e15
#define CT_TOL 1e-9                          /* relative, see above */
#define CT_MIRROR 0x8000u

/* Two terms at one node, pv[d][0] and pv[d][1], for d = 0 value,
 * 1 d/dtheta, 2 d2/dtheta2: side by side,
 * because they are always wanted together and the compiler then does the
 * two in one pass of paired instructions. */
typedef struct ct_node {
	double pv[3][2];
} ct_node;

typedef struct crank_table {
	int grid;       /* N intervals a revolution; 0: none, exact path */
	int half;       /* N / 2 */
	double per_rad; /* N / (2 pi), intervals per radian */
	double h;       /* 2 pi / N, rad */
	int off[AS_MAX_CYLINDERS];      /* cylinder offsets, intervals mod N */
	/* per cylinder at its angle theta: V^-kappa (m^(-3 kappa)) and the
	 * lever A_p f2 (m^3) */
	ct_node node[CT_NODES_MAX];
	double w[CT_HALF_MAX][3];       /* V^(kappa-1), m^(3 (kappa-1)) */
	/* over all cylinders at shaft angle phi: sum f2^2 and sum f2 f3
	 * (m^2); d/dphi of the first is twice the second */
	ct_node sum[CT_HALF_MAX];
	/* which node of sum starts each interval of the revolution (one
	 * load, not a division by the period), CT_MIRROR added where it is
	 * read mirrored */
	unsigned short sum_at[CT_GRID_MAX];
	double mean_f2sq;   /* f2^2 over a revolution, m^2 (cylinder.c) */
} crank_table;

/* Where the shaft is on the grid: its interval k of [0, 2 pi), the
 * interval k2 of [0, 4 pi) (the valve cycle), its place x in it, and the
 * interpolation weights (h and h^2 folded in) for the value, slope and
 * curvature at the left node, then at the right one, each twice side by
 * side for the paired terms of ct_node. */
typedef struct ct_at {
	int k, k2;
	double x;
	double wt[6][2];
} ct_at;

/* Intervals a revolution the table needs for this geometry and kappa on
 * n cylinders (a multiple of 2n), or 0 when that is over CT_GRID_MAX. */
int crank_table_grid(const crank_geom *g, double kappa, int n);

/* Build the table for n cylinders at offsets i 4 pi / n (cylinder.c).
 * Returns 0, or -1 with t->grid = 0 when the grid rule or the check of
 * the error where it is largest (near top dead centre) fails. */
int crank_table_build(crank_table *t, const crank_geom *g, double kappa,
                      int n);

/* The exact terms at cylinder angle theta (rad), as the table stores
 * them: out[0..2] V^-kappa, out[3..5] A_p f2, out[6..8] V^(kappa-1), each
 * value, first and second derivative. */
void crank_table_exact(const crank_geom *g, double kappa, double theta,
                       double out[9]);

/* Interpolated V^-kappa, A_p f2 and V^(kappa-1) at cylinder angle theta,
 * and sum f2^2, sum f2 f3 at shaft angle theta (tests, tools); the table
 * must have been built (grid > 0). */
void crank_table_at(const crank_table *t, double theta, double *p,
                    double *h, double *w, double *s2, double *s3);

static inline void
ct_pair(double *wt, double w)
{
	wt[0] = w;
	wt[1] = w;
}

/* The interval and weights for shaft angle phi (rad, any value). */
static inline void
ct_locate(const crank_table *t, double phi, ct_at *at)
{
	double u = phi * t->per_rad, x, x2, x3, y, y2, y3, g0;
	double h = t->h, hh = 0.5 * h * h;
	long k;

	/* A trial stage of a diverging step, or a crafted image, can hand
	 * over an angle whose interval count does not fit a long (a cast
	 * past it is undefined): past 2^52 intervals the angle has no
	 * fraction left anyway, so fold it into one revolution pair first.
	 * A NaN reads as angle 0; the step that made it is rejected. */
	if (!(fabs(u) < CT_U_MAX))
		u = isfinite(u) ? fmod(u, 2.0 * t->grid) : 0.0;
	k = (long)u;

	if ((double)k > u)   /* truncation went up for u < 0 */
		k--;
	x = u - (double)k;
	k %= 2 * t->grid;
	if (k < 0)
		k += 2 * t->grid;
	at->k2 = (int)k;
	at->k = (int)(k >= t->grid ? k - t->grid : k);
	at->x = x;
	/* quintic Hermite weights on [0, 1]: value, slope, curvature at the
	 * left node, then at the right node */
	y = 1.0 - x;
	x2 = x * x;
	x3 = x2 * x;
	y2 = y * y;
	y3 = y2 * y;
	g0 = x3 * (10.0 - 15.0 * x + 6.0 * x2);
	ct_pair(at->wt[0], 1.0 - g0);
	ct_pair(at->wt[1], h * y3 * x * (1.0 + 3.0 * x));
	ct_pair(at->wt[2], hh * y3 * x2);
	ct_pair(at->wt[3], g0);
	ct_pair(at->wt[4], -h * x3 * y * (4.0 - 3.0 * x));
	ct_pair(at->wt[5], hh * x3 * y2);
}

/* Both terms of node a and the next, out[0] and out[1]. */
static inline void
ct_interp_node(const ct_at *at, const ct_node *a, double out[2])
{
	const double (*wt)[2] = at->wt;

	for (int l = 0; l < 2; l++)
		out[l] = wt[0][l] * a[0].pv[0][l] + wt[1][l] * a[0].pv[1][l] +
		         wt[2][l] * a[0].pv[2][l] + wt[3][l] * a[1].pv[0][l] +
		         wt[4][l] * a[1].pv[1][l] + wt[5][l] * a[1].pv[2][l];
}

/* sum f2^2 and sum f2 f3 at the shaft's interval. */
static inline void
ct_sums(const crank_table *t, const ct_at *at, double out[2])
{
	const double (*w)[2] = at->wt;
	unsigned m = t->sum_at[at->k];
	const ct_node *a;

	if (!(m & CT_MIRROR)) {
		ct_interp_node(at, &t->sum[m], out);
		return;
	}
	/* mirrored as in ct_interp_half: sum f2^2 even, sum f2 f3 odd */
	a = &t->sum[m & ~CT_MIRROR];
	for (int l = 0; l < 2; l++)
		out[l] = w[3][0] * a[0].pv[0][l] - w[4][0] * a[0].pv[1][l] +
		         w[5][0] * a[0].pv[2][l] + w[0][0] * a[1].pv[0][l] -
		         w[1][0] * a[1].pv[1][l] + w[2][0] * a[1].pv[2][l];
	out[1] = -out[1];
}

/* A term kept over [0, pi] (triples of value, slope, curvature a node,
 * stride doubles apart) at interval k of [0, 2 pi): read forward there,
 * or beyond pi mirrored from interval N-1-k, backwards, where the slopes
 * count the other way; an odd term (odd = -1) turns its sign too. */
static inline double
ct_interp_half(const crank_table *t, const ct_at *at, int k,
               const double *base, int stride, double odd)
{
	const double (*w)[2] = at->wt, *a, *b;

	if (k < t->half) {
		a = base + k * stride;
		b = a + stride;
		return w[0][0] * a[0] + w[1][0] * a[1] + w[2][0] * a[2] +
		       w[3][0] * b[0] + w[4][0] * b[1] + w[5][0] * b[2];
	}
	a = base + (t->grid - 1 - k) * stride;
	b = a + stride;
	return odd * (w[3][0] * a[0] - w[4][0] * a[1] + w[5][0] * a[2] +
	              w[0][0] * b[0] - w[1][0] * b[1] + w[2][0] * b[2]);
}

#endif
